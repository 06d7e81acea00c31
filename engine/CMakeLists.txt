# The solver. Depends on Eigen and OpenMP and nothing else: no rendering, UI, files or video.
set(solver_stages neighbours.cpp surface_tension.cpp wall_adhesion.cpp wall_boundary.cpp
  contact_lines.cpp contact_hysteresis.cpp contact_line_force.cpp circle_fit.cpp
  momentum.cpp transport_velocity.cpp time_step.cpp solver.cpp diagnostics.cpp colour_fit.cpp setup.cpp
  kernel_factors.cpp simd.cpp)
add_library(droplab_engine STATIC params.cpp state.cpp reference.cpp snapshot.cpp output_times.cpp oscillation.cpp bessel.cpp drop_mode.cpp sessile_drop.cpp spreading_law.cpp
  ${solver_stages})
target_include_directories(droplab_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# Extra flags for the solver's stages only (a list). The sanitizer builds keep them at -O2
# while the rest is built at -O1, and the ThreadSanitizer build leaves them uninstrumented
# (scripts/tsan.sh): they run on the engine thread alone there (OpenMP on one thread), while
# what crosses threads (snapshots, the engine thread's commands and status, the queue, the
# renderer and writers) stays instrumented.
set(DROPLAB_SOLVER_FLAGS "" CACHE STRING "extra compile flags for the solver's stages")
if(DROPLAB_SOLVER_FLAGS)
  set_source_files_properties(${solver_stages} PROPERTIES COMPILE_OPTIONS "${DROPLAB_SOLVER_FLAGS}")
endif()

# The solver. Depends on Eigen and OpenMP and nothing else: no rendering, UI, files or video.
add_library(droplab_engine STATIC
  params.cpp state.cpp setup.cpp neighbours.cpp surface_tension.cpp wall_adhesion.cpp
  wall_boundary.cpp momentum.cpp time_step.cpp solver.cpp diagnostics.cpp reference.cpp
  snapshot.cpp colour_fit.cpp output_times.cpp)
target_include_directories(droplab_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

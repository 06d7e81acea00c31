# Tests, folder by folder as the code: engine/ (the solver and the paper's cases), case/ (case
# files, state files, runs), cli/ (the commands), interactive/ (engine thread, scripts, sessions),
# render/ (renderer and writers), golden/ (frames of replayed sessions). support/ holds the
# helpers they share. Each target links only what its folder's code needs.
include(GoogleTest)

# Helpers that need the engine and the case library only.
add_library(droplab_test_support STATIC support/test_cases.cpp support/test_paths.cpp
  support/capture.cpp support/grid_snapshot.cpp)
target_link_libraries(droplab_test_support PUBLIC droplab_case droplab_engine GTest::gtest)
target_include_directories(droplab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Counting the frames a movie decodes to needs FFmpeg: a helper of its own.
add_library(droplab_test_movie STATIC support/movie_frames.cpp)
target_link_libraries(droplab_test_movie PUBLIC PkgConfig::AVCODEC PkgConfig::AVFORMAT
  PkgConfig::AVUTIL)
target_include_directories(droplab_test_movie PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# droplab_test(NAME SOURCES... LIBS libraries...)
function(droplab_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE droplab_test_support ${arg_LIBS} GTest::gtest_main)
  # Physics tests run whole cases for tens of seconds: no discovery-time per-test timeout.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "DROPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

droplab_test(engine_unit_tests engine/kernel_test.cpp engine/cspm_test.cpp engine/snapshot_test.cpp
  engine/adhesion_test.cpp engine/neighbours_test.cpp engine/diagnostics_test.cpp
  engine/transport_velocity_test.cpp
  engine/wall_colour_test.cpp engine/output_times_test.cpp engine/reference_test.cpp
  engine/time_step_test.cpp engine/artificial_stress_test.cpp
  engine/oscillation_test.cpp engine/surface_force_test.cpp engine/drop_mode_test.cpp
  engine/sessile_drop_test.cpp engine/gravity_test.cpp engine/contact_line_force_test.cpp
  engine/spreading_law_test.cpp
  LIBS droplab_case droplab_engine)
droplab_test(engine_interface_tests engine/curvature_test.cpp engine/still_fluid_test.cpp
  engine/impermeable_walls_test.cpp
  LIBS droplab_case droplab_engine)
droplab_test(engine_case_tests engine/tank_test.cpp engine/wetting_test.cpp engine/shear_test.cpp
  engine/free_drop_test.cpp engine/hysteresis_test.cpp engine/body_force_test.cpp
  engine/contact_line_force_case_test.cpp
  LIBS droplab_case droplab_engine)
droplab_test(case_tests case/case_file_test.cpp case/state_file_test.cpp case/run_test.cpp
  case/run_driver_test.cpp case/sweep_plan_test.cpp case/validation_runs_test.cpp
  LIBS droplab_case droplab_engine)

droplab_test(interactive_tests interactive/session_script_test.cpp interactive/panels_test.cpp
  interactive/engine_thread_test.cpp interactive/session_test.cpp
  LIBS droplab_interactive droplab_test_movie PkgConfig::STB)

droplab_test(cli_tests cli/check_test.cpp cli/record_test.cpp cli/compare_test.cpp cli/help_test.cpp
  cli/interrupt_test.cpp cli/plot_test.cpp cli/sweep_test.cpp cli/shell_words_test.cpp
  LIBS droplab_cli droplab_shell_words droplab_test_movie PkgConfig::STB)
# The interrupt tests run the real program in a child process.
target_compile_definitions(cli_tests PRIVATE DROPLAB_BIN="$<TARGET_FILE:droplab>")
add_dependencies(cli_tests droplab)

droplab_test(render_tests render/renderer_test.cpp render/video_test.cpp
  LIBS droplab_render droplab_video PkgConfig::STB PkgConfig::AVCODEC PkgConfig::AVFORMAT
  PkgConfig::AVUTIL)
# Golden frames (golden/README.md): the sessions replayed and compared with the PNGs.
droplab_test(golden_tests golden/golden_test.cpp LIBS droplab_cli)

# VTK output read back by VTK's own reader, from Debian's python3-vtk9 (test.sh installs it):
# Debian's python, not whichever python3 comes first on PATH.
add_test(NAME Vtk.ReadBackWithVtk COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/case/vtk_read_back.py $<TARGET_FILE:droplab>
  ${PROJECT_SOURCE_DIR}/cases/wetting.toml ${CMAKE_CURRENT_BINARY_DIR})

# droplab sweep --slurm through a one-node Slurm started by the test (scripts/slurm-local.sh;
# test.sh installs munge and slurm-wlm).
add_test(NAME Sweep.ThroughAOneNodeSlurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_sweep_test.sh
  $<TARGET_FILE:droplab> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# droplab gui in a window of an X server of its own (xvfb-run; test.sh installs xvfb, xauth and
# x11-apps for xwd): the window's session frames against droplab session's, and the window as
# the X server shows it.
add_test(NAME Gui.WindowUnderXvfb COMMAND xvfb-run -a -s "-screen 0 1600x900x24"
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/window_test.sh $<TARGET_FILE:droplab> ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR})

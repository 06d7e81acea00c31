include(GoogleTest)

# Tests that build a case in code share these helpers.
add_library(droplab_test_cases STATIC engine/test_cases.cpp engine/test_paths.cpp engine/capture.cpp)
target_link_libraries(droplab_test_cases PUBLIC droplab_app GTest::gtest)
target_include_directories(droplab_test_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(droplab_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE droplab_test_cases droplab_app GTest::gtest_main)
  # Physics tests run whole cases for tens of seconds: no discovery-time per-test timeout.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "DROPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

droplab_test(engine_unit_tests engine/kernel_test.cpp engine/cspm_test.cpp engine/snapshot_test.cpp
  engine/adhesion_test.cpp engine/neighbours_test.cpp engine/diagnostics_test.cpp
  engine/wall_colour_test.cpp engine/output_times_test.cpp engine/reference_test.cpp)
droplab_test(engine_interface_tests engine/curvature_test.cpp engine/laplace_test.cpp
  engine/still_fluid_test.cpp)
droplab_test(engine_case_tests engine/tank_test.cpp engine/wetting_test.cpp
  engine/shear_test.cpp)
droplab_test(app_tests app/case_file_test.cpp app/check_test.cpp app/session_script_test.cpp
  app/state_file_test.cpp app/run_test.cpp app/record_test.cpp
  app/engine_thread_test.cpp app/session_test.cpp)
target_link_libraries(app_tests PRIVATE PkgConfig::AVCODEC PkgConfig::AVFORMAT PkgConfig::AVUTIL
  PkgConfig::STB)
# The interrupt test runs the real program in a child process.
target_compile_definitions(app_tests PRIVATE DROPLAB_BIN="$<TARGET_FILE:droplab>")
add_dependencies(app_tests droplab)
droplab_test(render_tests render/renderer_test.cpp render/video_test.cpp render/compare_test.cpp
  render/grid_snapshot.cpp)
target_link_libraries(render_tests PRIVATE PkgConfig::STB PkgConfig::AVCODEC PkgConfig::AVFORMAT
  PkgConfig::AVUTIL)
# Golden frames (tests/golden/README.md): the sessions replayed and compared with the PNGs.
droplab_test(golden_tests golden/golden_test.cpp)

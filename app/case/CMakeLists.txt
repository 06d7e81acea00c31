# The case library: case files and the parameter table, the resource estimate, state files, the
# run's output files, a run to its end and the validation runs. Needs only the engine and
# toml++, so the engine's tests and the fuzz targets link it without the renderer, ImGui or
# FFmpeg.
add_library(droplab_case STATIC case_file.cpp case_estimate.cpp case_keys.cpp parameter_table.cpp
  state_file.cpp
  key_rules.cpp outputs.cpp run_driver.cpp run_case.cpp validation_runs.cpp vtk_file.cpp
  sweep_plan.cpp summary_file.cpp)
target_include_directories(droplab_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_case PUBLIC droplab_engine tomlplusplus::tomlplusplus)

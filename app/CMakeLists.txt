# Case files, outputs, the engine thread and the command line: the only place that knows all
# the other parts.
add_library(droplab_app STATIC case_file.cpp case_estimate.cpp parameter_table.cpp run_command.cpp outputs.cpp
  validation.cpp state_file.cpp record_command.cpp engine_thread.cpp panels.cpp output_panels.cpp diagnostic_plots.cpp session.cpp
  compare_command.cpp check_command.cpp)
target_include_directories(droplab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_app PUBLIC droplab_engine droplab_render droplab_video
  tomlplusplus::tomlplusplus)

add_executable(droplab main.cpp)
target_link_libraries(droplab PRIVATE droplab_app)

# The case library: case files and the parameter table, the resource estimate, state files and
# the run's output files. Needs only the engine and toml++, so the engine's tests and the fuzz
# targets link it without the renderer, ImGui or FFmpeg.
add_library(droplab_case STATIC case_file.cpp case_estimate.cpp parameter_table.cpp state_file.cpp
  outputs.cpp)
target_include_directories(droplab_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_case PUBLIC droplab_engine tomlplusplus::tomlplusplus)

# The session-script language, read and checked before a session runs (no dependencies).
add_library(droplab_session_script STATIC session_script.cpp)
target_include_directories(droplab_session_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

# The commands, the engine thread, the panels and sessions: the only place that knows all the
# other parts.
add_library(droplab_app STATIC run_command.cpp validation.cpp record_command.cpp
  engine_thread.cpp panels.cpp output_panels.cpp diagnostic_plots.cpp session.cpp
  compare_command.cpp check_command.cpp)
target_include_directories(droplab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_app PUBLIC droplab_case droplab_session_script droplab_engine
  droplab_render droplab_video)

add_executable(droplab main.cpp)
target_link_libraries(droplab PRIVATE droplab_app)

# The application, in three parts by what they depend on (README, "Layout"):
#   case/         reading, running and writing a case: engine and toml++ only
#   interactive/  the engine thread, panels and scripted sessions: adds the renderer and ImGui
#   gui/          the window (droplab gui): adds GLFW
#   cli/          the commands, the only part that knows all the others
add_subdirectory(case)
add_subdirectory(interactive)
add_subdirectory(gui)
add_subdirectory(cli)

# The program stays at build/app/droplab, where the README and scripts call it.
add_executable(droplab cli/main.cpp)
target_link_libraries(droplab PRIVATE droplab_cli)

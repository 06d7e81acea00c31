# The session-script language, read and checked before a session runs (no dependencies).
add_library(droplab_session_script STATIC session_script.cpp)
target_include_directories(droplab_session_script PUBLIC ${PROJECT_SOURCE_DIR})

# The interactive application: the engine in its own thread, the snapshot queue, the ImGui
# panels and plots, and scripted sessions that drive them into offscreen frames.
add_library(droplab_interactive STATIC engine_thread.cpp panels.cpp output_panels.cpp
  diagnostic_plots.cpp interactive_core.cpp session.cpp record_view.cpp)
target_include_directories(droplab_interactive PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_interactive PUBLIC droplab_case droplab_session_script
  droplab_engine droplab_render droplab_video)

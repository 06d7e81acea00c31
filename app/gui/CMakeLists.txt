# The window of `droplab gui`: GLFW for the window and its input. Its GL context only shows the
# frames the OSMesa renderer makes, through entry points asked of GLFW (gui_window.h); GLFW
# loads libGL itself at run time, so nothing here links it.
add_library(droplab_gui STATIC gui_window.cpp gui.cpp)
target_include_directories(droplab_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_gui PUBLIC droplab_interactive PRIVATE PkgConfig::GLFW)

# Snapshot -> pixels. OSMesa only for GL: never link libGL here (GL calls would go to the GLX
# dispatcher and draw nothing).
add_library(droplab_render STATIC colour_maps.cpp view.cpp gl_context.cpp font.cpp
  field_sampler.cpp gl_program.cpp canvas.cpp overlays.cpp frame_renderer.cpp imgui_draw.cpp smooth_style.cpp)
target_include_directories(droplab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_render PUBLIC droplab_engine PRIVATE PkgConfig::OSMESA PkgConfig::STB
  PUBLIC PkgConfig::IMGUI)
# The font and other non-code files the program loads live in assets/ (assets/README.md).
target_compile_definitions(droplab_render PUBLIC DROPLAB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

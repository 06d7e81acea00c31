# Frames <-> files: PNG sequences (stb_image_write), PNGs read back and compared (stb_image),
# and MP4 (FFmpeg libraries). Knows nothing of the engine or the renderer: it takes RGBA buffers.
add_library(droplab_video STATIC png_writer.cpp png_image.cpp image_compare.cpp mp4_writer.cpp)
target_include_directories(droplab_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(droplab_video PRIVATE PkgConfig::STB PkgConfig::AVCODEC PkgConfig::AVFORMAT
  PkgConfig::SWSCALE PkgConfig::AVUTIL PUBLIC Threads::Threads)

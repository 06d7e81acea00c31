# Line charts for the README's figures (cairo); no engine, no renderer.
add_library(droplab_plot STATIC chart.cpp)
target_include_directories(droplab_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_plot PUBLIC PkgConfig::CAIRO)

add_executable(droplab_bench step_benchmark.cpp)
target_link_libraries(droplab_bench PRIVATE droplab_case benchmark::benchmark)
target_compile_definitions(droplab_bench PRIVATE DROPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(droplab_render_bench render_benchmark.cpp)
target_link_libraries(droplab_render_bench PRIVATE droplab_case droplab_render droplab_video benchmark::benchmark)
target_compile_definitions(droplab_render_bench PRIVATE DROPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

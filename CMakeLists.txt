cmake_minimum_required(VERSION 3.20)
project(DropLab LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/) as well as the programs. Without
# semantic interposition a function stays inlinable in its own file, as in a program's code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  # Physics tests run the paper's cases: an unoptimised build would not fit the CI budget.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# No -march=native and no fused multiply-add contraction: results must be the same bytes on
# every machine of this kind, not just on one thread count.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-semantic-interposition)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(AVCODEC REQUIRED IMPORTED_TARGET libavcodec)
pkg_check_modules(AVFORMAT REQUIRED IMPORTED_TARGET libavformat)
pkg_check_modules(SWSCALE REQUIRED IMPORTED_TARGET libswscale)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET libavutil)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(plot)
add_subdirectory(app)

option(DROPLAB_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)
if(DROPLAB_FUZZ)
  add_subdirectory(fuzz)
endif()

option(DROPLAB_TESTS "Build tests" ON)
if(DROPLAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(DROPLAB_BENCH "Build benchmarks" ON)
if(DROPLAB_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

option(DROPLAB_PYTHON "Build the Python module into build/python (python/README.md)" ON)
if(DROPLAB_PYTHON)
  add_subdirectory(python)
endif()

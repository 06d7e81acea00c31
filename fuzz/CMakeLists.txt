# libFuzzer targets (clang only: configure with -DCMAKE_CXX_COMPILER=clang++ -DDROPLAB_FUZZ=ON;
# scripts/fuzz.sh does). Each reads what a user can hand DropLab and must end in a clear error
# or a result, never a crash, a hang or a leak. Seed corpora are in corpus/<target>/.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

function(droplab_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
endfunction()

# The libraries the targets call are built instrumented too (coverage and ASan), in this
# build tree only.
set(instrumented -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
foreach(lib droplab_engine droplab_case droplab_session_script droplab_shell_words)
  target_compile_options(${lib} PRIVATE ${instrumented})
endforeach()

droplab_fuzzer(fuzz_case_file case_file_fuzzer.cpp)
target_link_libraries(fuzz_case_file PRIVATE droplab_case)

droplab_fuzzer(fuzz_session_script session_script_fuzzer.cpp)
target_link_libraries(fuzz_session_script PRIVATE droplab_session_script)

droplab_fuzzer(fuzz_shell_words shell_words_fuzzer.cpp)
target_link_libraries(fuzz_shell_words PRIVATE droplab_shell_words)

droplab_fuzzer(fuzz_state_file state_file_fuzzer.cpp)
target_link_libraries(fuzz_state_file PRIVATE droplab_case)

# The PNG reader with stb_image compiled here from Debian's header, so that the decoder is
# instrumented too (Debian's libstb is not).
droplab_fuzzer(fuzz_png png_fuzzer.cpp ../video/png_image.cpp stb_image_impl.cpp)
target_include_directories(fuzz_png PRIVATE ${PROJECT_SOURCE_DIR} ${STB_INCLUDE_DIRS})
# Found by this target in Debian's stb_image: a PNG with an empty IDAT chunk first makes
# stbi__getn call memcpy(NULL, src, 0), which UBSan's nonnull-attribute check stops at. It
# copies nothing, and the header is not ours to change, so that one check is off for stb alone.
set_source_files_properties(stb_image_impl.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)

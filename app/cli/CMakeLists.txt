# The commands of the droplab program (main.cpp, built in app/): a library so that the tests
# call them in-process.
# The quoting of the Slurm job script's words, alone so that a fuzz target can link it.
add_library(droplab_shell_words STATIC shell_words.cpp)
target_include_directories(droplab_shell_words PUBLIC ${PROJECT_SOURCE_DIR})

add_library(droplab_cli STATIC command_line.cpp record_command.cpp compare_command.cpp
  check_command.cpp validate_command.cpp plot_command.cpp sweep_command.cpp sweep_collect.cpp
  sweep_local.cpp sweep_slurm.cpp
  sweep_plots.cpp)
target_include_directories(droplab_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_cli PRIVATE CLI11::CLI11 droplab_shell_words PUBLIC droplab_interactive droplab_case droplab_engine
  droplab_render droplab_video droplab_plot droplab_gui)

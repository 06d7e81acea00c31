#pragma once
// The droplab program's command line (README, "Commands"): every command and option declared
// once, parsed by CLI11, with `droplab COMMAND --help` listing each option and its default.
namespace droplab {

// Parses and runs one command. A malformed or unknown option, or a value out of range, is
// refused before any work with the option named: exit 1 (2 for compare, whose 1 means
// "different"); --help exits 0. Otherwise the command's own exit code.
int Main(int argc, char** argv);

}  // namespace droplab

#pragma once
// The one error type for what a user hands DropLab: case files and --set, state files, command
// options, session scripts. Its message names where (file and line, or the option) and the key,
// and what was expected; the commands print it after "droplab: " and exit 1.
#include <stdexcept>

namespace droplab {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace droplab

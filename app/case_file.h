#pragma once
// Reading a case file (TOML, keys in parameter_table.cpp and cases/README.md) into Params.
// Every check happens here, before any step: a bad file throws CaseError whose message names
// the file, the line, the key and what was expected.
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/params.h"

namespace droplab {

struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Case {
  std::string path;
  std::string name;  // file name without folder and extension
  Params params;
};

// `overrides` are "dotted.key=VALUE" strings from --set; VALUE is read as TOML (a bare word that
// is not valid TOML is taken as a string), and array elements are addressed by index
// (`fill.1.radius=7e-5`).
Case LoadCase(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace droplab

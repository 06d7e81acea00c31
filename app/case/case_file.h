#pragma once
// Reading a case file (TOML, keys in case_keys.cpp and cases/README.md) into Params.
// Every check happens here, before any step: a bad file throws InputError whose message names
// the file, the line, the key and what was expected.
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/input_error.h"
#include "app/case/parameter_table.h"
#include "engine/params.h"
#include "engine/time_step.h"

namespace droplab {

// `overrides` are "dotted.key=VALUE" strings from --set; VALUE is read as TOML (a bare word that
// is not valid TOML is taken as a string), and array elements are addressed by index
// (`fill.1.radius=7e-5`).
Case LoadCase(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from the text of a case file; `path` names it in messages and in Case.
Case LoadCaseText(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides = {});

// Refuses an interval between outputs (what: the key or option that set it) shorter than the
// first time step: every step would then be cut short to land on an output.
void CheckOutputInterval(const std::string& what, double interval, const StepLimits& first_step);

}  // namespace droplab

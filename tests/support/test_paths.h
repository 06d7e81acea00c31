#pragma once
// Where the tests find the case files and put their outputs.
#include <string>

namespace droplab::test {

std::string CasesDir();                         // cases/ in the source tree
std::string CasePath(const std::string& name);  // cases/<name>.toml
std::string TempOut(const std::string& name);   // a fresh folder under the temporary directory
std::string Slurp(const std::string& path);     // a file's bytes; empty when it cannot be read

}  // namespace droplab::test

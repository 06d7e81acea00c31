#include "support/test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace droplab::test {

std::string CasesDir() {
  const char* dir = std::getenv("DROPLAB_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/cases";
}

std::string CasePath(const std::string& name) { return CasesDir() + "/" + name + ".toml"; }

std::string TempOut(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("droplab_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace droplab::test

// The case-file loader with --set overrides. Input: any number of leading lines
// "--set KEY=VALUE", then the text of a case file. Every input must load or be refused with
// InputError; nothing else may escape, and nothing may be allocated for the particles.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/case/case_estimate.h"
#include "app/case/case_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  while (text.rfind("--set ", 0) == 0) {
    const std::size_t end = text.find('\n');
    sets.push_back(text.substr(6, end == std::string::npos ? std::string::npos : end - 6));
    text = end == std::string::npos ? "" : text.substr(end + 1);
  }
  try {
    const droplab::Case c = droplab::LoadCaseText(text, "fuzz.toml", sets);
    (void)droplab::EstimateCase(c);
  } catch (const droplab::InputError&) {
  }
  return 0;
}

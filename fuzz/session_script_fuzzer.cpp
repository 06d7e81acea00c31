// The session-script reader: every input is a list of valid commands, in line order, or an
// InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/interactive/session_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    int last = 0;
    for (const droplab::ScriptLine& line : droplab::ParseScript(in, "fuzz.session")) {
      if (line.number <= last) __builtin_trap();  // lines come in order, each once
      last = line.number;
    }
  } catch (const droplab::InputError&) {
  }
  return 0;
}

// The session-script reader: every input is a list of valid commands or a InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/interactive/session_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    for (const droplab::ScriptLine& line : droplab::ParseScript(in, "fuzz.session"))
      if (line.words.empty()) __builtin_trap();  // ParseScript promises words
  } catch (const droplab::InputError&) {
  }
  return 0;
}

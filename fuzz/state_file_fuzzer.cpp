// The state-file reader behind --restart, against a small walled box of two phases: every
// input is a state or a InputError naming the line.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/case/case_file.h"
#include "app/case/state_file.h"

namespace {

constexpr const char* kCase = R"(
[domain]
x_min = 0.0
x_max = 1e-4
y_min = 0.0
y_max = 1e-4
[particles]
dx = 1e-5
[walls.bottom]
layers = 3
[walls.left]
layers = 3
[[phases]]
name = "water"
density = 1000.0
viscosity = 1e-3
[[phases]]
name = "oil"
density = 800.0
viscosity = 3e-3
[[fill]]
phase = "water"
shape = "rectangle"
x_min = 0.0
x_max = 1e-4
y_min = 0.0
y_max = 1e-4
[surface]
sigma = 0.05
contact_angle = 60.0
main_phase = "oil"
[time]
end = 1e-3
output_interval = 1e-4
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const droplab::Params params = droplab::LoadCaseText(kCase, "fuzz_case.toml").params;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const droplab::State s = droplab::ReadState(in, "fuzz_state.csv", params);
    if (s.n_fluid <= 0) __builtin_trap();  // a state has particles
  } catch (const droplab::InputError&) {
  }
  return 0;
}

#include "view.h"

#include <sstream>

namespace droplab {

namespace {
template <typename Names, typename Enum>
bool ParseName(const Names& names, const std::string& name, Enum& out) {
  for (size_t k = 0; k < names.size(); ++k) {
    if (name == names[k]) {
      out = static_cast<Enum>(k);
      return true;
    }
  }
  return false;
}
}  // namespace

bool ParseColourMode(const std::string& name, ColourMode& mode) {
  return ParseName(kColourModeNames, name, mode);
}

bool ParseRenderStyle(const std::string& name, RenderStyle& style) {
  return ParseName(kRenderStyleNames, name, style);
}

bool ParseOverlays(const std::string& list, std::array<bool, kOverlayCount>& on, std::string& bad) {
  on.fill(false);
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty() || item == "none") continue;
    bool found = false;
    for (int k = 0; k < kOverlayCount; ++k) {
      if (item == kOverlayNames[k]) on[k] = found = true;
    }
    if (!found) {
      bad = item;
      return false;
    }
  }
  return true;
}

}  // namespace droplab

#include "view.h"

#include <sstream>

namespace droplab {

bool ParseColourMode(const std::string& name, ColourMode& mode) {
  for (size_t k = 0; k < kColourModeNames.size(); ++k) {
    if (name == kColourModeNames[k]) {
      mode = static_cast<ColourMode>(k);
      return true;
    }
  }
  return false;
}

bool ParseRenderStyle(const std::string& name, RenderStyle& style) {
  for (size_t k = 0; k < kRenderStyleNames.size(); ++k) {
    if (name == kRenderStyleNames[k]) {
      style = static_cast<RenderStyle>(k);
      return true;
    }
  }
  return false;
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

#pragma once
// The Plots panel's curves: each diagnostic that has a reference answer, against simulated time,
// with the reference drawn as a line. It keeps its own history of what the engine published.
#include <imgui.h>

#include <string>
#include <vector>

#include "engine/diagnostics.h"

namespace droplab {

class DiagnosticPlots {
 public:
  // Colours of the measured curve and of the reference line (RGBA, 0-255), for tests to look for.
  static constexpr ImU32 kCurveColour = IM_COL32(86, 180, 233, 255);     // Okabe-Ito sky blue
  static constexpr ImU32 kReferenceColour = IM_COL32(230, 159, 0, 255);  // Okabe-Ito orange

  void Clear();
  // Adds the published diagnostics at `time` once per new step.
  void Add(double time, long long step, const Diagnostics& measured);
  // Draws into the current window; calls `track(label, value)` after each plot's rectangle.
  template <class Track>
  void Draw(const Diagnostics& reference, Track&& track) {
    if (times_.empty()) ImGui::TextUnformatted("no diagnostics yet");
    for (size_t k = 0; k < names_.size(); ++k) {
      DrawOne(k, reference.Get(names_[k]));
      track(names_[k] + " plot",
            values_[k].empty() ? std::string() : std::to_string(values_[k].back()));
    }
  }

 private:
  void DrawOne(size_t k, double reference);

  std::vector<std::string> names_;           // the plotted diagnostics
  std::vector<double> times_;                // s
  std::vector<std::vector<double>> values_;  // per name, per time
  long long last_step_ = -1;
};

}  // namespace droplab

// The panels about what the frames show and where they go: View, Record, Plots.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/interactive/panels.h"
#include "render/frame_renderer.h"

namespace droplab {
namespace {

std::string Capitalised(const char* name) {
  std::string s = name;
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

const char* OnOff(bool on) { return on ? "on" : "off"; }

}  // namespace

void Panels::ViewPanel(const EngineStatus& status) {
  BeginWindow("View", false);
  const char* mode = kColourModeNames[static_cast<int>(view_.mode)];
  if (ImGui::BeginCombo("Mode", mode)) {
    for (size_t k = 0; k < kColourModeNames.size(); ++k) {
      if (ImGui::Selectable(kColourModeNames[k],
                            static_cast<int>(k) == static_cast<int>(view_.mode))) {
        view_.mode = static_cast<ColourMode>(k);
        Log(std::string("mode ") + kColourModeNames[k]);
      }
      Track(kColourModeNames[k], kColourModeNames[k]);
    }
    ImGui::EndCombo();
  }
  Track("Mode", kColourModeNames[static_cast<int>(view_.mode)]);
  const char* style = kRenderStyleNames[static_cast<int>(view_.style)];
  if (ImGui::BeginCombo("Style", style)) {
    for (size_t k = 0; k < kRenderStyleNames.size(); ++k) {
      if (ImGui::Selectable(kRenderStyleNames[k],
                            static_cast<int>(k) == static_cast<int>(view_.style))) {
        view_.style = static_cast<RenderStyle>(k);
        Log(std::string("style ") + kRenderStyleNames[k]);
      }
      Track(kRenderStyleNames[k], kRenderStyleNames[k]);
    }
    ImGui::EndCombo();
  }
  Track("Style", kRenderStyleNames[static_cast<int>(view_.style)]);
  const char* zooms[] = {"whole domain", "contact line", "custom"};
  if (ImGui::BeginCombo("Zoom", zooms[zoom_])) {
    for (int k = 0; k < (custom_zoom_ ? 3 : 2); ++k) {
      if (ImGui::Selectable(zooms[k], zoom_ == k)) zoom_ = k;
      Track(zooms[k], zooms[k]);
    }
    ImGui::EndCombo();
  }
  Track("Zoom", zooms[zoom_]);
  view_.zoom.reset();
  if (zoom_ == 1) view_.zoom = ContactLineZoom(status);
  if (zoom_ == 2) view_.zoom = custom_zoom_;
  for (int k = 0; k < kOverlayCount; ++k) {
    const std::string label = Capitalised(kOverlayNames[k]);
    if (k % 3) ImGui::SameLine();
    ImGui::Checkbox(label.c_str(), &view_.overlays[k]);
    Track(label, OnOff(view_.overlays[k]));
  }
  ImGui::Checkbox("Panels in frames", &show_panels_);
  Track("Panels in frames", OnOff(show_panels_));
  ImGui::SameLine();
  // Off by default: steps per second differ from run to run, and frames must not.
  ImGui::Checkbox("Speed", &show_speed_);
  Track("Speed", OnOff(show_speed_));
  EndWindow(false);
}

// The contact line: the right end of a drop's base (contact_right), or where the meniscus
// meets the left wall; a window 16 kernel supports along the wall (wider when the drop is
// taller than that allows), as deep across it as the frame's drawing area allows at that
// width, with the wall's particles (and a spacing) at its edge, so that the fluid above the
// line fills it rather than the inside of the wall.
std::optional<WorldRect> Panels::ContactLineZoom(const EngineStatus& status) const {
  const Params& p = case_.params;
  const PixelRect area = DrawingArea(view_);
  const double aspect = std::max(1.0, area.y1 - area.y0) / std::max(1.0, area.x1 - area.x0);
  double along_half = 8 * 2 * p.h();
  if (p.diagnostics == DiagnosticsKind::kDrop) {
    const Side w = p.diagnostics_wall;
    const double along = status.diagnostics.Get("contact_right");
    if (!std::isfinite(along)) return std::nullopt;
    const double behind = (p.walls[w].layers + 1) * p.dx;  // the wall, and a spacing
    // Deep enough for the whole drop (its height, and a tenth more), wide by the aspect.
    const double height = status.diagnostics.Get("height");
    const double fit = std::isfinite(height) ? behind + 1.1 * height : 0;
    if (w == kBottom || w == kTop) {
      const double depth = std::max(2 * along_half * aspect, fit);
      along_half = depth / aspect / 2;
      const double wall = w == kBottom ? p.domain_min.y() : p.domain_max.y();
      const double y0 = w == kBottom ? wall - behind : wall + behind - depth;
      return WorldRect{along - along_half, y0, along + along_half, y0 + depth};
    }
    // A side wall: the window is tall along it, and as wide as the aspect allows.
    const double depth = std::max(2 * along_half / aspect, fit);
    along_half = depth * aspect / 2;
    const double wall = w == kLeft ? p.domain_min.x() : p.domain_max.x();
    const double x0 = w == kLeft ? wall - behind : wall + behind - depth;
    return WorldRect{x0, along - along_half, x0 + depth, along + along_half};
  }
  if (p.diagnostics == DiagnosticsKind::kMeniscus) {
    const double y = p.meniscus_level + status.diagnostics.Get("rise_left");
    if (!std::isfinite(y)) return std::nullopt;
    const double x0 = p.domain_min.x() - (p.walls[kLeft].layers + 1) * p.dx;
    const double half_h = along_half * aspect;
    return WorldRect{x0, y - half_h, x0 + 2 * along_half, y + half_h};
  }
  return std::nullopt;
}

void Panels::RecordPanel() {
  BeginWindow("Record", true);
  ImGui::BeginDisabled(recording_);  // settings hold still while a recording runs
  ImGui::Checkbox("MP4", &record_.mp4);
  Track("MP4", OnOff(record_.mp4));
  ImGui::SameLine();
  ImGui::Checkbox("PNG", &record_.png);
  Track("PNG", OnOff(record_.png));
  ImGui::SetNextItemWidth(180);
  ImGui::InputText("Path", record_path_, sizeof record_path_, ImGuiInputTextFlags_AutoSelectAll);
  record_.path = record_path_;
  Track("Path", record_.path);
  ImGui::SetNextItemWidth(180);
  ImGui::SliderInt("Frame rate", &record_.fps, 1, 120, "%d fps");
  Track("Frame rate", std::to_string(record_.fps));
  ImGui::EndDisabled();
  // Simulated time between frames, whether recording or not; the value as shown, not the
  // float's binary tail, so frames land on round times.
  ImGui::SetNextItemWidth(180);
  if (ImGui::InputFloat("Frame interval (ms)", &frame_interval_ms_, 0, 0, "%.5f")) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%.5f", frame_interval_ms_);
    if (std::atof(shown) > 0) frame_interval_ = std::atof(shown) * 1e-3;
  }
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.6g", frame_interval_ * 1e3);
  Track("Frame interval (ms)", shown);
  if (!recording_) {
    if (ImGui::Button("Record")) record_request_ = true;
    Track("Record", "");
    ImGui::SameLine();
    ImGui::TextUnformatted(record_error_.empty() ? "not recording" : record_error_.c_str());
  } else {
    if (ImGui::Button("Stop recording")) record_request_ = false;
    Track("Stop recording", "");
    ImGui::SameLine();
    ImGui::Text("%lld frames", recorded_frames_);
  }
  EndWindow(true);
}

void Panels::PlotsPanel(const Diagnostics& reference) {
  BeginWindow("Plots", true);
  plots_.Draw(reference,
              [this](const std::string& label, const std::string& value) { Track(label, value); });
  EndWindow(true);
}

}  // namespace droplab

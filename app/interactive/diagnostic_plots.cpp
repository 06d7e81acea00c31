#include "app/interactive/diagnostic_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace droplab {
namespace {

double Shown(const std::string& name, double v) { return v * UnitOf(name).scale; }
const char* Unit(const std::string& name) { return UnitOf(name).unit; }

constexpr size_t kMaxSamples = 1024;

}  // namespace

void DiagnosticPlots::Clear() {
  names_.clear();
  times_.clear();
  values_.clear();
  last_step_ = -1;
}

void DiagnosticPlots::Add(double time, long long step, const Diagnostics& measured) {
  if (step == last_step_ || measured.names.empty()) return;
  last_step_ = step;
  if (names_.empty()) {
    // The case's shape measures: wall rise and centre level, or contact length, angles and
    // height; the contact lines' own angles, speeds and forces, the energies and errors that
    // follow them are for the series file.
    for (const std::string& n : measured.names) {
      if (n == "kinetic_energy" || n == "centroid_x" || n.starts_with("line_")) break;
      names_.push_back(n);
    }
    values_.assign(names_.size(), {});
  }
  if (times_.size() == kMaxSamples) {
    // Keep the whole run in view: drop every other sample, the same ones on every machine.
    for (size_t i = 0; 2 * i < times_.size(); ++i) {
      times_[i] = times_[2 * i];
      for (auto& v : values_) v[i] = v[2 * i];
    }
    times_.resize(kMaxSamples / 2);
    for (auto& v : values_) v.resize(kMaxSamples / 2);
  }
  times_.push_back(time);
  for (size_t k = 0; k < names_.size(); ++k) values_[k].push_back(measured.Get(names_[k]));
}

void DiagnosticPlots::DrawOne(size_t k, double reference) {
  const std::string& name = names_[k];
  const std::vector<double>& v = values_[k];
  const double last = v.empty() ? NAN : Shown(name, v.back());
  if (std::isfinite(reference))
    ImGui::Text("%s %.4g %s (reference %.4g)", name.c_str(), last, Unit(name),
                Shown(name, reference));
  else
    ImGui::Text("%s %.4g %s", name.c_str(), last, Unit(name));
  const ImVec2 size(300, 40);
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 hi(lo.x + size.x, lo.y + size.y);
  ImGui::Dummy(size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(lo, hi, IM_COL32(20, 20, 24, 255));
  // The vertical range holds every finite sample and the reference, padded a little.
  double y0 = INFINITY, y1 = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) y0 = std::min(y0, Shown(name, x)), y1 = std::max(y1, Shown(name, x));
  if (std::isfinite(reference)) {
    y0 = std::min(y0, Shown(name, reference));
    y1 = std::max(y1, Shown(name, reference));
  }
  if (!(y1 >= y0) || times_.empty()) return;
  const double pad = y1 > y0 ? 0.08 * (y1 - y0) : std::max(1e-9, 0.05 * std::abs(y0));
  y0 -= pad;
  y1 += pad;
  const double t0 = times_.front(), t1 = std::max(times_.back(), t0 + 1e-30);
  const auto at = [&](double t, double y) {
    return ImVec2(static_cast<float>(lo.x + (t - t0) / (t1 - t0) * size.x),
                  static_cast<float>(hi.y - (y - y0) / (y1 - y0) * size.y));
  };
  if (std::isfinite(reference)) {
    const float y = at(t0, Shown(name, reference)).y;
    for (float x = lo.x; x < hi.x; x += 8)  // dashed, so it reads as a reference, not data
      draw->AddLine(ImVec2(x, y), ImVec2(std::min(x + 5, hi.x), y), kReferenceColour, 1.5f);
  }
  std::vector<ImVec2> points;
  for (size_t i = 0; i < times_.size(); ++i) {
    if (std::isfinite(v[i])) {
      points.push_back(at(times_[i], Shown(name, v[i])));
    } else if (!points.empty()) {  // a gap where the diagnostic was undefined
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), kCurveColour, 0, 1.5f);
      points.clear();
    }
  }
  if (points.size() > 1)
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), kCurveColour, 0, 1.5f);
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", y1);
  draw->AddText(ImVec2(lo.x + 3, lo.y + 1), IM_COL32(200, 200, 200, 255), text);
  std::snprintf(text, sizeof text, "%.3g", y0);
  draw->AddText(ImVec2(lo.x + 3, hi.y - ImGui::GetFontSize() - 1), IM_COL32(200, 200, 200, 255),
                text);
  if (times_.back() > t0) {
    std::snprintf(text, sizeof text, "%.3g ms", times_.back() * 1e3);
    const ImVec2 w = ImGui::CalcTextSize(text);
    draw->AddText(ImVec2(hi.x - w.x - 3, hi.y - w.y - 1), IM_COL32(200, 200, 200, 255), text);
  }
}

}  // namespace droplab

#include "panels.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "case_file.h"

namespace droplab {
namespace {

std::string Str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const char* kCases[] = {"tank", "wetting", "shear"};

}  // namespace

Panels::Panels(EngineThread& engine, View& view) : engine_(engine), view_(view) {
  ResetTo("", engine.CurrentParams());
}

void Panels::ResetTo(const std::string& case_path, const Params& params) {
  params_ = params;
  if (!case_path.empty()) case_path_ = case_path;
  contact_angle_ = static_cast<float>(params.ShownContactAngle());
  sigma_ = static_cast<float>(params.sigma);
  damping_ = static_cast<float>(params.damping_rate);
  history_.clear();
  playing_ = false;
}

void Panels::Log(const std::string& line) {
  log_.push_back(line);
  if (log_.size() > 200) log_.erase(log_.begin());
}

void Panels::Track(const std::string& label, const std::string& value) {
  widgets_[label] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), value};
}

void Panels::Draw(const EngineStatus& status, double reference) {
  widgets_.clear();
  CasePanel();
  ParametersPanel();
  RunPanel(status);
  ViewPanel(status);
  PlotsPanel(status, reference);
  LogPanel();
}

void Panels::CasePanel() {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::Begin("Case", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  Track("Case##title", "");
  const std::string current = std::filesystem::path(case_path_).stem().string();
  if (ImGui::BeginCombo("Case", current.c_str())) {
    for (const char* c : kCases) {
      if (ImGui::Selectable(c, current == c)) {
        const std::string path = std::filesystem::path(case_path_).parent_path().string() + "/" + c + ".toml";
        try {
          const Case loaded = LoadCase(path);
          engine_.Send({EngineCommand::kReset, 0, -1, std::make_shared<Params>(loaded.params)});
          ResetTo(path, loaded.params);
          Log("loaded " + path);
        } catch (const CaseError& e) {
          Log(std::string("error: ") + e.what());
        }
      }
      Track(c, c);
    }
    ImGui::EndCombo();
  }
  Track("Case", current);
  if (ImGui::Button("Reset")) {
    engine_.Send({EngineCommand::kReset, 0, -1, std::make_shared<Params>(params_)});
    ResetTo("", params_);
    Log("reset");
  }
  Track("Reset", "");
  ImGui::End();
}

void Panels::ParametersPanel() {
  ImGui::SetNextWindowPos(ImVec2(10, 110), ImGuiCond_Always);
  ImGui::Begin("Parameters", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (ImGui::SliderFloat("Contact angle", &contact_angle_, 1.0f, 179.0f, "%.1f deg")) {
    engine_.Send({EngineCommand::kSetContactAngle, contact_angle_});
    Log("contact angle " + Str(contact_angle_) + " deg");
  }
  Track("Contact angle", Str(contact_angle_));
  if (ImGui::SliderFloat("Surface tension", &sigma_, 0.001f, 0.2f, "%.4f N/m")) {
    engine_.Send({EngineCommand::kSetSurfaceTension, sigma_});
    Log("surface tension " + Str(sigma_) + " N/m");
  }
  Track("Surface tension", Str(sigma_));
  if (ImGui::SliderFloat("Damping", &damping_, 0.0f, 2e4f, "%.0f 1/s")) {
    engine_.Send({EngineCommand::kSetDamping, damping_});
    Log("damping " + Str(damping_) + " 1/s");
  }
  Track("Damping", Str(damping_));
  ImGui::End();
}

void Panels::RunPanel(const EngineStatus& status) {
  ImGui::SetNextWindowPos(ImVec2(10, 230), ImGuiCond_Always);
  ImGui::Begin("Run", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (ImGui::Button("Play")) {
    playing_ = true;
    Log("play");
  }
  Track("Play", "");
  ImGui::SameLine();
  if (ImGui::Button("Pause")) {
    playing_ = false;
    Log("pause");
  }
  Track("Pause", "");
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    playing_ = false;
    engine_.Send({EngineCommand::kStep});
    Log("step");
  }
  Track("Step", "");
  ImGui::SetNextItemWidth(110);
  ImGui::InputFloat("Until (ms)", &until_ms_, 0, 0, "%.4f");
  Track("Until (ms)", Str(until_ms_));
  ImGui::SameLine();
  if (ImGui::Button("Go")) {
    stop_at_ = std::stod(Str(until_ms_)) * 1e-3;  // the value as shown, not the float's binary tail
    playing_ = status.time < *stop_at_;
    Log("run until " + Str(until_ms_) + " ms");
  }
  Track("Go", "");
  if (stop_at_ && status.time >= *stop_at_ - 1e-12) {
    playing_ = false;
    stop_at_.reset();
  }
  ImGui::Text("t = %.4f ms, step %lld", status.time * 1e3, static_cast<long long>(status.step));
  Track("Time", Str(status.time));
  ImGui::Text("%s", playing_ ? "playing" : "paused");
  Track("State", playing_ ? "playing" : "paused");
  if (!status.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", status.error.c_str());
  ImGui::End();
}

void Panels::ViewPanel(const EngineStatus& status) {
  ImGui::SetNextWindowPos(ImVec2(10, 365), ImGuiCond_Always);
  ImGui::Begin("View", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  const char* mode = kColourModeNames[static_cast<int>(view_.mode)];
  if (ImGui::BeginCombo("Mode", mode)) {
    for (size_t k = 0; k < kColourModeNames.size(); ++k) {
      if (ImGui::Selectable(kColourModeNames[k], static_cast<int>(k) == static_cast<int>(view_.mode))) {
        view_.mode = static_cast<ColourMode>(k);
        Log(std::string("mode ") + kColourModeNames[k]);
      }
      Track(kColourModeNames[k], kColourModeNames[k]);
    }
    ImGui::EndCombo();
  }
  Track("Mode", kColourModeNames[static_cast<int>(view_.mode)]);
  const char* zooms[] = {"whole domain", "contact line"};
  if (ImGui::BeginCombo("Zoom", zooms[zoom_])) {
    for (int k = 0; k < 2; ++k) {
      if (ImGui::Selectable(zooms[k], zoom_ == k)) zoom_ = k;
      Track(zooms[k], zooms[k]);
    }
    ImGui::EndCombo();
  }
  Track("Zoom", zooms[zoom_]);
  // The contact line: the right end of a drop's base, or where the meniscus meets the left
  // wall; a window 16 kernel supports wide with the frame's aspect.
  view_.zoom.reset();
  if (zoom_ == 1) {
    const Params& p = params_;
    const double half_w = 8 * 2 * p.h(), half_h = half_w * view_.height / view_.width;
    Vec2 at(NAN, NAN);
    if (p.diagnostics == DiagnosticsKind::kDrop)
      at = Vec2(status.diagnostics.Get("centroid_x") + 0.5 * status.diagnostics.Get("contact_length"), p.domain_min.y());
    if (p.diagnostics == DiagnosticsKind::kMeniscus)
      at = Vec2(p.domain_min.x(), p.meniscus_level + status.diagnostics.Get("rise_left"));
    if (at.allFinite()) view_.zoom = WorldRect{at.x() - half_w, at.y() - half_h, at.x() + half_w, at.y() + half_h};
  }
  ImGui::Checkbox("Interface", &view_.overlays[kOverlayInterface]);
  Track("Interface", view_.overlays[kOverlayInterface] ? "on" : "off");
  ImGui::Checkbox("Caption", &view_.overlays[kOverlayCaption]);
  Track("Caption", view_.overlays[kOverlayCaption] ? "on" : "off");
  ImGui::End();
}

void Panels::PlotsPanel(const EngineStatus& status, double reference) {
  if (!status.diagnostics.names.empty()) {
    plotted_ = status.diagnostics.names.front();
    const double v = status.diagnostics.values.front();
    if (std::isfinite(v) && (history_.empty() || status.step > 0)) history_.push_back(static_cast<float>(v));
    if (history_.size() > 600) history_.erase(history_.begin());
  }
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 330, 10), ImGuiCond_Always);
  ImGui::Begin("Plots", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!history_.empty()) {
    const float last = history_.back();
    ImGui::PlotLines(plotted_.c_str(), history_.data(), static_cast<int>(history_.size()), 0, nullptr,
                     FLT_MAX, FLT_MAX, ImVec2(220, 80));
    ImGui::Text("%s = %.4g (reference %.4g)", plotted_.c_str(), last, reference);
  } else {
    ImGui::Text("no diagnostics yet");
  }
  ImGui::End();
}

void Panels::LogPanel() {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 330, size.y - 130), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(320, 120), ImGuiCond_Always);
  ImGui::Begin("Log");
  const size_t from = log_.size() > 5 ? log_.size() - 5 : 0;
  for (size_t k = from; k < log_.size(); ++k) ImGui::TextUnformatted(log_[k].c_str());
  ImGui::End();
}

}  // namespace droplab

#include "app/interactive/panels.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "app/case/case_file.h"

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
  ResetTo("", {}, engine.CurrentParams());
}

void Panels::ResetTo(const std::string& case_path, const std::vector<std::string>& overrides,
                     const Params& params) {
  params_ = params;
  if (!case_path.empty()) {
    case_path_ = case_path;
    overrides_ = overrides;
    std::snprintf(case_file_, sizeof case_file_, "%s", case_path.c_str());
  }
  live_.clear();
  contact_angle_ = static_cast<float>(params.ShownContactAngle());
  sigma_ = static_cast<float>(params.sigma);
  damping_ = static_cast<float>(params.damping_rate);
  shear_peak_ = params.events.empty() ? 0.0f : static_cast<float>(params.events.front().peak_speed);
  dx_um_ = static_cast<float>(params.dx * 1e6);
  frame_interval_ = params.output_interval;
  frame_interval_ms_ = static_cast<float>(frame_interval_ * 1e3);
  plots_.Clear();
  playing_ = false;
  stop_at_.reset();
}

void Panels::Log(const std::string& line) {
  log_.push_back(line);
  if (log_.size() > 200) log_.erase(log_.begin());
}

void Panels::Track(const std::string& label, const std::string& value) {
  WidgetInfo w;
  w.min = ImGui::GetItemRectMin();
  w.max = ImGui::GetItemRectMax();
  w.value = value;
  widgets_[label] = w;
}

void Panels::TrackSlider(const std::string& label, const std::string& value, float v_min,
                         float v_max) {
  Track(label, value);
  WidgetInfo& w = widgets_[label];
  w.slider = true;
  w.v_min = v_min;
  w.v_max = v_max;
  w.frame_x0 = w.min.x;
  w.frame_x1 = w.min.x + ImGui::CalcItemWidth();  // the frame; the label follows it
}

void Panels::Send(const EngineCommand& c, bool live) {
  engine_.Send(c);
  if (live) live_.insert_or_assign(static_cast<int>(c.kind), c);
}

void Panels::BeginWindow(const char* title, bool right) {
  const float w = ImGui::GetIO().DisplaySize.x;
  if (right)
    ImGui::SetNextWindowPos(ImVec2(w - 10, next_y_[1]), ImGuiCond_Always, ImVec2(1, 0));
  else
    ImGui::SetNextWindowPos(ImVec2(10, next_y_[0]), ImGuiCond_Always);
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  Track(std::string(title) + "##title", "");  // the title bar
}

void Panels::EndWindow(bool right) {
  next_y_[right] += ImGui::GetWindowHeight() + 6;
  ImGui::End();
}

std::optional<bool> Panels::TakeRecordRequest() {
  std::optional<bool> r = record_request_;
  record_request_.reset();
  return r;
}

void Panels::SetRecording(bool on, long long frames, const std::string& error) {
  if (on != recording_)
    Log(on ? "recording " + record_.path
           : "recording stopped, " + std::to_string(frames) + " frames");
  recording_ = on;
  recorded_frames_ = frames;
  if (!error.empty() && error != record_error_) Log("error: " + error);
  record_error_ = error;
}

void Panels::Draw(const EngineStatus& status, const Diagnostics& reference) {
  widgets_.clear();
  next_y_[0] = 34;  // below the frame's caption, which starts at the top left
  next_y_[1] = 10;
  if (!status.error.empty() && status.error != last_error_) Log("warning: " + status.error);
  last_error_ = status.error;
  plots_.Add(status.time, status.step, status.diagnostics);
  CasePanel();
  ParametersPanel();
  RunPanel(status);
  ViewPanel(status);
  PlotsPanel(reference);
  RecordPanel();
  LogPanel();
}

void Panels::Load(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    const Case loaded = LoadCase(path, overrides);
    engine_.Send({EngineCommand::kReset, 0, -1, std::make_shared<Params>(loaded.params)});
    ResetTo(path, overrides, loaded.params);
    view_.case_name = loaded.name;
    Log("loaded " + path);
  } catch (const CaseError& e) {
    Log(std::string("error: ") + e.what());
  }
}

void Panels::CasePanel() {
  BeginWindow("Case", false);
  const std::string current = std::filesystem::path(case_path_).stem().string();
  if (ImGui::BeginCombo("Case", current.c_str())) {
    for (const char* c : kCases) {
      if (ImGui::Selectable(c, current == c))
        Load(
            (std::filesystem::path(case_path_).parent_path() / (std::string(c) + ".toml")).string(),
            {});
      Track(c, c);
    }
    ImGui::EndCombo();
  }
  Track("Case", current);
  ImGui::InputText("Case file", case_file_, sizeof case_file_, ImGuiInputTextFlags_AutoSelectAll);
  Track("Case file", case_file_);
  if (ImGui::Button("Load")) Load(case_file_, {});
  Track("Load", "");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    engine_.Send({EngineCommand::kReset, 0, -1, std::make_shared<Params>(params_)});
    ResetTo("", {}, params_);
    Log("reset");
  }
  Track("Reset", "");
  EndWindow(false);
}

void Panels::ParametersPanel() {
  BeginWindow("Parameters", false);
  // 240 pixels wide: under a degree a pixel, so a drag reaches every whole degree.
  ImGui::PushItemWidth(240);
  if (ImGui::SliderFloat("Contact angle", &contact_angle_, 1.0f, 179.0f, "%.0f deg")) {
    Send({EngineCommand::kSetContactAngle, contact_angle_}, true);
    Log("contact angle " + Str(contact_angle_) + " deg");
  }
  TrackSlider("Contact angle", Str(contact_angle_), 1.0f, 179.0f);
  if (ImGui::SliderFloat("Surface tension", &sigma_, 0.001f, 0.2f, "%.4f N/m")) {
    Send({EngineCommand::kSetSurfaceTension, sigma_}, true);
    Log("surface tension " + Str(sigma_) + " N/m");
  }
  TrackSlider("Surface tension", Str(sigma_), 0.001f, 0.2f);
  // The shear flow exists only in cases with a shear event; before it, a new peak is what the
  // event will impose; after it, the flow is imposed again at once with the new peak.
  ImGui::BeginDisabled(params_.events.empty());
  if (ImGui::SliderFloat("Shear peak", &shear_peak_, 0.0f, 3.0f, "%.2f m/s")) {
    Send({EngineCommand::kSetShearPeak, shear_peak_}, true);
    Log("shear peak " + Str(shear_peak_) + " m/s");
  }
  ImGui::EndDisabled();
  TrackSlider("Shear peak", Str(shear_peak_), 0.0f, 3.0f);
  if (ImGui::SliderFloat("Damping", &damping_, 0.0f, 2e4f, "%.0f 1/s")) {
    Send({EngineCommand::kSetDamping, damping_}, true);
    Log("damping " + Str(damping_) + " 1/s");
  }
  TrackSlider("Damping", Str(damping_), 0.0f, 2e4f);
  // A new particle spacing builds the case again (from time 0), keeping the live changes.
  ImGui::SliderFloat("Spacing", &dx_um_, 2.0f, 20.0f, "%.2f um");
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    std::vector<std::string> overrides = overrides_;
    overrides.push_back("particles.dx=" + Str(dx_um_ * 1e-6));
    try {
      const Case loaded = LoadCase(case_path_, overrides);
      engine_.Send({EngineCommand::kReset, 0, -1, std::make_shared<Params>(loaded.params)});
      for (const auto& [kind, c] : live_) engine_.Send(c);
      params_ = loaded.params;
      plots_.Clear();
      playing_ = false;
      Log("spacing " + Str(dx_um_) + " um: reset");
    } catch (const CaseError& e) {
      Log(std::string("error: ") + e.what());
      dx_um_ = static_cast<float>(params_.dx * 1e6);
    }
  }
  TrackSlider("Spacing", Str(dx_um_), 2.0f, 20.0f);
  ImGui::PopItemWidth();
  EndWindow(false);
}

void Panels::RunPanel(const EngineStatus& status) {
  BeginWindow("Run", false);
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
  if (playing_ && status.time >= params_.t_end) {
    playing_ = false;
    Log("reached time.end");
  }
  ImGui::Text("t = %.4f ms, step %lld", status.time * 1e3, static_cast<long long>(status.step));
  Track("Time", Str(status.time));
  ImGui::Text("%s", playing_ ? "playing" : "paused");
  Track("State", playing_ ? "playing" : "paused");
  if (show_speed_) {
    ImGui::SameLine();
    ImGui::Text(", %.0f steps/s", status.steps_per_second);
  }
  if (!status.error.empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", status.error.c_str());
  EndWindow(false);
}

void Panels::LogPanel() {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 10, size.y - 10), ImGuiCond_Always, ImVec2(1, 1));
  ImGui::SetNextWindowSize(ImVec2(320, 120), ImGuiCond_Always);
  ImGui::Begin("Log");
  Track("Log##title", "");
  const size_t from = log_.size() > 5 ? log_.size() - 5 : 0;
  for (size_t k = from; k < log_.size(); ++k) ImGui::TextUnformatted(log_[k].c_str());
  ImGui::End();
}

}  // namespace droplab

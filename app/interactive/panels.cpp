#include "app/interactive/panels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/case/case_file.h"
#include "app/case/shown_wall.h"

namespace droplab {
namespace {

// The case files beside `case_path` (the cases/ folder for the shipped ones), by name.
std::vector<std::string> CasesBeside(const std::string& case_path) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(case_path).parent_path();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder.empty() ? "." : folder, ec))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string Lowercase(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

// The unit a widget shows, the last word of its format ("%.2f um" -> "um").
std::string ShownUnit(const Widget& w) { return w.format.substr(w.format.rfind(' ') + 1); }

// Whether the case has the element a key of an array of tables is shown for (the first).
bool HasElement(const Params& p, const Key& k) {
  return k.array().empty() || ArraySize(p, k.array()) > 0;
}

}  // namespace

Panels::Panels(EngineThread& engine, View& view) : engine_(engine), view_(view) {
  ResetTo("", {}, engine.CurrentCase());
}

void Panels::ResetTo(const std::string& case_path, const std::vector<std::string>& overrides,
                     const Case& c) {
  case_ = c;
  if (!case_path.empty()) {
    case_path_ = case_path;
    overrides_ = overrides;
    std::snprintf(case_file_, sizeof case_file_, "%s", case_path.c_str());
  }
  live_.clear();
  sliders_.clear();
  for (const Key& k : CaseKeys())
    if (k.widget)
      sliders_[k.path] = HasElement(c.params, k)
                             ? static_cast<float>(std::get<double>(k.get(c, 0)) * k.widget->scale)
                             : 0.0f;
  selected_wall_ = kLeft;
  while (selected_wall_ < kTop && !c.params.walls[selected_wall_].present) ++selected_wall_;
  frame_interval_ = c.run.output_interval;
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

void Panels::Send(const EngineCommand& c) {
  engine_.Send(c);
  live_.insert_or_assign(c.key, c);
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
  if (right) right_width_ = std::max(right_width_, ImGui::GetWindowWidth() + 10);
  ImGui::End();
}

void Panels::SetPlaying(bool on) {
  if (on == playing_) return;
  playing_ = on;
  Log(on ? "play" : "pause");
}

void Panels::Reset() {
  engine_.Send({EngineCommand::kReset, 0, std::make_shared<Case>(case_)});
  ResetTo("", {}, case_);
  Log("reset");
}

void Panels::SetCustomZoom(std::optional<WorldRect> r) {
  custom_zoom_ = r;
  zoom_ = r ? 2 : 0;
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
  right_width_ = 0;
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
  // The colour bar keeps clear of the right-hand panels while they are in the frame.
  view_.bar_inset = show_panels_ ? static_cast<int>(right_width_) : 0;
}

void Panels::Load(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    const Case loaded = LoadCase(path, overrides);
    engine_.Send({EngineCommand::kReset, 0, std::make_shared<Case>(loaded)});
    ResetTo(path, overrides, loaded);
    view_.case_name = loaded.name;
    Log("loaded " + path);
  } catch (const InputError& e) {
    Log(std::string("error: ") + e.what());
  }
}

void Panels::CasePanel() {
  BeginWindow("Case", false);
  const std::string current = std::filesystem::path(case_path_).stem().string();
  if (ImGui::BeginCombo("Case", current.c_str())) {
    for (const std::string& c : CasesBeside(case_path_)) {
      if (ImGui::Selectable(c.c_str(), current == c))
        Load((std::filesystem::path(case_path_).parent_path() / (c + ".toml")).string(), {});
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
  if (ImGui::Button("Reset")) Reset();
  Track("Reset", "");
  EndWindow(false);
}

void Panels::ParametersPanel() {
  BeginWindow("Parameters", false);
  ImGui::PushItemWidth(240);
  if (WallsDiffer(case_.params)) WallSelector();
  for (const Key& k : CaseKeys())
    if (k.widget && (!k.shown || k.shown(case_.params)) && OnSelectedWall(k)) ParameterSlider(k);
  ImGui::PopItemWidth();
  EndWindow(false);
}

void Panels::WallSelector() {
  const auto name = [](int side) {
    std::string n = kSideNames[side];
    n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
    return n;
  };
  if (ImGui::BeginCombo("Wall", name(selected_wall_).c_str())) {
    for (int side = 0; side < 4; ++side) {
      if (!case_.params.walls[side].present) continue;
      if (ImGui::Selectable(name(side).c_str(), side == selected_wall_)) selected_wall_ = side;
      Track(name(side), name(side));
    }
    ImGui::EndCombo();
  }
  Track("Wall", name(selected_wall_));
}

// A key of one wall ("walls.left.contact_angle") is shown for the selected wall only.
bool Panels::OnSelectedWall(const Key& k) const {
  if (k.path.rfind("walls.", 0) != 0) return true;
  return k.path.rfind(std::string("walls.") + kSideNames[selected_wall_] + ".", 0) == 0;
}

// One slider of the parameter table. A live key acts on the running simulation as it is dragged
// (of an array of tables, on every element: the shear peak of every event, the pending ones what
// they will impose); any other builds the case again from time 0 when let go, keeping the live
// changes. A key of an array the case does not have is shown disabled.
void Panels::ParameterSlider(const Key& k) {
  const Widget& w = *k.widget;
  float& v = sliders_[k.path];
  const double si = v * (1 / w.scale);
  ImGui::BeginDisabled(!HasElement(case_.params, k));
  const bool changed = ImGui::SliderFloat(w.label.c_str(), &v, w.min, w.max, w.format.c_str());
  ImGui::EndDisabled();
  if (k.live) {
    if (changed) {
      Send({k.path, static_cast<double>(v) * (1 / w.scale)});
      Log(Lowercase(w.label) + " " + ShowNumber(v) + " " + ShownUnit(w));
    }
  } else if (ImGui::IsItemDeactivatedAfterEdit()) {
    std::vector<std::string> overrides = overrides_;
    overrides.push_back(k.path + "=" + ShowNumber(v * (1 / w.scale)));
    try {
      const Case loaded = LoadCase(case_path_, overrides);
      engine_.Send({EngineCommand::kReset, 0, std::make_shared<Case>(loaded)});
      for (const auto& [key, c] : live_) engine_.Send(c);
      case_ = loaded;
      plots_.Clear();
      playing_ = false;
      Log(Lowercase(w.label) + " " + ShowNumber(v) + " " + ShownUnit(w) + ": reset");
    } catch (const InputError& e) {
      Log(std::string("error: ") + e.what());
      v = static_cast<float>(si * w.scale);
    }
  }
  TrackSlider(w.label, ShowNumber(v), w.min, w.max);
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
  Track("Until (ms)", ShowNumber(until_ms_));
  ImGui::SameLine();
  if (ImGui::Button("Go")) {
    stop_at_ =
        std::stod(ShowNumber(until_ms_)) * 1e-3;  // the value as shown, not the float's binary tail
    playing_ = status.time < *stop_at_;
    Log("run until " + ShowNumber(until_ms_) + " ms");
  }
  Track("Go", "");
  if (stop_at_ && status.time >= *stop_at_ - 1e-12) {
    playing_ = false;
    stop_at_.reset();
  }
  if (playing_ && status.time >= case_.run.t_end) {
    playing_ = false;
    Log("reached time.end");
  }
  ImGui::Text("t = %.4f ms, step %lld", status.time * 1e3, static_cast<long long>(status.step));
  Track("Time", ShowNumber(status.time));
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

#pragma once
// The application's Dear ImGui panels: Case, Parameters, Run, View, Plots, Log. They read the
// engine's status and send it commands; nothing else. Each widget's screen rectangle and shown
// value are kept by label, so scripted sessions can aim at it and check it.
#include <imgui.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine_thread.h"
#include "render/view.h"

namespace droplab {

struct WidgetInfo {
  ImVec2 min, max;
  std::string value;
};

class Panels {
 public:
  Panels(EngineThread& engine, View& view);
  // Call between ImGui::NewFrame and ImGui::Render. `reference` is the analytic answer of
  // the plotted diagnostic (NaN when none).
  void Draw(const EngineStatus& status, double reference);
  void ResetTo(const std::string& case_path, const Params& params);

  bool playing() const { return playing_; }
  const std::map<std::string, WidgetInfo>& widgets() const { return widgets_; }
  void Log(const std::string& line);

 private:
  void Track(const std::string& label, const std::string& value);
  void CasePanel();
  void ParametersPanel();
  void RunPanel(const EngineStatus& status);
  void ViewPanel(const EngineStatus& status);
  void PlotsPanel(const EngineStatus& status, double reference);
  void LogPanel();

  EngineThread& engine_;
  View& view_;
  Params params_;
  std::string case_path_;
  float contact_angle_ = 60, sigma_ = 0.05f, damping_ = 0;
  float until_ms_ = 0;
  bool playing_ = false;
  std::optional<double> stop_at_;  // s; playing pauses there (Run until)
  int zoom_ = 0;                   // 0 whole domain, 1 contact line
  std::vector<float> history_;
  std::string plotted_;
  std::vector<std::string> log_;
  std::map<std::string, WidgetInfo> widgets_;
};

}  // namespace droplab

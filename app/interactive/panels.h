#pragma once
// The application's Dear ImGui panels: Case, Parameters, Run, View, Record, Plots, Log. They read
// the engine's status and send it commands; what to record and how often to draw they leave to
// the caller (record_request(), frame_interval()). Each widget's screen rectangle and shown value
// are kept by label, so scripted sessions can aim at it and check it.
#include <imgui.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/case/parameter_table.h"
#include "app/interactive/diagnostic_plots.h"
#include "app/interactive/engine_thread.h"
#include "render/view.h"

namespace droplab {

struct WidgetInfo {
  ImVec2 min, max;
  std::string value;
  // Sliders: the value range and the horizontal extent of the slider's frame (without its
  // label), so a drag can aim at a value.
  float v_min = 0, v_max = 0, frame_x0 = 0, frame_x1 = 0;
  bool slider = false;
};

struct RecordSettings {
  bool mp4 = true, png = false;
  std::string path = "recording";  // MP4: PATH.mp4; PNG: PATH/frame_00000.png ...
  int fps = 30;
};

// The smallest frame that holds every panel of any case (tests/interactive/panels_test.cpp).
inline constexpr int kPanelsWidth = 1280, kPanelsHeight = 720;

class Panels {
 public:
  Panels(EngineThread& engine, View& view);
  // Call between ImGui::NewFrame and ImGui::Render. `reference` holds the analytic answers for
  // the current parameters (empty when the case has none).
  void Draw(const EngineStatus& status, const Diagnostics& reference);
  // A new case: the sliders take its values, the plots start again, paused.
  void ResetTo(const std::string& case_path, const std::vector<std::string>& overrides,
               const Case& c);

  bool playing() const { return playing_; }
  bool show_panels() const { return show_panels_; }
  // What the window's keys and mouse do (app/gui): as the Play/Pause buttons, the Reset button
  // and the "Panels in frames" box; a zoom rectangle of the mouse's ("custom" in the Zoom box),
  // or none to show the whole domain again.
  void SetPlaying(bool on);
  void Reset();
  void SetShowPanels(bool on) { show_panels_ = on; }
  void SetCustomZoom(std::optional<WorldRect> r);
  std::optional<double> stop_at() const { return stop_at_; }  // the Run panel's "Until", s

  double frame_interval() const { return frame_interval_; }  // s of simulated time a frame
  // Where the next frame's stepping ends when playing: a frame interval on, or the Run panel's
  // "Until" time if that comes first.
  double NextFrameTime(double now) const {
    return stop_at_ ? std::min(now + frame_interval_, *stop_at_) : now + frame_interval_;
  }
  const RecordSettings& record_settings() const { return record_; }
  // true: start recording, false: stop; set by the Record panel's buttons, taken once.
  std::optional<bool> TakeRecordRequest();
  // What the caller did with the request: recording or not, frames written, an error.
  void SetRecording(bool on, long long frames, const std::string& error = "");

  const std::map<std::string, WidgetInfo>& widgets() const { return widgets_; }
  void Log(const std::string& line);

 private:
  void Track(const std::string& label, const std::string& value);
  void TrackSlider(const std::string& label, const std::string& value, float v_min, float v_max);
  void Send(const EngineCommand& c);
  void ParameterSlider(const Key& key);
  void WallSelector();
  bool OnSelectedWall(const Key& key) const;
  void Load(const std::string& path, const std::vector<std::string>& overrides);
  void CasePanel();
  void ParametersPanel();
  void RunPanel(const EngineStatus& status);
  void ViewPanel(const EngineStatus& status);
  void RecordPanel();
  void PlotsPanel(const Diagnostics& reference);
  void LogPanel();
  std::optional<WorldRect> ContactLineZoom(const EngineStatus& status) const;
  // Windows stack down the left or right edge in the order they are drawn.
  void BeginWindow(const char* title, bool right);
  void EndWindow(bool right);

  EngineThread& engine_;
  View& view_;
  Case case_;  // as the engine was last reset to
  std::string case_path_;
  std::vector<std::string> overrides_;  // the case's `--set`-style overrides
  // The live changes since the case was loaded, by key: a case built again replays them.
  std::map<std::string, EngineCommand> live_;
  // The Parameters panel's sliders, by key, in shown units (the table's widget scale).
  std::map<std::string, float> sliders_;
  // Where the walls differ, the one wall whose sliders the Parameters panel shows (its "Wall"
  // box): twelve sliders of four walls pushed the panels below them out of a 1280x720 frame.
  int selected_wall_ = kLeft;
  char case_file_[256] = "";
  float until_ms_ = 0;
  float frame_interval_ms_ = 0;  // as shown
  double frame_interval_ = 0;    // s, exactly the case's output interval until edited
  bool playing_ = false, show_panels_ = true, show_speed_ = false;
  std::optional<double> stop_at_;  // s; playing pauses there (Run until)
  std::string last_error_;
  int zoom_ = 0;  // 0 whole domain, 1 contact line, 2 custom (custom_zoom_)
  std::optional<WorldRect> custom_zoom_;
  float right_width_ = 0;  // of the right-hand column this frame; the colour bar keeps clear
  RecordSettings record_;
  char record_path_[256] = "recording";
  std::optional<bool> record_request_;
  bool recording_ = false;
  long long recorded_frames_ = 0;
  std::string record_error_;
  DiagnosticPlots plots_;
  std::vector<std::string> log_;
  std::map<std::string, WidgetInfo> widgets_;
  float next_y_[2] = {34, 10};  // where the next window goes, left and right column
};

}  // namespace droplab

#include "app/interactive/session.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/case/case_file.h"
#include "app/case/run_driver.h"
#include "app/interactive/engine_thread.h"
#include "app/interactive/interactive_core.h"
#include "app/interactive/panels.h"
#include "app/interactive/session_script.h"
#include "render/frame_renderer.h"

namespace droplab {
namespace {

constexpr int kEnterKey = 13;

struct SessionInterrupted {
  int line;
};
struct SessionClosed {  // the window it ran in was closed (droplab gui --session)
  int line;
};

// One frame of synthetic input: the pointer at p.
FrameInput At(ImVec2 p, bool down = false, bool ctrl = false) {
  FrameInput in;
  in.mouse_x = p.x;
  in.mouse_y = p.y;
  in.left_down = down;
  in.ctrl = ctrl;
  return in;
}

class Session {
 public:
  Session(std::string file, int width, int height, std::string out,
          std::vector<std::string> overrides, std::function<bool(const droplab::Frame&)> present)
      : file_(std::move(file)),
        out_(std::move(out)),
        command_line_overrides_(std::move(overrides)),
        present_(std::move(present)),
        core_(width, height) {}

  void Run(const std::vector<ScriptLine>& lines) {
    std::string error;
    if (!core_.Start(
            1.0f, [](ImGuiIO& io) { io.KeyMap[ImGuiKey_Enter] = kEnterKey; }, &error))
      throw InputError("renderer: " + error);
    for (const ScriptLine& l : lines) {
      line_ = l.number;
      if (Execute(l.command)) break;
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_) + ": " + what);
  }

  const WidgetInfo& Widget(const std::string& label) const {
    const auto it = core_.panels().widgets().find(label);
    if (it == core_.panels().widgets().end()) Fail("no widget \"" + label + "\" on screen");
    const WidgetInfo& w = it->second;
    if (w.min.x < 0 || w.min.y < 0 || w.max.x > core_.view().width ||
        w.max.y > core_.view().height) {
      const bool small = core_.view().width < kPanelsWidth || core_.view().height < kPanelsHeight;
      Fail("widget \"" + label + "\" lies outside the " + std::to_string(core_.view().width) + "x" +
           std::to_string(core_.view().height) + " frame" +
           (small ? ": the panels need a larger --size (1280x720 holds them all)"
                  : " (a defect: the panels are meant to fit 1280x720; please report the case)"));
    }
    return w;
  }

  ImVec2 Centre(const std::string& label) const {
    const WidgetInfo& w = Widget(label);
    return ImVec2(std::floor(0.5f * (w.min.x + w.max.x)), std::floor(0.5f * (w.min.y + w.max.y)));
  }

  void Click(const std::string& label, bool ctrl = false) {
    const ImVec2 c = Centre(label);
    Frame(At(c));
    Frame(At(c, true, ctrl));
    Frame(At(c, false, ctrl));
  }

  // A slider is ctrl-clicked (it becomes a text field, all selected); a text field is clicked
  // (it selects all on focus). Then VALUE is typed and Enter pressed.
  void TypeInto(const std::string& label, const std::string& text) {
    Click(label, /*ctrl=*/Widget(label).slider);
    FrameInput type;
    type.text = text;
    Frame(type);
    FrameInput enter;
    enter.keys = {kEnterKey};
    Frame(enter);
    Frame({});
  }

  // Where on a slider's frame the grab sits for value v: ImGui's slider keeps a 2-pixel
  // padding and half a grab at each end.
  static float SliderX(const WidgetInfo& w, double v) {
    const float grab = ImGui::GetStyle().GrabMinSize, usable = w.frame_x1 - w.frame_x0 - 4 - grab;
    const double t = std::clamp((v - w.v_min) / (w.v_max - w.v_min), 0.0, 1.0);
    return static_cast<float>(w.frame_x0 + 2 + 0.5 * grab + t * usable);
  }

  // Press on the slider's grab, move the mouse to the value over a few frames (the value
  // follows, and so does the engine), correct by what the slider shows, release. A value
  // between two pixels' values stays out of reach, as it would for a person.
  void Drag(const std::string& label, double target) {
    const WidgetInfo start = Widget(label);
    if (!start.slider) Fail("\"" + label + "\" is not a slider");
    const float y = std::floor(0.5f * (start.min.y + start.max.y));
    float x = SliderX(start, std::atof(start.value.c_str()));
    Frame(At(ImVec2(x, y)));
    Frame(At(ImVec2(x, y), true));
    const float x1 = SliderX(start, target);
    constexpr int kMoves = 8;
    for (int k = 1; k <= kMoves; ++k) Frame(At(ImVec2(x + (x1 - x) * k / kMoves, y), true));
    x = x1;
    // ImGui puts the mouse on whole pixels, so the correction moves by whole pixels.
    const double per_pixel = (start.v_max - start.v_min) /
                             (start.frame_x1 - start.frame_x0 - 4 - ImGui::GetStyle().GrabMinSize);
    for (int k = 0; k < 6; ++k) {
      const double shown = std::atof(Widget(label).value.c_str());
      if (std::abs(shown - target) <= 1e-6 * std::max(1.0, std::abs(target))) break;
      const double pixels = std::round((target - shown) / per_pixel);
      x = std::floor(x) + static_cast<float>(pixels != 0 ? pixels : (target > shown ? 1 : -1));
      Frame(At(ImVec2(x, y), true));
    }
    Frame(At(ImVec2(x, y)));
    Frame({});
  }

  // Each command of the script (session_script.h, which checked its form); true on quit.
  bool Execute(const ScriptCommand& command) {
    return std::visit([&](const auto& c) { return Do(c); }, command);
  }
  bool Do(const LoadCommand& c) {
    // The command line's --set overrides come after the script's, so they win.
    std::vector<std::string> overrides = c.overrides;
    overrides.insert(overrides.end(), command_line_overrides_.begin(),
                     command_line_overrides_.end());
    Load(c.case_path, overrides);
    return false;
  }
  bool Do(const ClickCommand& c) {
    Click(c.label);
    Frame({});
    return false;
  }
  bool Do(const SetCommand& c) {
    TypeInto(c.label, c.value);
    return false;
  }
  bool Do(const DragCommand& c) {
    Drag(c.label, c.value);
    return false;
  }
  bool Do(const SelectCommand& c) {
    Click(c.label);
    Frame({});
    Click(c.item);
    Frame({});
    return false;
  }
  bool Do(const WaitCommand& c) {
    Wait(c);
    return false;
  }
  bool Do(const ScreenshotCommand& c) {
    Screenshot(c);
    return false;
  }
  bool Do(const RecordCommand& c) {
    if (c.start) {
      RecordStart(c.file);
    } else {
      if (!recording()) Fail("record stop without record start");
      Click("Stop recording");
      Frame({});
    }
    return false;
  }
  bool Do(const ExpectCommand& c) {
    Expect(c);
    return false;
  }
  bool Do(const MarkCommand&) {
    const EngineStatus s = core_.engine().Status();
    marked_time_ = s.time;
    marked_step_ = static_cast<double>(s.step);
    return false;
  }
  bool Do(const ShowPanelsCommand& c) {
    if (Widget("Panels in frames").value != (c.on ? "on" : "off")) Click("Panels in frames");
    Frame({});
    return false;
  }
  bool Do(const QuitCommand&) { return true; }

  std::string Output(const std::string& name) const {
    const std::filesystem::path p = std::filesystem::path(out_) / name;
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    return p.string();
  }

  void Load(const std::string& name, const std::vector<std::string>& overrides) {
    std::string path = name;
    if (!std::filesystem::exists(path) && std::filesystem::exists("cases/" + name + ".toml"))
      path = "cases/" + name + ".toml";
    Case c;
    try {
      c = LoadCase(path, overrides);
    } catch (const InputError& e) {
      Fail(e.what());
    }
    t_end_ = c.run.t_end;
    // Lock-step: the engine publishes when it pauses, which it does at every frame's time.
    core_.Load(c, path, overrides, EngineSettings{});
    Frame({});
    Frame({});  // auto-sized windows appear on their second frame
  }

  void Wait(const WaitCommand& c) {
    const std::string what = c.text;
    if (c.until == WaitCommand::kFrames) {
      for (long k = 0; k < c.frames; ++k) Frame({});
    } else if (c.until == WaitCommand::kTime) {
      const double t = c.time;
      if (t > t_end_ + 1e-12)
        Fail("wait " + what + " is past the case's time.end, " + std::to_string(t_end_) + " s");
      if (!core_.panels().playing())
        Fail("wait " + what + " while paused would never end: click \"Play\" first");
      while (core_.engine().Status().time < t - 1e-12) {
        if (!core_.engine().Status().error.empty())
          Fail("the run blew up: " + core_.engine().Status().error);
        Frame({});
      }
    } else {
      if (!core_.panels().playing())
        Fail("wait steady while paused would never end: click \"Play\" first");
      std::deque<double> recent;
      for (int k = 0; k < 20000; ++k) {
        Frame({});
        const Diagnostics& d = core_.engine().Status().diagnostics;
        if (d.values.empty()) continue;
        recent.push_back(d.values.front());
        if (recent.size() > 20) recent.pop_front();
        if (recent.size() == 20 &&
            std::abs(recent.back() - recent.front()) <= 1e-3 * std::abs(recent.back()))
          return;
      }
      Fail("the diagnostics did not settle");
    }
  }

  // The value an expectation names: `time`, `step`, a number key of the case by its table name
  // as the engine has it now (`surface.contact_angle`, `events.0.peak_speed`; the older
  // `engine.*` names are aliases), a diagnostic of the case, or else a widget's shown value.
  bool EngineValue(const std::string& name, double& v) const {
    static const std::map<std::string, std::string> kAliases = {
        {"engine.contact_angle", "surface.contact_angle"},
        {"engine.surface_tension", "surface.sigma"},
        {"engine.damping", "damping.rate"},
        {"engine.dx", "particles.dx"},
        {"engine.shear_peak", "events.0.peak_speed"}};
    const EngineStatus s = core_.engine().Status();
    const auto alias = kAliases.find(name);
    const std::string key = alias != kAliases.end() ? alias->second : name;
    if (name == "time") {
      v = s.time;
    } else if (name == "step") {
      v = static_cast<double>(s.step);
    } else if (const std::optional<double> value = NumberAt(core_.engine().CurrentCase(), key)) {
      v = *value;
    } else if (std::isfinite(s.diagnostics.Get(name))) {
      v = s.diagnostics.Get(name);
    } else {
      return false;
    }
    return true;
  }

  void Expect(const ExpectCommand& c) {
    const std::string& name = c.name;
    double got = 0, want = 0;
    std::string shown;
    if (EngineValue(name, got)) {
      shown = std::to_string(got);
    } else {
      shown = Widget(name).value;
      if (!(std::istringstream(shown) >> got)) {
        if (c.op != ExpectCommand::kEqual) Fail("only == compares text");
        if (shown != c.value) Fail("expected \"" + name + "\" == " + c.value + ", it is " + shown);
        return;
      }
    }
    switch (c.against) {
      case ExpectCommand::kFrame:
        want = core_.snapshot().time;  // the simulated time the current frame shows (its caption's)
        break;
      case ExpectCommand::kMark:
        if (name == "time")
          want = marked_time_;
        else if (name == "step")
          want = marked_step_;
        else
          Fail("mark holds only time and step");
        break;
      case ExpectCommand::kNumber:
        want = c.number;
        break;
      case ExpectCommand::kText:
        Fail("expected a number after " + c.op_text + ", got " + c.value);
    }
    const double tol = 1e-9 * std::max(1.0, std::abs(want));
    bool ok = false;
    switch (c.op) {
      case ExpectCommand::kEqual:
        ok = std::abs(got - want) <= tol;
        break;
      case ExpectCommand::kLess:
        ok = got < want;
        break;
      case ExpectCommand::kGreater:
        ok = got > want;
        break;
      case ExpectCommand::kLessOrEqual:
        ok = got <= want;
        break;
      case ExpectCommand::kGreaterOrEqual:
        ok = got >= want;
        break;
    }
    if (!ok) Fail("expected " + name + " " + c.op_text + " " + c.value + ", it is " + shown);
  }

  // The current frame, or the same view of the same snapshot drawn again at another size
  // (without the panels, which are laid out for the session's frame): small stills for
  // regression checks.
  void Screenshot(const ScreenshotCommand& c) {
    const std::string& name = c.file;
    const droplab::Frame* shot = &core_.frame();
    droplab::Frame resized;
    if (c.width > 0) {
      const int width = c.width, height = c.height;
      auto& renderer = small_renderers_[{width, height}];
      if (!renderer) {
        std::string error;
        renderer = FrameRenderer::Create(width, height, &error);
        if (!renderer) Fail("renderer: " + error);
      }
      View v = core_.view();
      v.width = width;
      v.height = height;
      resized = renderer->Render(core_.snapshot(), v, nullptr);
      shot = &resized;
    }
    const std::string path = Output(name);
    if (!WritePng(path, shot->width, shot->height, shot->rgba)) Fail("cannot write " + path);
    core_.panels().Log("screenshot " + name);
  }

  bool recording() const { return core_.recording(); }

  void WaitForEngine() {
    const auto wait_start = std::chrono::steady_clock::now();
    core_.engine().WaitIdle();
    engine_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count();
  }

  // Drives the Record panel as a person would: MP4 for a FILE ending in .mp4, else a folder of
  // PNG frames; the path typed in; Record clicked.
  void RecordStart(const std::string& file) {
    if (recording()) Fail("record start while recording: record stop first");
    const bool mp4 = file.size() > 4 && file.compare(file.size() - 4, 4, ".mp4") == 0;
    if (Widget("MP4").value != (mp4 ? "on" : "off")) Click("MP4");
    if (Widget("PNG").value != (mp4 ? "off" : "on")) Click("PNG");
    TypeInto("Path", mp4 ? file.substr(0, file.size() - 4) : file);
    Click("Record");
    Frame({});
    if (!recording()) Fail("recording did not start: " + core_.record_error());
  }

  // One frame: the engine steps to the frame's time first (while playing), then the panels
  // are drawn with that status and the frame with that snapshot, so that the Run panel and the
  // caption show the same time.
  void Frame(const FrameInput& in) {
    // Ctrl-C ends the session between frames; the destructor closes a movie being recorded.
    if (InterruptGuard::Interrupted()) throw SessionInterrupted{line_};
    Panels& panels = core_.panels();
    EngineThread& engine = core_.engine();
    if (panels.playing())
      engine.Send({EngineCommand::kRunUntil, panels.NextFrameTime(engine.Status().time)});
    WaitForEngine();
    const droplab::Frame& f = core_.DrawFrame(in, nullptr, [&] {
      if (const auto request = panels.TakeRecordRequest()) {
        if (*request)
          core_.StartRecording([this](const std::string& name) { return Output(name); });
        else
          core_.StopRecording();
      }
      WaitForEngine();  // what the panels sent (a slider, a reset) shows in this frame
    });
    if (present_ && !present_(f)) throw SessionClosed{line_};
    ++frames_;
  }

 public:
  // What the session cost (for the benchmark): frames, engine steps, wall time, and of it the
  // time the engine was stepping (the rest is panels, drawing and encoding: lock-step).
  void PrintSummary(double seconds) const {
    const long long steps = core_.loaded() ? core_.engine().Status().step : 0;
    std::fprintf(
        stderr,
        "session: %lld frames, %lld steps in %.2f s: %.1f steps/s; engine stepping %.2f s\n",
        frames_, steps, seconds, steps / std::max(seconds, 1e-9), engine_seconds_);
  }

 private:
  std::string file_, out_;
  std::vector<std::string> command_line_overrides_;     // --set, applied to every load
  std::function<bool(const droplab::Frame&)> present_;  // the window's, or empty
  int line_ = 0;
  double t_end_ = 0;
  long long frames_ = 0;
  double engine_seconds_ = 0;
  double marked_time_ = 0, marked_step_ = 0;
  std::map<std::pair<int, int>, std::unique_ptr<FrameRenderer>> small_renderers_;
  InteractiveCore core_;
};

}  // namespace

int RunSession(const SessionOptions& o) {
  const std::string& script = o.script;
  InterruptGuard guard;
  try {
    std::ifstream in(script);
    if (!in) throw InputError(script + ": cannot open the script");
    const std::vector<ScriptLine> lines = ParseScript(in, script);
    Session session(script, o.width, o.height, o.out, o.overrides, o.present);
    const auto start = std::chrono::steady_clock::now();
    session.Run(lines);
    session.PrintSummary(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } catch (const SessionClosed& e) {
    std::fprintf(stderr, "droplab: %s:%d: the window was closed\n", script.c_str(), e.line);
    return ExitCode(RunStatus::kDone);
  } catch (const SessionInterrupted& e) {
    std::fprintf(stderr, "droplab: %s:%d: stopped by Ctrl-C\n", script.c_str(), e.line);
    return ExitCode(RunStatus::kInterrupted);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return kExitError;
  }
  return ExitCode(RunStatus::kDone);
}

}  // namespace droplab

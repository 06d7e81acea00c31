#include "app/gui/gui.h"

#include <omp.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "app/case/case_file.h"
#include "app/case/run_driver.h"
#include "app/gui/gui_window.h"
#include "app/interactive/engine_thread.h"
#include "app/interactive/interactive_core.h"
#include "app/interactive/panels.h"
#include "app/interactive/session.h"

namespace droplab {
namespace {

// The keys, as the Help panel and the README list them.
constexpr const char* kHelp[][2] = {
    {"Space", "play / pause"},
    {"S", "one step"},
    {"R", "reset the case"},
    {"F", "fit the domain (or double-click)"},
    {"1-7", "colour: phase, normal, curvature, pressure, speed, colour, density"},
    {"P", "panels on / off"},
    {"Esc", "quit"},
    {"wheel", "zoom about the cursor"},
    {"drag", "pan"},
    {"hover", "a particle's values"},
};

// ImGui 1.86 takes keys by index into KeysDown: GLFW's codes, as its own GLFW backend does.
void MapKeys(ImGuiIO& io) {
  const std::pair<ImGuiKey, int> keys[] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},
      {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
      {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
      {ImGuiKey_UpArrow, GLFW_KEY_UP},
      {ImGuiKey_DownArrow, GLFW_KEY_DOWN},
      {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN},
      {ImGuiKey_Home, GLFW_KEY_HOME},
      {ImGuiKey_End, GLFW_KEY_END},
      {ImGuiKey_Insert, GLFW_KEY_INSERT},
      {ImGuiKey_Delete, GLFW_KEY_DELETE},
      {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},
      {ImGuiKey_Enter, GLFW_KEY_ENTER},
      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
      {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
      {ImGuiKey_A, GLFW_KEY_A},
      {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},
      {ImGuiKey_X, GLFW_KEY_X},
      {ImGuiKey_Y, GLFW_KEY_Y},
      {ImGuiKey_Z, GLFW_KEY_Z},
  };
  for (const auto& [imgui, glfw] : keys) io.KeyMap[imgui] = glfw;
}

// The world rectangle the whole drawing area shows (FitCamera letterboxes the viewed one): zoom
// and pan act on it, so the point under the cursor stays under it.
WorldRect Visible(const Snapshot& s, const View& v) {
  const Camera c = FitCamera(s, v);
  const PixelRect area = DrawingArea(v);
  const Vec2 lo = c.ToWorld({area.x0, area.y1}), hi = c.ToWorld({area.x1, area.y0});
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

class Gui {
 public:
  // A snapshot each 1/30 s: the window shows no more. Its diagnostics (the panels' numbers and
  // plots, the contact-line zoom's place) each 1/10 s: measuring costs the engine some 5 ms.
  Gui(GuiWindow& window, Case c, std::vector<std::string> overrides, RenderStyle style, int threads)
      : window_(window),
        case_(std::move(c)),
        overrides_(std::move(overrides)),
        threads_(threads),
        core_(window.width(), window.height()) {
    core_.view().style = style;
  }

  int Run() {
    std::string error;
    if (!core_.Start(window_.content_scale(), MapKeys, &error)) {
      std::fprintf(stderr, "droplab gui: renderer: %s\n", error.c_str());
      return kExitError;
    }
    core_.Load(case_, case_.path, overrides_,
               EngineSettings{/*publish_while_running=*/true, kPublishEvery,
                              std::chrono::milliseconds(100), threads_});
    if (play_) core_.panels().SetPlaying(true);
    InterruptGuard guard;
    const double start = glfwGetTime();
    double last = start;
    int code = 0;
    while (!window_.ShouldClose()) {
      if (InterruptGuard::Interrupted()) {
        code = ExitCode(RunStatus::kInterrupted);
        break;
      }
      window_.PollEvents();
      const double now = glfwGetTime();
      const float delta = static_cast<float>(std::max(now - last, 1e-4));
      last = now;
      Frame(window_.TakeInput(), delta);
      ++frames_;
      // At most 60 frames a second: the display shows no more (where swapping waits for it,
      // as on a real screen, this does nothing), and the engine needs the cores. While the
      // engine runs, no more than the snapshots it publishes: a frame between two shows the
      // same drop again, at the cost of the engine's steps.
      const bool running = !core_.status().paused;
      const double period = running ? kPublishEvery.count() * 1e-3 : 1.0 / 60;
      const double left = period - (glfwGetTime() - now);
      if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
    }
    // What the window cost: frames drawn and engine steps, each a second of wall time.
    const double seconds = std::max(glfwGetTime() - start, 1e-9);
    const long long steps = core_.engine().Status().step;
    std::fprintf(stderr,
                 "droplab gui: %lld frames and %lld steps in %.1f s: %.1f frames/s, %.0f steps/s\n",
                 frames_, steps, seconds, frames_ / seconds, steps / seconds);
    return code;
  }

  void Play() { play_ = true; }

 private:
  void Frame(const WindowInput& in, float delta) {
    if (window_.width() != core_.view().width || window_.height() != core_.view().height)
      core_.Resize(window_.width(), window_.height());  // else keep drawing at the old size
    FrameInput f;
    f.mouse_x = static_cast<float>(in.mouse_x);
    f.mouse_y = static_cast<float>(in.mouse_y);
    f.left_down = in.left_down;
    f.right_down = in.right_down;
    f.wheel = static_cast<float>(in.wheel);
    f.ctrl = in.ctrl;
    f.shift = in.shift;
    f.keys = in.keys;
    f.codepoints = in.chars;
    f.delta_time = delta;
    Panels& panels = core_.panels();
    const ImGuiIO& io = ImGui::GetIO();
    const droplab::Frame& frame = core_.DrawFrame(
        f,
        [&] {
          HelpPanel();
          if (!io.WantCaptureMouse) Hover(in);
        },
        [&] {
          if (!io.WantCaptureKeyboard) Keys(in);
          if (!io.WantCaptureMouse) Camera(in);
          DriveEngine(core_.status(), core_.engine().CurrentCase().run.t_end);
          if (const auto request = panels.TakeRecordRequest())
            panels.SetRecording(false, 0,
                                "recording is for sessions and droplab record, whose frames keep "
                                "simulated time; the window draws at the display's rate");
        });
    window_.Present(frame);
    if (!shown_) {  // a line a script (or a test) can wait for
      std::fprintf(stderr, "droplab gui: showing %s in a %dx%d window\n",
                   core_.view().case_name.c_str(), core_.view().width, core_.view().height);
      shown_ = true;
    }
    last_mouse_ = {in.mouse_x, in.mouse_y};
    last_left_ = in.left_down;
  }

  void HelpPanel() {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    // Bottom middle, folded until opened: the panels' columns fill the sides.
    ImGui::SetNextWindowPos(ImVec2(0.5f * size.x, size.y - 10), ImGuiCond_Always, ImVec2(0.5f, 1));
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    ImGui::Begin("Help (keys)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    for (const auto& [key, what] : kHelp) {
      ImGui::TextUnformatted(key);
      ImGui::SameLine(70);
      ImGui::TextUnformatted(what);
    }
    ImGui::End();
  }

  // The particle under the cursor: its phase and fields, in a tooltip.
  void Hover(const WindowInput& in) {
    const Snapshot& s = core_.snapshot();
    if (s.size() == 0 || in.mouse_x < 0 || in.left_down) return;
    const droplab::Camera cam = FitCamera(s, core_.view());
    const Vec2 at = cam.ToWorld({in.mouse_x, in.mouse_y});
    int best = -1;
    double best_d2 = 0.25 * s.dx * s.dx * 1.44;  // within 0.6 dx: the particle's own disc
    for (int i = 0; i < s.size(); ++i) {
      const double d2 = (s.pos[i] - at).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = i;
    }
    if (best < 0) return;
    const int i = best;
    ImGui::BeginTooltip();
    if (s.wall[i])
      ImGui::Text("wall particle %d", i);
    else
      ImGui::Text("%s particle %d", s.phase_names[s.phase[i]].c_str(), i);
    ImGui::Text("x, y      %.2f, %.2f um", s.pos[i].x() * 1e6, s.pos[i].y() * 1e6);
    ImGui::Text("velocity  %.4g, %.4g m/s", s.vel[i].x(), s.vel[i].y());
    ImGui::Text("pressure  %.4g Pa", s.pressure[i]);
    if (!s.wall[i]) ImGui::Text("density   %.6g kg/m^3", s.rho[i]);
    ImGui::Text("colour    %.3f", s.cbar[i]);
    ImGui::Text("curvature %.4g 1/m", s.curvature[i]);
    ImGui::EndTooltip();
  }

  void Keys(const WindowInput& in) {
    for (int k : in.keys) {
      if (k == GLFW_KEY_SPACE) core_.panels().SetPlaying(!core_.panels().playing());
      if (k == GLFW_KEY_S) {
        core_.panels().SetPlaying(false);
        core_.engine().Send({EngineCommand::kStep});
        core_.panels().Log("step");
      }
      if (k == GLFW_KEY_R) core_.panels().Reset();
      if (k == GLFW_KEY_F) core_.panels().SetCustomZoom(std::nullopt);
      if (k >= GLFW_KEY_1 && k <= GLFW_KEY_7)
        core_.view().mode = static_cast<ColourMode>(k - GLFW_KEY_1);
      if (k == GLFW_KEY_P) core_.panels().SetShowPanels(!core_.panels().show_panels());
      if (k == GLFW_KEY_ESCAPE) window_.RequestClose();
    }
  }

  // Wheel: zoom about the cursor by 1.25 a step; left drag: pan; double-click: fit.
  void Camera(const WindowInput& in) {
    if (core_.snapshot().size() == 0) return;
    if (in.double_click) {
      core_.panels().SetCustomZoom(std::nullopt);
      return;
    }
    WorldRect r = Visible(core_.snapshot(), core_.view());
    const droplab::Camera cam = FitCamera(core_.snapshot(), core_.view());
    bool moved = false;
    if (in.wheel != 0 && in.mouse_x >= 0) {
      const double f = std::pow(1.25, in.wheel);
      const Vec2 c = cam.ToWorld({in.mouse_x, in.mouse_y});
      r = {c.x() + (r.x0 - c.x()) / f, c.y() + (r.y0 - c.y()) / f, c.x() + (r.x1 - c.x()) / f,
           c.y() + (r.y1 - c.y()) / f};
      moved = true;
    }
    if (in.left_down && last_left_ && last_mouse_[0] >= 0) {
      const double dx = (in.mouse_x - last_mouse_[0]) / cam.ppm;
      const double dy = (in.mouse_y - last_mouse_[1]) / cam.ppm;
      if (dx != 0 || dy != 0) {
        r = {r.x0 - dx, r.y0 + dy, r.x1 - dx, r.y1 + dy};
        moved = true;
      }
    }
    if (moved) core_.panels().SetCustomZoom(r);
  }

  // The engine runs free while playing, to the Run panel's "Until" or time.end, and is paused
  // otherwise; a command goes only when what is wanted changes.
  void DriveEngine(const EngineStatus& status, double t_end) {
    std::optional<double> want;
    if (core_.panels().playing() && status.error.empty())
      want = core_.panels().stop_at() ? *core_.panels().stop_at() : t_end;
    if (want == sent_) return;
    if (want)
      core_.engine().Send({EngineCommand::kRunUntil, *want});
    else
      core_.engine().Send({EngineCommand::kPause});
    sent_ = want;
  }

  static constexpr std::chrono::milliseconds kPublishEvery{33};
  GuiWindow& window_;
  Case case_;
  std::vector<std::string> overrides_;
  int threads_;
  bool play_ = false;
  InteractiveCore core_;
  std::optional<double> sent_;
  std::array<double, 2> last_mouse_{-1, -1};
  bool last_left_ = false;
  bool shown_ = false;
  long long frames_ = 0;
};

}  // namespace

int RunGui(const GuiOptions& o) {
  std::string error;
  std::unique_ptr<GuiWindow> window =
      GuiWindow::Open(o.width, o.height, o.fullscreen, "DropLab", &error);
  if (!window) {
    std::fprintf(stderr,
                 "droplab gui: %s; without a display, droplab session SCRIPT runs the "
                 "application and writes its frames (app/README.md)\n",
                 error.c_str());
    return kExitError;
  }
  if (!o.session.empty()) {
    SessionOptions s;
    s.script = o.session;
    s.out = o.out;
    s.overrides = o.overrides;
    s.width = o.width;
    s.height = o.height;
    GuiWindow* w = window.get();
    s.present = [w](const droplab::Frame& f) {
      w->Present(f);
      w->PollEvents();
      return !w->ShouldClose();
    };
    return RunSession(s);
  }
  Case c;
  try {
    c = LoadCase(o.case_path.empty() ? "cases/wetting.toml" : o.case_path, o.overrides);
  } catch (const InputError& e) {
    std::fprintf(stderr, "droplab gui: %s\n", e.what());
    return kExitError;
  }
  RenderStyle style = RenderStyle::kParticles;
  if (!ParseRenderStyle(o.style, style)) {
    std::fprintf(stderr, "droplab gui: --style %s: expected particles or smooth\n",
                 o.style.c_str());
    return kExitError;
  }
  // The window draws while the engine runs free: with a thread on every core the engine's
  // threads wait at each of the step's barriers for the one the drawing took the core of (on
  // 2 cores: 275 steps/s on 2 threads, 350 on 1, at the same frames/s).
  const int threads = o.threads > 0 ? o.threads : std::max(1, omp_get_num_procs() - 1);
  Gui gui(*window, c, o.overrides, style, threads);
  if (o.play) gui.Play();
  return gui.Run();
}

}  // namespace droplab

#pragma once
// What both interactive front ends drive (`droplab session`, session.h, and `droplab gui`,
// app/gui/gui.h): the engine thread, the panels, the renderer and the view, and one frame:
// the front end's input to ImGui, the panels drawn with the engine's status, the front end's
// own windows, then the latest snapshot drawn with the panels over it, and written to a movie
// while recording. How the engine is driven between frames (in lock-step on simulated time, or
// free) and whether recording is offered are the front end's.
#include <imgui.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/case/case_file.h"
#include "app/interactive/engine_thread.h"
#include "app/interactive/panels.h"
#include "render/frame_renderer.h"
#include "render/view.h"
#include "video/mp4_writer.h"
#include "video/png_writer.h"

namespace droplab {

// One frame's input, as ImGui takes it: `keys` are indices into ImGuiIO::KeysDown (the front
// end's io.KeyMap says which is which), held for this frame only.
struct FrameInput {
  float mouse_x = -1, mouse_y = -1;
  bool left_down = false, right_down = false, ctrl = false, shift = false;
  float wheel = 0;
  std::vector<int> keys;
  std::string text;                  // typed, UTF-8
  std::vector<unsigned> codepoints;  // typed, one character each
  float delta_time = 1.0f / 30;      // s since the last frame
};

// How the engine thread publishes (engine_thread.h).
struct EngineSettings {
  bool publish_while_running = false;
  std::chrono::milliseconds publish_every{10}, measure_every{0};
  int threads = 0;
};

class InteractiveCore {
 public:
  InteractiveCore(int width, int height);
  ~InteractiveCore();

  // The renderer and ImGui: its dark style scaled by `scale`, the font at 15 px times it, the
  // key map by `map_keys`. False with `error` set when there is no renderer.
  bool Start(float scale, const std::function<void(ImGuiIO&)>& map_keys, std::string* error);
  // Draws at a new size from the next frame; false (the old size kept) when no renderer of that
  // size can be made.
  bool Resize(int width, int height);

  // The case from `path` with `overrides`: the first makes the engine thread and the panels,
  // a later one resets the engine to it. Returns once the engine holds it, paused.
  void Load(const Case& c, const std::string& path, const std::vector<std::string>& overrides,
            const EngineSettings& settings);
  bool loaded() const { return engine_ != nullptr; }

  // One frame: `in` to ImGui, the panels drawn with the engine's status and the reference
  // answers of its current parameters, then `ui` (the front end's own windows); ImGui's draw
  // data made, then `after_ui` (the front end acting on what was asked: keys, a recording);
  // then the latest snapshot drawn, captioned with the engine's parameters, the panels over it
  // while they are shown.
  // While recording, the frame is written too.
  const Frame& DrawFrame(const FrameInput& in, const std::function<void()>& ui,
                         const std::function<void()>& after_ui);

  // Records the frames drawn from now on as the Record panel is set: an MP4 (its path without
  // .mp4, then .mp4) and/or a folder of PNG frames, each at `output(name)` (the front end's
  // output folder). The panel shows what came of it; record_error() says why it did not start.
  void StartRecording(const std::function<std::string(const std::string&)>& output);
  void StopRecording();  // the movie closed and playable; the panel shows the frames written
  bool recording() const { return mp4_ || png_; }
  const std::string& record_error() const { return record_error_; }

  EngineThread& engine() { return *engine_; }
  const EngineThread& engine() const { return *engine_; }
  Panels& panels() { return *panels_; }
  const Panels& panels() const { return *panels_; }
  View& view() { return view_; }
  const View& view() const { return view_; }
  // What the last frame showed: the snapshot, the engine's status when the panels were drawn.
  const Snapshot& snapshot() const { return snapshot_; }
  const EngineStatus& status() const { return status_; }
  const Frame& frame() const { return frame_; }

 private:
  View view_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<EngineThread> engine_;
  std::unique_ptr<Panels> panels_;
  Snapshot snapshot_;
  EngineStatus status_;
  int n_main_ = 0;  // the main phase's particles: the reference answers' drop area
  Frame frame_;
  std::unique_ptr<Mp4Writer> mp4_;
  std::unique_ptr<PngSequenceWriter> png_;
  long long png_frames_ = 0;
  std::string record_error_;
  bool imgui_ = false;
};

}  // namespace droplab

#include "app/interactive/interactive_core.h"

#include <algorithm>
#include <filesystem>
#include <iterator>

#include "app/interactive/caption.h"
#include "engine/reference.h"
#include "render/font.h"

namespace droplab {

InteractiveCore::InteractiveCore(int width, int height) {
  view_.width = width;
  view_.height = height;
  view_.overlays[kOverlayInterface] = view_.overlays[kOverlayCaption] = true;
}

InteractiveCore::~InteractiveCore() {
  // A movie being recorded is closed and playable however the front end stops.
  if (mp4_) mp4_->Close();
  if (png_) png_->Finish();
  if (imgui_) ImGui::DestroyContext();
}

bool InteractiveCore::Start(float scale, const std::function<void(ImGuiIO&)>& map_keys,
                            std::string* error) {
  renderer_ = FrameRenderer::Create(view_.width, view_.height, error);
  if (!renderer_) return false;
  ImGui::CreateContext();
  imgui_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(view_.width), static_cast<float>(view_.height));
  map_keys(io);
  ImGui::StyleColorsDark();
  if (scale != 1.0f) ImGui::GetStyle().ScaleAllSizes(scale);
  // The renderer above has read this font already, so it is there.
  io.Fonts->AddFontFromFileTTF(Font::kDefaultPath, 15.0f * scale);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // built before the first frame
  return true;
}

bool InteractiveCore::Resize(int width, int height) {
  std::string error;
  auto r = FrameRenderer::Create(width, height, &error);
  if (!r) return false;
  renderer_ = std::move(r);
  view_.width = width;
  view_.height = height;
  return true;
}

void InteractiveCore::Load(const Case& c, const std::string& path,
                           const std::vector<std::string>& overrides,
                           const EngineSettings& settings) {
  if (!engine_) {
    engine_ = std::make_unique<EngineThread>(c, /*start_paused=*/true,
                                             settings.publish_while_running, settings.publish_every,
                                             settings.measure_every, settings.threads);
    panels_ = std::make_unique<Panels>(*engine_, view_);
  } else {
    engine_->Send({EngineCommand::kReset, 0, std::make_shared<Case>(c)});
  }
  view_.case_name = c.name;
  panels_->ResetTo(path, overrides, c);
  panels_->Log("loaded " + path);
  engine_->WaitIdle();
  n_main_ = engine_->LatestSnapshot().ParticlesOfPhase(c.params.main_phase);
}

const Frame& InteractiveCore::DrawFrame(const FrameInput& in, const std::function<void()>& ui,
                                        const std::function<void()>& after_ui) {
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = in.delta_time;
  io.DisplaySize = ImVec2(static_cast<float>(view_.width), static_cast<float>(view_.height));
  io.MousePos = ImVec2(in.mouse_x, in.mouse_y);
  io.MouseDown[0] = in.left_down;
  io.MouseDown[1] = in.right_down;
  io.MouseWheel = in.wheel;
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  // A press is held for one frame: enough for ImGui to see it, repeats arrive as presses.
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (int k : in.keys)
    if (k >= 0 && k < static_cast<int>(std::size(io.KeysDown))) io.KeysDown[k] = true;
  if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
  for (unsigned c : in.codepoints) io.AddInputCharacter(c);

  ImGui::NewFrame();
  status_ = engine_->Status();
  // The reference follows the parameters as the panels change them.
  panels_->Draw(status_, ReferenceAnswers(engine_->CurrentParams(), n_main_));
  if (ui) ui();
  ImGui::Render();
  if (after_ui) after_ui();
  snapshot_ = engine_->LatestSnapshot();
  // A case picked in the Case box has its own drop.
  if (snapshot_.size() > 0) n_main_ = snapshot_.ParticlesOfPhase(snapshot_.main_phase);
  SetCaption(view_, engine_->CurrentParams());
  frame_ =
      renderer_->Render(snapshot_, view_, panels_->show_panels() ? ImGui::GetDrawData() : nullptr);
  if (mp4_) mp4_->Write(frame_.rgba);
  if (png_) png_->Write(png_frames_++, frame_.width, frame_.height, frame_.rgba);
  if (recording()) panels_->SetRecording(true, mp4_ ? mp4_->frames() : png_frames_);
  return frame_;
}

void InteractiveCore::StartRecording(const std::function<std::string(const std::string&)>& output) {
  const RecordSettings& r = panels_->record_settings();
  std::string base = r.path;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".mp4") == 0)
    base.resize(base.size() - 4);
  record_error_.clear();
  if (base.empty() || (!r.mp4 && !r.png)) {
    record_error_ = base.empty() ? "Path is empty" : "choose MP4 or PNG";
  } else {
    if (r.mp4)
      mp4_ =
          Mp4Writer::Open(output(base + ".mp4"), view_.width, view_.height, r.fps, &record_error_);
    if (r.png && record_error_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(output(base), ec);
      if (ec)
        record_error_ = "cannot make " + output(base) + ": " + ec.message();
      else
        png_ = std::make_unique<PngSequenceWriter>(output(base), 1);
    }
    if (!record_error_.empty()) StopRecording();
  }
  png_frames_ = 0;
  panels_->SetRecording(recording(), 0, record_error_);
}

void InteractiveCore::StopRecording() {
  const long long frames = mp4_ ? mp4_->frames() : png_frames_;
  if (mp4_ && !mp4_->Close()) record_error_ = "the MP4 could not be finished";
  if (png_ && !png_->Finish()) record_error_ = "a PNG frame could not be written";
  mp4_.reset();
  png_.reset();
  panels_->SetRecording(false, frames, record_error_);
}

}  // namespace droplab

#include "app/interactive/interactive_core.h"

#include <algorithm>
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
  return frame_;
}

}  // namespace droplab

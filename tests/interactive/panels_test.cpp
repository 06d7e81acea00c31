// The Parameters panel is drawn from the parameter table: one slider for each key with a widget,
// with the table's label and range, starting at the case's value, and every value it can reach
// is one the case loader accepts.
#include "app/interactive/panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdio>

#include "app/case/case_file.h"
#include "app/case/parameter_table.h"
#include "support/test_paths.h"

namespace droplab {
namespace {

std::string Shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<float>(v));
  return buf;
}

TEST(Panels, ParameterSlidersComeFromTheTable) {
  const Case c = LoadCase(test::CasePath("shear"));  // has an event, so every slider is live
  EngineThread engine(c.params, /*start_paused=*/true);
  View view;
  Panels panels(engine, view);
  panels.ResetTo(c.path, {}, c.params);

  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(1280, 720);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  ImGui::NewFrame();
  panels.Draw(engine.Status(), Diagnostics{});
  ImGui::Render();

  int sliders = 0;
  for (const Key& k : CaseKeys()) {
    if (!k.widget) continue;
    ++sliders;
    SCOPED_TRACE(k.path);
    const Widget& widget = *k.widget;
    const auto it = panels.widgets().find(widget.label);
    ASSERT_NE(it, panels.widgets().end()) << "no slider " << widget.label;
    const WidgetInfo& shown = it->second;
    EXPECT_TRUE(shown.slider);
    EXPECT_EQ(shown.v_min, widget.min);
    EXPECT_EQ(shown.v_max, widget.max);
    EXPECT_EQ(shown.value, Shown(std::get<double>(k.get(c, 0)) * widget.scale));
    // Both ends of the slider are values the loader takes.
    EXPECT_TRUE(k.range.Contains(widget.min / widget.scale)) << k.range.Text();
    EXPECT_TRUE(k.range.Contains(widget.max / widget.scale)) << k.range.Text();
  }
  // contact angle, advancing and receding angles, surface tension, shear peak, damping, spacing
  EXPECT_EQ(sliders, 7);
  ImGui::DestroyContext();
}

TEST(Panels, OnlyLiveKeysReachTheRunningEngine) {
  EngineThread engine(LoadCase(test::CasePath("wetting")).params, /*start_paused=*/true);
  EXPECT_NO_THROW(engine.Send({"surface.sigma", 0.03}));
  EXPECT_THROW(engine.Send({"particles.dx", 1e-6}), std::invalid_argument);
  EXPECT_THROW(engine.Send({"no.such_key", 1}), std::invalid_argument);
  engine.WaitIdle();
  EXPECT_EQ(engine.CurrentParams().sigma, 0.03);
}

}  // namespace
}  // namespace droplab

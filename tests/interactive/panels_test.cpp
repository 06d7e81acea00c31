// The Parameters panel is drawn from the parameter table: one slider for each key with a widget,
// with the table's label and range, starting at the case's value, and every value it can reach
// is one the case loader accepts.
#include "app/interactive/panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <vector>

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

// Draws the panels for a case in a 1280x720 frame and returns the widgets shown, by label:
// twice (auto-sized windows take their size on their second frame), after `between`.
std::map<std::string, WidgetInfo> DrawnWidgets(
    const Case& c, EngineThread& engine,
    const std::function<void(Panels&)>& between = [](Panels&) {}) {
  // The engine's first status settled before the panels are laid out: plots that appear
  // between the two frames would be placed at a width measured without them.
  engine.WaitIdle();
  View view;
  Panels panels(engine, view);
  panels.ResetTo(c.path, {}, c);
  between(panels);
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(kPanelsWidth, kPanelsHeight);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  for (int frame = 0; frame < 2; ++frame) {
    ImGui::NewFrame();
    panels.Draw(engine.Status(), Diagnostics{});
    ImGui::Render();
  }
  std::map<std::string, WidgetInfo> shown = panels.widgets();
  ImGui::DestroyContext();
  return shown;
}

TEST(Panels, ParameterSlidersComeFromTheTable) {
  const Case c = LoadCase(test::CasePath("shear"));  // has an event, so every slider is live
  EngineThread engine(c, /*start_paused=*/true);
  const std::map<std::string, WidgetInfo> widgets = DrawnWidgets(c, engine);

  int sliders = 0;
  for (const Key& k : CaseKeys()) {
    if (!k.widget || (k.shown && !k.shown(c.params))) continue;
    ++sliders;
    SCOPED_TRACE(k.path);
    const Widget& widget = *k.widget;
    const auto it = widgets.find(widget.label);
    ASSERT_NE(it, widgets.end()) << "no slider " << widget.label;
    const WidgetInfo& shown = it->second;
    EXPECT_TRUE(shown.slider);
    EXPECT_EQ(shown.v_min, widget.min);
    EXPECT_EQ(shown.v_max, widget.max);
    EXPECT_EQ(shown.value, Shown(std::get<double>(k.get(c, 0)) * widget.scale));
    // Both ends of the slider are values the loader takes.
    EXPECT_TRUE(k.range.Contains(widget.min / widget.scale)) << k.range.Text();
    EXPECT_TRUE(k.range.Contains(widget.max / widget.scale)) << k.range.Text();
  }
  // contact angle, advancing and receding angles, surface tension, line friction, body force
  // along the floor, shear peak, damping, spacing
  EXPECT_EQ(sliders, 9);
}

// A tank whose side walls differ from its floor gets sliders per wall, each starting at that
// wall's value and moving that wall only; the ones for every wall are not shown then.
TEST(Panels, WallsThatDifferGetTheirOwnSliders) {
  const Case c = LoadCase(test::CasePath("tank"),
                          {"walls.left.contact_angle=45", "walls.right.contact_angle=45",
                           "walls.bottom.contact_angle=90", "walls.top.contact_angle=90",
                           "walls.left.advancing_angle=60"});
  EngineThread engine(c, /*start_paused=*/true);
  const std::map<std::string, WidgetInfo> shown = DrawnWidgets(c, engine);
  EXPECT_EQ(shown.count("Contact angle"), 0u);
  EXPECT_EQ(shown.count("Advancing angle"), 0u);
  // One wall's three sliders at a time, the first wall's at first; the Wall box lists the rest.
  EXPECT_EQ(shown.at("Wall").value, "Left");
  for (const char* side : {"Left", "Right", "Bottom", "Top"})
    for (const char* what : {" wall angle", " wall advancing", " wall receding"})
      EXPECT_EQ(shown.count(std::string(side) + what), std::string(side) == "Left" ? 1u : 0u)
          << side << what;
  EXPECT_EQ(shown.at("Left wall angle").value, "45");
  EXPECT_EQ(shown.at("Left wall advancing").value, "60");
  EXPECT_EQ(shown.at("Left wall receding").value, "45");  // no receding end: the static angle

  engine.Send({"walls.left.receding_angle", 30});
  engine.Send({"walls.bottom.contact_angle", 100});
  engine.WaitIdle();
  const Params p = engine.CurrentParams();
  EXPECT_EQ(p.walls[kLeft].receding(), 30);
  EXPECT_EQ(p.walls[kLeft].advancing(), 60);
  EXPECT_EQ(p.walls[kRight].receding(), 45);
  EXPECT_EQ(p.walls[kBottom].contact_angle_deg, 100);
  EXPECT_EQ(p.walls[kTop].contact_angle_deg, 90);

  // Alike walls show the sliders for all, and none per wall.
  const Case alike = LoadCase(test::CasePath("tank"));
  EngineThread alike_engine(alike, /*start_paused=*/true);
  const std::map<std::string, WidgetInfo> one = DrawnWidgets(alike, alike_engine);
  EXPECT_EQ(one.count("Contact angle"), 1u);
  EXPECT_EQ(one.count("Left wall angle"), 0u);
}

// Every panel of every case shipped, and of a tank whose four walls all differ, lies inside a
// 1280x720 frame (twelve per-wall sliders once pushed the View panel out of it).
TEST(Panels, EveryCaseFitsTheFrame) {
  std::vector<Case> cases;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(test::CasePath("tank")).parent_path()))
    if (e.path().extension() == ".toml") cases.push_back(LoadCase(e.path().string()));
  ASSERT_GE(cases.size(), 8u);
  cases.push_back(LoadCase(test::CasePath("tank"),
                           {"walls.left.contact_angle=30", "walls.right.contact_angle=60",
                            "walls.bottom.contact_angle=90", "walls.top.contact_angle=120",
                            "surface.advancing_angle=130", "surface.receding_angle=20"}));
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path);
    EngineThread engine(c, /*start_paused=*/true);
    const std::map<std::string, WidgetInfo> shown = DrawnWidgets(c, engine);
    EXPECT_GT(shown.size(), 30u);
    for (const auto& [label, w] : shown) {
      EXPECT_GE(w.min.x, 0) << label;
      EXPECT_GE(w.min.y, 0) << label;
      EXPECT_LE(w.max.x, kPanelsWidth) << label;
      EXPECT_LE(w.max.y, kPanelsHeight) << label;
    }
  }
}

// The Plots panel shows a case's shape measures (a tank's rises and level, a drop's contact
// length, angles and height), not the contact lines' angles, speeds and forces that the
// force model adds after them to the series.
TEST(Panels, PlotsShowTheShapeMeasuresOnly) {
  const Case tank = LoadCase(test::CasePath("tank"));
  ASSERT_EQ(tank.params.contact_model, ContactModel::kForce);
  EngineThread engine(tank, /*start_paused=*/true);
  std::vector<std::string> plots;
  for (const auto& [label, w] : DrawnWidgets(tank, engine))
    if (label.ends_with(" plot")) plots.push_back(label);
  EXPECT_EQ(plots,
            (std::vector<std::string>{"level_centre plot", "rise_left plot", "rise_right plot"}));
}

// The body force slider moves the component along the drop's wall only: gravity.x for a drop on
// the floor, gravity.y for one on a side wall.
TEST(Panels, TheBodyForceSliderActsAlongTheDropsWall) {
  const Case floor = LoadCase(test::CasePath("incline"));
  EngineThread engine(floor, /*start_paused=*/true);
  const std::map<std::string, WidgetInfo> shown = DrawnWidgets(floor, engine);
  ASSERT_EQ(shown.count("Body force along the wall"), 1u);
  EXPECT_EQ(shown.at("Body force along the wall").value, Shown(floor.params.gravity.x()));
  engine.Send({"gravity.x", 2e4});
  engine.WaitIdle();
  EXPECT_EQ(engine.CurrentParams().gravity, Vec2(2e4, 0));

  const Case side = LoadCase(test::CasePath("wetting"), {"diagnostics.wall=left"});
  const Key* x = FindKey("gravity.x");
  const Key* y = FindKey("gravity.y");
  EXPECT_FALSE(x->shown(side.params));
  EXPECT_TRUE(y->shown(side.params));
}

// A key made live by its table entry alone: the line friction, a slider for force-model cases
// (the default) and not for the angle model's.
TEST(Panels, LineFrictionIsALiveSliderOfTheForceModel) {
  const Case forced = LoadCase(test::CasePath("wetting"), {"surface.contact_model=force"});
  EngineThread engine(forced, /*start_paused=*/true);
  const std::map<std::string, WidgetInfo> shown = DrawnWidgets(forced, engine);
  ASSERT_EQ(shown.count("Line friction"), 1u);
  EXPECT_EQ(shown.at("Line friction").value, "0");
  engine.Send({"surface.line_friction", 0.3});
  engine.WaitIdle();
  EXPECT_EQ(engine.CurrentParams().line_friction, 0.3);

  const Case angle = LoadCase(test::CasePath("wetting"), {"surface.contact_model=angle"});
  EngineThread angle_engine(angle, /*start_paused=*/true);
  EXPECT_EQ(DrawnWidgets(angle, angle_engine).count("Line friction"), 0u);
}

TEST(Panels, OnlyLiveKeysReachTheRunningEngine) {
  EngineThread engine(LoadCase(test::CasePath("wetting")), /*start_paused=*/true);
  EXPECT_NO_THROW(engine.Send({"surface.sigma", 0.03}));
  EXPECT_THROW(engine.Send({"particles.dx", 1e-6}), std::invalid_argument);
  EXPECT_THROW(engine.Send({"no.such_key", 1}), std::invalid_argument);
  engine.WaitIdle();
  EXPECT_EQ(engine.CurrentParams().sigma, 0.03);
}

}  // namespace
}  // namespace droplab

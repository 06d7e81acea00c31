// The renderer on synthetic snapshots: colours at particle centres, orientation, colour maps,
// the interface overlay, and identical bytes for the same snapshot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>

#include "render/colour_maps.h"
#include "render/field_sampler.h"
#include "render/frame_renderer.h"
#include "render/overlays.h"
#include "support/grid_snapshot.h"

namespace droplab {
namespace {

// A 40 x 20 lattice of particles, dx = 1, phase 0 left half and phase 1 right half, one wall
// row below.
Snapshot Lattice() {
  return test::GridSnapshot(
      40, 20, 1.0, [](const Vec2& p) { return p.x() < 20 ? 0 : 1; }, true);
}

Rgb PixelAt(const Frame& f, const Vec2& p) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  const std::uint8_t* q = &f.rgba[(static_cast<size_t>(y) * f.width + x) * 4];
  return {q[0], q[1], q[2]};
}

std::unique_ptr<FrameRenderer> MakeRenderer(int w, int h) {
  std::string error;
  auto r = FrameRenderer::Create(w, h, &error);
  EXPECT_TRUE(r) << error;
  return r;
}

TEST(Renderer, PhaseColoursLandWhereTheParticlesAre) {
  const Snapshot s = Lattice();
  View v;
  v.width = 420;
  v.height = 240;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  const Camera cam = FitCamera(s, v);
  // Water at the left, oil at the right: a mirrored or flipped camera would swap these.
  EXPECT_EQ(PixelAt(f, cam.ToPixel({2.5, 15.5})), PhaseColour(0));
  EXPECT_EQ(PixelAt(f, cam.ToPixel({37.5, 15.5})), PhaseColour(1));
  // The wall row is at the bottom of the picture.
  const Vec2 wall = cam.ToPixel({10.5, -0.5});
  EXPECT_EQ(PixelAt(f, wall), kWallGrey);
  EXPECT_GT(wall.y(), cam.ToPixel({10.5, 19.5}).y());
  // The domain is 40 x 21 with walls, wider than tall: letterboxed above and below.
  EXPECT_EQ(PixelAt(f, {210, 1}), kBackground);
  EXPECT_EQ(PixelAt(f, {210, 238}), kBackground);
}

TEST(Renderer, NormalModeHueFollowsTheDirection) {
  Snapshot s = Lattice();
  const double angles[] = {0.0, 0.5 * std::numbers::pi, std::numbers::pi, -0.5 * std::numbers::pi};
  const Vec2 where[] = {{5.5, 5.5}, {15.5, 5.5}, {25.5, 5.5}, {35.5, 5.5}};
  for (int k = 0; k < 4; ++k) {
    const int i = static_cast<int>(where[k].y()) * 40 + static_cast<int>(where[k].x());
    s.normal[i] = 100 * Vec2(std::cos(angles[k]), std::sin(angles[k]));
    s.reliable[i] = 1;
  }
  View v;
  v.mode = ColourMode::kNormal;
  v.width = 420;
  v.height = 240;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  const Camera cam = FitCamera(s, v);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(PixelAt(f, cam.ToPixel(where[k])), Cyclic(angles[k])) << k;
  EXPECT_EQ(PixelAt(f, cam.ToPixel({10.5, 10.5})), kDimmed);  // no reliable normal
}

TEST(Renderer, CurvatureMapsAKnownValueToItsColourBarColour) {
  Snapshot s = Lattice();
  const int i = 10 * 40 + 30;
  View v;
  v.mode = ColourMode::kCurvature;
  v.curvature_range = 2.0;
  s.curvature[i] = 1.0;  // half the range: three quarters up the bar
  v.width = 420;
  v.height = 240;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  const Camera cam = FitCamera(s, v);
  EXPECT_EQ(PixelAt(f, cam.ToPixel(s.pos[i])), Diverging(0.5));
  // The bar: 20 % to 80 % of the height at the right; t = 0.75 is at 35 % from the top.
  const Rgb bar = PixelAt(f, {v.width - 120 + 24.0, 0.2 * v.height + 0.25 * 0.6 * v.height});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(bar[c], Diverging(0.5)[c], 4) << c;
}

TEST(Renderer, InterfaceOfADiscIsAClosedLineAtItsRadius) {
  // A disc of the main phase, radius 12, smoothed colour from the SPH sum on the lattice.
  Snapshot s = Lattice();
  const Vec2 c(20, 10);
  const double R = 7;
  for (int i = 0; i < s.n_fluid; ++i) s.phase[i] = (s.pos[i] - c).norm() < R ? 1 : 0;
  const Kernel2D k(s.h);
  for (int i = 0; i < s.n_fluid; ++i) {
    double sum = 0;
    for (int j = 0; j < s.n_fluid; ++j)
      sum += (s.phase[j] == 1) * k.W((s.pos[i] - s.pos[j]).norm());
    s.cbar[i] = sum;
  }
  const FieldSampler field(s);
  const auto segs = InterfaceSegments(field, {5, 0}, {35, 20}, 0.5);
  ASSERT_GT(segs.size(), 40u);
  double worst = 0;
  for (const auto& [a, b] : segs)
    worst = std::max({worst, std::abs((a - c).norm() - R), std::abs((b - c).norm() - R)});
  // Within one particle spacing (a pixel at one pixel per spacing) of the lattice disc's radius.
  EXPECT_LT(worst, 1.0);
  // Closed: every end point is shared by exactly two segments.
  std::map<std::pair<long, long>, int> ends;
  for (const auto& [a, b] : segs)
    for (const Vec2& p : {a, b}) ++ends[{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6)}];
  for (const auto& [p, n] : ends) EXPECT_EQ(n, 2);
}

// Marching squares with every grid point sampled, as InterfaceSegments did before it learnt
// to sample only where a square may be crossed: the reference it must give to the bit.
std::vector<std::pair<Vec2, Vec2>> SampleEverywhere(const FieldSampler& f, const Vec2& lo,
                                                    const Vec2& hi, double step) {
  const int nx = static_cast<int>((hi.x() - lo.x()) / step) + 1;
  const int ny = static_cast<int>((hi.y() - lo.y()) / step) + 1;
  std::vector<double> c(static_cast<size_t>(nx) * ny);
  std::vector<char> ok(c.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) ok[j * nx + i] = f.Colour(lo + step * Vec2(i, j), c[j * nx + i]);
  std::vector<std::pair<Vec2, Vec2>> segs;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int k[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i};
      if (!ok[k[0]] || !ok[k[1]] || !ok[k[2]] || !ok[k[3]]) continue;
      const Vec2 p[4] = {lo + step * Vec2(i, j), lo + step * Vec2(i + 1, j),
                         lo + step * Vec2(i + 1, j + 1), lo + step * Vec2(i, j + 1)};
      std::vector<Vec2> pts;
      for (int e = 0; e < 4; ++e) {
        const double ca = c[k[e]], cb = c[k[(e + 1) % 4]];
        if ((ca >= 0.5) != (cb >= 0.5))
          pts.push_back(p[e] + (0.5 - ca) / (cb - ca) * (p[(e + 1) % 4] - p[e]));
      }
      if (pts.size() == 2) segs.emplace_back(pts[0], pts[1]);
      if (pts.size() == 4) {
        segs.emplace_back(pts[0], pts[1]);
        segs.emplace_back(pts[2], pts[3]);
      }
    }
  return segs;
}

bool SameBits(const std::vector<std::pair<Vec2, Vec2>>& a,
              const std::vector<std::pair<Vec2, Vec2>>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(a[k].first.data(), b[k].first.data(), 2 * sizeof(double)) != 0 ||
        std::memcmp(a[k].second.data(), b[k].second.data(), 2 * sizeof(double)) != 0)
      return false;
  return true;
}

TEST(Renderer, InterfaceSampledNearItGivesTheSegmentsOfSamplingEverywhere) {
  // Two discs (one touching the lattice's edge) with the colour just at 0.5 in places, a
  // rectangle larger than the fluid, and then a colour that is not a number.
  Snapshot s = Lattice();
  const Kernel2D k(s.h);
  for (int i = 0; i < s.n_fluid; ++i)
    s.phase[i] = (s.pos[i] - Vec2(12, 9)).norm() < 6 || (s.pos[i] - Vec2(34, 16)).norm() < 5;
  for (int i = 0; i < s.n_fluid; ++i) {
    double sum = 0;
    for (int j = 0; j < s.n_fluid; ++j)
      sum += (s.phase[j] == 1) * k.W((s.pos[i] - s.pos[j]).norm());
    s.cbar[i] = sum;
  }
  s.cbar[5] = 0.5;
  s.cbar[300] = 0.5 + 1e-12;
  for (const double step : {0.5, 0.37}) {
    const FieldSampler field(s);
    const auto segs = InterfaceSegments(field, {-3, -2}, {43, 23}, step);
    EXPECT_GT(segs.size(), 40u);
    EXPECT_TRUE(SameBits(segs, SampleEverywhere(field, {-3, -2}, {43, 23}, step))) << step;
  }
  s.cbar[410] = std::numeric_limits<double>::quiet_NaN();
  const FieldSampler field(s);
  EXPECT_TRUE(SameBits(InterfaceSegments(field, {0, 0}, {40, 20}, 0.5),
                       SampleEverywhere(field, {0, 0}, {40, 20}, 0.5)));
  // A colour that climbs slowly through 0.5, so that the range near a point is narrow and
  // close to the level: where the range is trusted too far, a crossing goes missing.
  for (int i = 0; i < s.n_fluid; ++i) s.cbar[i] = 0.3 + 0.4 * s.pos[i].x() / 40;
  const FieldSampler ramp(s);
  const auto segs = InterfaceSegments(ramp, {0, 0}, {40, 20}, 0.5);
  EXPECT_GT(segs.size(), 30u);
  EXPECT_TRUE(SameBits(segs, SampleEverywhere(ramp, {0, 0}, {40, 20}, 0.5)));
}

TEST(Renderer, SameSnapshotSameBytes) {
  const Snapshot s = Lattice();
  View v;
  v.width = 320;
  v.height = 160;
  v.overlays[kOverlayCaption] = v.overlays[kOverlayInterface] = true;
  v.case_name = "lattice";
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame a = r->Render(s, v), b = r->Render(s, v);
  EXPECT_EQ(a.rgba, b.rgba);
  auto r2 = MakeRenderer(v.width, v.height);
  EXPECT_EQ(a.rgba, r2->Render(s, v).rgba);
}

}  // namespace
}  // namespace droplab

#include <imgui.h>

namespace droplab {
namespace {

// Panels over the right edge (View::bar_inset): the colour bar is drawn left of them.
TEST(Renderer, TheColourBarKeepsClearOfThePanels) {
  Snapshot s = Lattice();
  for (int i = 0; i < s.size(); ++i) s.pressure[i] = s.pos[i].x() - 20;
  View v;
  v.width = 640;
  v.height = 240;
  v.mode = ColourMode::kPressure;
  v.bar_inset = 200;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  int beside = 0;
  for (int y = 0; y < v.height; ++y)
    for (int x = v.width - v.bar_inset; x < v.width; ++x)
      beside += PixelAt(f, {x + 0.5, y + 0.5}) != kBackground;
  EXPECT_EQ(beside, 0);  // nothing under where the panels are
  // The bar's middle (zero on the diverging map) at the left of the inset.
  const double bar_x = v.width - v.bar_inset - kBarMargin + 24;
  const Rgb mid = PixelAt(f, {bar_x, 0.5 * v.height}), zero = Diverging(0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k], zero[k], 4);
}

// Velocity arrows are the fluid's: none starts inside a wall.
TEST(Renderer, VelocityArrowsStayOutOfTheWalls) {
  Snapshot s = Lattice();
  for (int i = 0; i < s.size(); ++i) s.vel[i] = Vec2(1, 0);
  View v;
  v.width = 420;
  v.height = 240;
  v.overlays[kOverlayVelocity] = true;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  const Camera cam = FitCamera(s, v);
  // Arrows are near-white grey, anti-aliased; the fluid's colours and the walls' grey are not.
  int in_wall = 0, in_fluid = 0;
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      const Rgb c = PixelAt(f, {x + 0.5, y + 0.5});
      if (c[0] < 200 || std::abs(c[0] - c[1]) > 10 || std::abs(c[1] - c[2]) > 10) continue;
      (cam.y1 - (y + 0.5 - cam.oy) / cam.ppm < 0 ? in_wall : in_fluid) += 1;
    }
  EXPECT_EQ(in_wall, 0);
  EXPECT_GT(in_fluid, 0);
}

TEST(Renderer, TheCaptionNamesEachWallWhereTheyDiffer) {
  const Snapshot s = Lattice();
  View v;
  v.case_name = "tank";
  v.contact_angle_deg = 90;
  EXPECT_EQ(CaptionText(s, v), "tank   t = 0.0000 ms   contact angle 90 deg   phase");
  v.walls_differ = true;
  v.wall_angle_deg = {45, 45, 90, NAN};
  v.wall_receding_deg = {45, 45, 80, NAN};
  v.wall_advancing_deg = {45, 45, 100, NAN};
  EXPECT_EQ(CaptionText(s, v),
            "tank   t = 0.0000 ms   walls left 45, right 45, bottom 90 (window 80-100) deg   "
            "phase");
}

// The smooth style fills each phase with its colour to the smoothed colour's 0.5 level, with no
// gaps between particles, walls solid grey; and it is the same bytes for the same snapshot.
TEST(Renderer, SmoothStyleFillsThePhasesToTheirInterface) {
  // The smoothed colour of a straight interface at x = 20: a ramp over the kernel's reach.
  Snapshot s = Lattice();
  for (int i = 0; i < s.n_fluid; ++i)
    s.cbar[i] = std::clamp(0.5 + (s.pos[i].x() - 20) / 6, 0.0, 1.0);
  View v;
  v.width = 420;
  v.height = 240;
  v.style = RenderStyle::kSmooth;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  const Frame f = r->Render(s, v);
  const Camera cam = FitCamera(s, v);
  // Between particle centres, where discs leave gaps, the field is whole.
  for (double x : {3.0, 8.0, 13.0}) {
    EXPECT_EQ(PixelAt(f, cam.ToPixel({x, 10.0})), PhaseColour(0)) << x;
    EXPECT_EQ(PixelAt(f, cam.ToPixel({40 - x, 10.0})), PhaseColour(1)) << x;
  }
  EXPECT_EQ(PixelAt(f, cam.ToPixel({10.0, -0.5})), kWallGrey);
  // The phases meet at x = 20: along a row, the colour turns within a pixel and a half of it.
  const double y = cam.ToPixel({0, 10}).y(), at = cam.ToPixel({20, 10}).x();
  int turn = -1;
  for (int x = 0; x + 1 < v.width; ++x)
    if (PixelAt(f, {x + 0.5, y}) != PhaseColour(1) && PixelAt(f, {x + 1.5, y}) == PhaseColour(1) &&
        x + 1 > cam.ToPixel({15, 0}).x() && x + 1 < cam.ToPixel({25, 0}).x())
      turn = x + 1;
  EXPECT_NEAR(turn, at, 1.5) << "ppm " << cam.ppm;
  EXPECT_EQ(r->Render(s, v).rgba, f.rgba);
}

TEST(Renderer, ImGuiPanelIsDrawnIntoTheFrame) {
  const Snapshot s = Lattice();
  View v;
  v.width = 420;
  v.height = 240;
  auto r = MakeRenderer(v.width, v.height);
  ASSERT_TRUE(r);
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(v.width), static_cast<float>(v.height));
  io.DeltaTime = 1.0f / 30;
  unsigned char* px;
  int w, h;
  io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  ImDrawData* data = nullptr;
  for (int frame = 0; frame < 2; ++frame) {  // an auto-sized window shows from its second frame
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(200, 100));
    ImGui::Begin("Run");
    ImGui::Button("Pause");
    ImGui::End();
    ImGui::Render();
    data = ImGui::GetDrawData();
  }
  const Frame with = r->Render(s, v, data);
  const Frame without = r->Render(s, v);
  // The title bar at (100, 15): ImGui's title colour there, and the scene without panels.
  const ImVec4 title =
      ImGui::GetStyle().Colors[ImGuiCol_TitleBgActive];  // the only window: focused
  const Rgb got = PixelAt(with, {100, 15});
  const Rgb scene = PixelAt(without, {100, 15});
  EXPECT_NE(got, scene);
  // The title colour is drawn opaque over the scene at ImGui's alpha.
  for (int c = 0; c < 3; ++c) {
    const double a = title.w, want = a * 255 * (&title.x)[c] + (1 - a) * scene[c];
    EXPECT_NEAR(got[c], want, 3) << c;
  }
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace droplab

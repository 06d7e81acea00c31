#include "app/case/validation_runs.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "app/case/run_case.h"

namespace droplab {
namespace {

const ValidationRun& FindIn(const std::vector<ValidationRun>& runs, const std::string& name) {
  for (const ValidationRun& r : runs)
    if (r.name == name) return r;
  throw std::invalid_argument("no validation run named " + name);
}

// The run at twice the paper's resolution: dx halved, named _fine.
ValidationRun AtTwiceResolution(ValidationRun run, const std::string& dx) {
  run.name += "_fine";
  run.overrides.push_back("particles.dx=" + dx);
  run.why += "; twice the paper's resolution";
  return run;
}
// A run with one more override, named with `suffix`, restarted from its start's own variant.
ValidationRun Variant(ValidationRun run, const std::string& suffix, const std::string& override_,
                      const std::string& what) {
  run.name += suffix;
  run.overrides.push_back(override_);
  run.why += "; " + what;
  if (!run.restart_from.empty()) run.restart_from += suffix;
  return run;
}

// The five drops on the floor at both resolutions, which the stress and force variants run.
std::vector<std::string> CapDrops() {
  std::vector<std::string> cap_drops;
  for (const char* resolution : {"", "_fine"})
    for (int a : {30, 60, 90, 120, 150})
      cap_drops.push_back("wetting_" + std::to_string(a) + resolution);
  return cap_drops;
}

// The tank at three angles, at the paper's resolution and at twice it.
void TankRuns(std::vector<ValidationRun>& r) {
  // The drag: at 150 / s the 30 degree meniscus overshoots to +10 % at 30 ms, comes within
  // four spacings of the lid and is pulled up to it; at 250 / s it comes up from below.
  for (int a : {30, 60, 120}) {
    const std::string s = std::to_string(a);
    r.push_back({"tank_" + s,
                 "tank",
                 {"walls.left.contact_angle=" + s, "walls.right.contact_angle=" + s,
                  "walls.top.contact_angle=90", "walls.bottom.contact_angle=90", "damping.rate=250",
                  "time.end=60e-3", "time.output_interval=1e-3"},
                 {"rise_left", "rise_right", "level_centre"},
                 "side walls at " + s +
                     " deg, neutral lid and floor (so the water cannot wet the "
                     "lid), drag 250/s against the 30-40 ms slosh, 60 ms, last fifth averaged"});
  }
  // The same at twice the paper's resolution (dx = 31.25 um, four times the particles, about
  // two minutes each): how the near-wall error shrinks with dx. Not run by the tests.
  for (size_t k = 0; k < 3; ++k) r.push_back(AtTwiceResolution(r[k], "31.25e-6"));
}

// The drop on the floor at five angles, at two resolutions, and undamped.
void WettingRuns(std::vector<ValidationRun>& r) {
  // The 30 degree drop spreads furthest against the drag: at 0.6 ms its angle is still
  // falling by a degree every 0.1 ms, by 2 ms by 0.05.
  for (int a : {30, 60, 90, 120, 150}) {
    const std::string s = std::to_string(a), end = a == 30 ? "2" : "0.6";
    r.push_back({"wetting_" + s,
                 "wetting",
                 {"surface.contact_angle=" + s, "damping.rate=1e4", "time.end=" + end + "e-3",
                  "diagnostics.equilibrium_fraction=0.25"},
                 {"contact_length", "height", "angle_left", "angle_right"},
                 "all walls at " + s + " deg, drag 1e4/s against the 0.23 ms ringing, " + end +
                     " ms, last quarter averaged"});
  }
  // The drops at twice the paper's resolution (the smallest, 120 and 150 degrees, then has 24
  // spacings in its contact length): a minute each, the 30 degree drop's 2 ms four. Not run by
  // the tests.
  for (int a : {30, 60, 90, 120, 150})
    r.push_back(AtTwiceResolution(FindIn(r, "wetting_" + std::to_string(a)), "2.5e-6"));
  // The paper's drops undamped to 2 ms, the last 0.5 ms averaged: what the movies show, and
  // what the README's interFoam runs of the same drops compare with (about 40 s each).
  for (int a : {60, 120}) {
    const std::string s = std::to_string(a);
    r.push_back({"wetting_" + s + "_undamped",
                 "wetting",
                 {"surface.contact_angle=" + s, "time.end=2e-3", "time.output_interval=1e-5",
                  "diagnostics.equilibrium_fraction=0.25"},
                 {"contact_length", "height", "angle_left", "angle_right"},
                 "all walls at " + s + " deg, undamped, 2 ms, last 0.5 ms averaged"});
  }
}

// Free drops: the Laplace jump, the n = 2 oscillation, the spurious currents.
void FreeDropRuns(std::vector<ValidationRun>& r) {
  // Free drops (cases/free_drop.toml) 8, 12 and 24 spacings in radius at the paper's dx, in a
  // periodic box five radii wide, held by a drag of 1e5 / s (the acoustic ringing of the start
  // is gone by 0.05 ms): the Laplace jump sigma / R. The 12-spacing drop also at half and a
  // quarter of dx, 24 and 48 spacings: how the jump converges.
  const struct {
    int spacings;
    const char *box, *centre, *radius;
  } drops[] = {{8, "0.2e-3", "0.1e-3", "0.04e-3"},
               {12, "0.3e-3", "0.15e-3", "0.06e-3"},
               {24, "0.6e-3", "0.3e-3", "0.12e-3"}};
  for (const auto& d : drops) {
    const std::string box = d.box, centre = d.centre;
    r.push_back({"laplace_" + std::to_string(d.spacings),
                 "free_drop",
                 {"domain.x_max=" + box, "domain.y_max=" + box, "fill.0.x_max=" + box,
                  "fill.0.y_max=" + box, "fill.1.centre_x=" + centre, "fill.1.centre_y=" + centre,
                  std::string("fill.1.radius=") + d.radius, "damping.rate=1e5", "time.end=0.1e-3",
                  "diagnostics.equilibrium_fraction=0.25"},
                 {"pressure_jump"},
                 "free drop " + std::to_string(d.spacings) +
                     " spacings in radius, box 5 radii, drag 1e5/s, 0.1 ms, last quarter "
                     "averaged"});
  }
  for (const auto& [dx, name] :
       {std::pair{"2.5e-6", "laplace_12_half_dx"}, std::pair{"1.25e-6", "laplace_12_quarter_dx"}}) {
    ValidationRun run = FindIn(r, "laplace_12");
    run.name = name;
    run.overrides.push_back(std::string("particles.dx=") + dx);
    run.why += std::string("; dx = ") + dx + " m";
    r.push_back(run);
  }
  // The n = 2 oscillation of the paper's drop started as an ellipse of semi-axes R (1 + e)
  // and R / (1 + e), e = 0.1, undamped, in a periodic box eight radii wide (its walls add
  // 0.2 % to the period: the outer flow decays as r^-3): period and decay rate from the
  // deformation's extrema over 0.6 ms (five half-periods), at 12 and 24 spacings.
  const ValidationRun oscillation{
      "oscillation_12",
      "free_drop",
      {"domain.x_max=0.48e-3", "domain.y_max=0.48e-3", "fill.0.x_max=0.48e-3",
       "fill.0.y_max=0.48e-3", "fill.1.shape=ellipse", "fill.1.centre_x=0.24e-3",
       "fill.1.centre_y=0.24e-3", "fill.1.radius_x=0.066e-3", "fill.1.radius_y=0.05454545e-3",
       "time.end=0.6e-3", "time.output_interval=2e-6"},
      {"period", "decay_rate"},
      "free drop 12 spacings in radius started as an ellipse (e = 0.1), box 8 radii, "
      "undamped, 0.6 ms"};
  // The spurious currents: the paper's drop left alone, undamped, its speeds averaged over
  // 0.2-0.3 ms (after the start's acoustic ringing), at 12, 24 and 48 spacings.
  const ValidationRun currents{"currents_12",
                               "free_drop",
                               {"time.end=0.3e-3", "diagnostics.equilibrium_fraction=0.3333"},
                               {"max_speed", "mean_speed"},
                               "free drop 12 spacings in radius, box 5 radii, undamped, "
                               "speeds averaged over 0.2-0.3 ms"};
  // (The oscillation at a quarter of dx, 147,000 particles for 16,000 steps, would take 17
  // minutes on two cores: not among them yet.)
  // The same drop at half the amplitude (e = 0.05): a linear mode's period does not depend on it.
  ValidationRun small = oscillation;
  small.name = "oscillation_12_e0.05";
  small.overrides.insert(small.overrides.end(),
                         {"fill.1.radius_x=0.063e-3", "fill.1.radius_y=0.05714286e-3"});
  small.why = "oscillation_12 at half the amplitude, e = 0.05";
  r.push_back(small);
  for (const ValidationRun& base : {oscillation, currents}) {
    r.push_back(base);
    for (const auto& [dx, suffix] :
         {std::pair{"2.5e-6", "_half_dx"}, std::pair{"1.25e-6", "_quarter_dx"}}) {
      if (base.name == oscillation.name && dx == std::string("1.25e-6")) continue;
      ValidationRun run = base;
      run.name += suffix;
      run.overrides.push_back(std::string("particles.dx=") + dx);
      run.why += std::string("; dx = ") + dx + " m";
      r.push_back(run);
    }
  }
}

// Contact-angle hysteresis: advancing, receding, pinned, a single angle.
void HysteresisRuns(std::vector<ValidationRun>& r) {
  // Contact-angle hysteresis (README, "Contact-angle hysteresis"). The paper's wetting drop
  // with a window [40, 70] spreads from its tangent circle and stops at the cap of 70 degrees
  // (the drag of the wetting runs; the static angle is set to the window's end it should stop
  // at, so that the reference is that cap). From its state, a window [100, 130] makes it
  // recede to the cap of 100: under the wetting runs' drag of 1e4 / s the receding drop
  // rocks, its angle leaves the window again after it first enters, and it stops at 103
  // degrees, 4 % short, which is the window doing its job on an underdamped drop; 3e4 / s
  // makes the approach quasi-static. A window [50, 90] around the drop's 70 degrees pins
  // both contact points; a single static angle of 50 degrees moves them.
  const std::vector<std::string> drop = {"diagnostics.equilibrium_fraction=0.25"};
  const auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), drop.begin(), drop.end());
    return extra;
  };
  r.push_back({"hysteresis_advancing",
               "wetting",
               with({"surface.contact_angle=70", "surface.advancing_angle=70",
                     "surface.receding_angle=40", "damping.rate=1e4", "time.end=0.6e-3"}),
               {"contact_length", "height"},
               "window [40, 70] deg from the tangent circle, drag 1e4/s, 0.6 ms: stops at the "
               "cap of 70"});
  r.push_back({"hysteresis_receding",
               "wetting",
               with({"surface.contact_angle=100", "surface.advancing_angle=130",
                     "surface.receding_angle=100", "damping.rate=3e4", "time.end=2e-3"}),
               {"contact_length", "height"},
               "from hysteresis_advancing, window [100, 130] deg, drag 3e4/s, to 2 ms: "
               "recedes to the cap of 100",
               "hysteresis_advancing"});
  r.push_back({"hysteresis_pinned",
               "wetting",
               with({"surface.contact_angle=70", "surface.advancing_angle=90",
                     "surface.receding_angle=50", "damping.rate=1e4", "time.end=1.1e-3"}),
               {"contact_drift"},
               "from hysteresis_advancing, window [50, 90] deg, drag 1e4/s, 0.5 ms: pinned",
               "hysteresis_advancing"});
  r.push_back({"hysteresis_static_50",
               "wetting",
               with({"surface.contact_angle=50", "damping.rate=1e4", "time.end=1.1e-3"}),
               {"contact_drift"},
               "from hysteresis_advancing, one static angle of 50 deg, drag 1e4/s, 0.5 ms: "
               "spreads",
               "hysteresis_advancing"});
  // The same at twice the paper's resolution, each from its own resolution's start.
  for (const char* name : {"hysteresis_advancing", "hysteresis_receding", "hysteresis_pinned",
                           "hysteresis_static_50"}) {
    ValidationRun fine = AtTwiceResolution(FindIn(r, name), "2.5e-6");
    if (!fine.restart_from.empty()) fine.restart_from += "_fine";
    r.push_back(fine);
  }
}

// The drop on the incline below and above its Furmidge threshold.
void InclineRuns(std::vector<ValidationRun>& r) {
  // The incline (cases/incline.toml, window [40, 70]) from wetting_60's settled drop, at 0.8
  // and 1.25 times the 2D Furmidge threshold g* = sigma (cos 40 - cos 70) / (|drho| A) =
  // 1.0558e4 m/s^2 for its 448 oil particles, 1 ms: below it the drop deforms and stops.
  for (const auto& [name, g] :
       {std::pair{"incline_0.8", "8446"}, std::pair{"incline_1.25", "13197"}})
    r.push_back({name,
                 "incline",
                 {std::string("gravity.x=") + g, "time.end=1.6e-3",
                  "diagnostics.equilibrium_fraction=0.25"},
                 {"contact_drift"},
                 std::string("from wetting_60, gravity.x = ") + g + " m/s^2 along the floor, 1 ms",
                 "wetting_60"});
  // At twice the resolution the drop has four times the particles and the same area, so the
  // same g*.
  for (const char* name : {"incline_0.8", "incline_1.25"}) {
    ValidationRun fine = AtTwiceResolution(FindIn(r, name), "2.5e-6");
    fine.restart_from += "_fine";
    r.push_back(fine);
  }
}

// The drop on the ceiling and on a side wall.
void AnyWallRuns(std::vector<ValidationRun>& r) {
  // The 60 degree drop on the ceiling and on the left wall (the box turned with it): the
  // floor's contact length, whichever wall the drop is on.
  r.push_back(
      {"wetting_60_ceiling",
       "wetting",
       {"surface.contact_angle=60", "damping.rate=1e4", "time.end=0.6e-3",
        "diagnostics.equilibrium_fraction=0.25", "fill.1.centre_y=0.19e-3", "diagnostics.wall=top"},
       {"contact_length", "height", "angle_left", "angle_right"},
       "wetting_60 hanging from the top wall"});
  r.push_back({"wetting_60_left_wall",
               "wetting",
               {"surface.contact_angle=60", "damping.rate=1e4", "time.end=0.6e-3",
                "diagnostics.equilibrium_fraction=0.25", "domain.x_max=0.25e-3",
                "domain.y_max=0.51e-3", "fill.0.x_max=0.25e-3", "fill.0.y_max=0.51e-3",
                "fill.1.centre_x=0.06e-3", "fill.1.centre_y=0.255e-3", "diagnostics.wall=left"},
               {"contact_length", "height", "angle_left", "angle_right"},
               "wetting_60 on the left wall, the box turned on its side"});
  for (const char* name : {"wetting_60_ceiling", "wetting_60_left_wall"})
    r.push_back(AtTwiceResolution(FindIn(r, name), "2.5e-6"));
}

// The drop pressed on the floor by a body force.
void BodyForceRuns(std::vector<ValidationRun>& r) {
  // The 60 degree drop pressed on the floor by a body force across it (the oil, lighter, is
  // pushed down by gravity.y > 0), at Bond numbers (rho_water - rho_oil) g R^2 / sigma of 0.5
  // and 2 for R = 0.06 mm: the 2D Young-Laplace shape of its area (engine/sessile_drop.h).
  for (const auto& [bond, g] : {std::pair{"0.5", "38731"}, std::pair{"2", "154924"}})
    r.push_back({std::string("wetting_60_bond_") + bond,
                 "wetting",
                 {"surface.contact_angle=60", "damping.rate=1e4", "time.end=1.5e-3",
                  std::string("gravity.y=") + g, "diagnostics.equilibrium_fraction=0.25"},
                 {"contact_length", "height"},
                 std::string("wetting_60 under gravity.y = ") + g + " m/s^2 (Bond number " + bond +
                     "), drag 1e4/s, 1.5 ms, last quarter averaged"});
}

// The paper's own wall rules.
void PaperRuleRuns(std::vector<ValidationRun>& r) {
  // The paper's own wall rules (METHOD.md section 3 as written: the wall copies the colour in
  // front of it, every contact-line particle within 2h is turned, the wall particles' normals
  // take part in the curvature), to show what the defaults change. Not run by the tests.
  for (const char* name : {"tank_30", "wetting_60", "wetting_90", "wetting_120"}) {
    ValidationRun paper = FindIn(r, name);
    paper.name += "_paper_rules";
    paper.overrides.insert(paper.overrides.end(),
                           {"surface.wall_colour=normal", "surface.turned_depth=3",
                            "surface.curvature_from_walls=true"});
    paper.why += "; the paper's wall colour, turned depth and curvature";
    r.push_back(paper);
  }
}

// The surface stress force's variants.
void StressRuns(std::vector<ValidationRun>& r) {
  // The surface stress force (surface.force = "stress") beside the CSF rows: the free drops,
  // the drops, tanks, any-wall drops, hysteresis and incline at two resolutions, each
  // restarted from its own force's start (README, "Convergence").
  std::vector<std::string> stressed = {
      "laplace_12",           "laplace_12_half_dx", "oscillation_12",     "oscillation_12_half_dx",
      "oscillation_12_e0.05", "currents_12",        "currents_12_half_dx"};
  const std::vector<std::string> cap_drops = CapDrops();
  stressed.insert(stressed.end(), cap_drops.begin(), cap_drops.end());
  for (const char* name : {"tank_30",
                           "tank_60",
                           "tank_120",
                           "tank_30_fine",
                           "tank_60_fine",
                           "tank_120_fine",
                           "hysteresis_advancing",
                           "hysteresis_receding",
                           "hysteresis_pinned",
                           "hysteresis_static_50",
                           "hysteresis_advancing_fine",
                           "hysteresis_receding_fine",
                           "hysteresis_pinned_fine",
                           "hysteresis_static_50_fine",
                           "incline_0.8",
                           "incline_1.25",
                           "incline_0.8_fine",
                           "incline_1.25_fine",
                           "wetting_60_ceiling",
                           "wetting_60_left_wall",
                           "wetting_60_ceiling_fine",
                           "wetting_60_left_wall_fine"})
    stressed.push_back(name);
  for (const std::string& name : stressed)
    r.push_back(
        Variant(FindIn(r, name), "_stress", "surface.force=stress", "the surface stress force"));
  // The contact-line force (surface.contact_model = "force", README "Contact lines") beside
  // the angle model's rows: the drops at both resolutions, the tanks, hysteresis (the window
}

// The contact-line force's variants, its Furmidge and line-friction runs.
void ForceRuns(std::vector<ValidationRun>& r) {
  // as a static friction), the any-wall drops and the drop pressed by a body force, each
  // restarted from its own model's start.
  std::vector<std::string> forced = CapDrops();
  for (const char* name :
       {"tank_30", "tank_60", "tank_120", "hysteresis_advancing", "hysteresis_receding",
        "hysteresis_pinned", "hysteresis_static_50", "wetting_60_ceiling", "wetting_60_left_wall",
        "wetting_60_bond_0.5", "wetting_60_bond_2"})
    forced.push_back(name);
  for (const std::string& name : forced)
    r.push_back(Variant(FindIn(r, name), "_force", "surface.contact_model=force",
                        "contact lines moved by forces"));
  // 2D Furmidge with the window as a static friction: at 0.9 and 1.1 times g* for two windows,
  // [40, 70] (g* = 1.0558e4 m/s^2 for the 448 oil particles, as for incline_0.8) and [50, 80]
  // around a static 65 (g* = sigma (cos 50 - cos 80) / (|drho| A) = 1.1683e4 m/s^2), from the
  // force model's settled 60 degree drop, 2 ms with no drag (the drag of 1e4 / s the angle
  // model's rows keep slows the drop's deformation to a creep that outlasts them), the drift
  // over the last 0.5 ms.
  for (const auto& [window, g_star, extra] :
       {std::tuple{std::string("40_70"), 1.0558e4, std::vector<std::string>{}},
        std::tuple{
            std::string("50_80"), 1.1683e4,
            std::vector<std::string>{"surface.contact_angle=65", "surface.advancing_angle=80",
                                     "surface.receding_angle=50"}}}) {
    for (const auto& [ratio, factor] : {std::pair{"0.9", 0.9}, std::pair{"1.1", 1.1}}) {
      char g[32];
      std::snprintf(g, sizeof g, "%.0f", factor * g_star);
      std::vector<std::string> overrides = {
          std::string("gravity.x=") + g, "time.end=2.6e-3", "damping.until=0.6e-3",
          "diagnostics.equilibrium_fraction=0.25", "surface.contact_model=force"};
      overrides.insert(overrides.end(), extra.begin(), extra.end());
      r.push_back({"incline_" + window + "_" + ratio + "_force",
                   "incline",
                   overrides,
                   {"contact_drift"},
                   std::string("from wetting_60_force, window [") + window.substr(0, 2) + ", " +
                       window.substr(3) + "] deg, gravity.x = " + g + " m/s^2 (" + ratio +
                       " g*) along the floor, 2 ms undamped; contact lines moved by forces",
                   "wetting_60_force"});
    }
  }
  // Line friction: the undamped 60 degree drop spreading with zeta = 0.3 Pa s, ten times the
  // wedge's viscous friction, against Blake's law for a cap (engine/spreading_law.h), 2 ms, at
  // the paper's resolution and at half its dx.
  r.push_back(
      {"wetting_60_friction_force",
       "wetting",
       {"surface.contact_angle=60", "surface.contact_model=force", "surface.line_friction=0.3",
        "time.end=2e-3", "diagnostics.equilibrium_fraction=0.25"},
       {"law_deviation", "contact_length", "angle_left", "angle_right"},
       "the 60 degree drop with line friction 0.3 Pa s, undamped, 2 ms: Blake's law; "
       "contact lines moved by forces"});
  ValidationRun fine = AtTwiceResolution(FindIn(r, "wetting_60_friction_force"), "2.5e-6");
  fine.name = "wetting_60_friction_fine_force";  // as the other force rows at that resolution
  r.push_back(fine);
  // The drop pressed at Bo = 2 at half the paper's dx under both models (two minutes each): at
  // the paper's dx the puddle's edge, curvature sqrt(b) = 2.4e4 / m, turns by 0.59 in
  // cos(theta) between the wall and the force model's cut 2h + 2 dx above it.
  for (const char* name : {"wetting_60_bond_2", "wetting_60_bond_2_force"}) {
    ValidationRun run = AtTwiceResolution(FindIn(r, name), "2.5e-6");
    if (run.name.ends_with("_force_fine")) run.name = "wetting_60_bond_2_fine_force";
    r.push_back(run);
  }
}

}  // namespace

const std::vector<ValidationRun>& ValidationRuns() {
  static const std::vector<ValidationRun> runs = [] {
    std::vector<ValidationRun> r;
    TankRuns(r);
    WettingRuns(r);
    FreeDropRuns(r);
    HysteresisRuns(r);
    InclineRuns(r);
    AnyWallRuns(r);
    BodyForceRuns(r);
    PaperRuleRuns(r);
    StressRuns(r);
    ForceRuns(r);
    return r;
  }();
  return runs;
}

const ValidationRun& FindValidationRun(const std::string& name) {
  return FindIn(ValidationRuns(), name);
}

int RunValidation(const ValidationRun& run, const std::string& cases_dir,
                  const std::string& out_dir, int threads, RunSummary& summary, Series* series) {
  RunOptions opt;
  if (!run.restart_from.empty()) {
    RunSummary start;
    const std::string start_dir = out_dir + "/start";
    const int code =
        RunValidation(FindValidationRun(run.restart_from), cases_dir, start_dir, threads, start);
    if (code != 0) {
      summary = start;
      return code;
    }
    opt.restart = start_dir + "/state.csv";
  }
  opt.case_path = cases_dir + "/" + run.case_name + ".toml";
  opt.overrides = run.overrides;
  opt.out_dir = out_dir;
  opt.threads = threads;
  opt.progress = false;
  return RunCase(opt, &summary, series);
}

}  // namespace droplab

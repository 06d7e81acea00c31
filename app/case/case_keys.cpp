// The case file's keys, section by section, in the order they are read: each key's type,
// unit, range, meaning, where its value lives in a Case, and for some a widget and a live
// setter (parameter_table.h holds the table's types and what reads it).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/parameter_table.h"
#include "app/case/shown_wall.h"
#include "engine/wall_frame.h"

namespace droplab {
namespace {

// Builders for the entries below: each names the key, its unit, what it accepts, its meaning
// and a function giving the place of its value in a Case.
using NumberRef = std::function<double&(Case&, int)>;

Key Basic(std::string path, KeyType type, std::string unit, std::string meaning,
          Need need = Need::kOptional, Range range = {}) {
  Key k;
  k.path = std::move(path);
  k.type = type;
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  k.need = need;
  k.range = range;
  return k;
}

Key NumberKey(std::string path, std::string unit, Need need, Range range, std::string meaning,
              NumberRef ref) {
  Key k =
      Basic(std::move(path), KeyType::kNumber, std::move(unit), std::move(meaning), need, range);
  k.get = [ref](const Case& c, int e) {
    Case copy = c;  // the reference is only read
    return KeyValue(ref(copy, e));
  };
  k.set = [ref](Case& c, int e, const KeyValue& v) { ref(c, e) = std::get<double>(v); };
  return k;
}

Key BoolKey(std::string path, std::string meaning, std::function<bool&(Case&)> ref) {
  Key k = Basic(std::move(path), KeyType::kBool, "", std::move(meaning));
  k.get = [ref](const Case& c, int) {
    Case copy = c;
    return KeyValue(ref(copy));
  };
  k.set = [ref](Case& c, int, const KeyValue& v) { ref(c) = std::get<bool>(v); };
  return k;
}

// A string key with a fixed set of values, kept in Params as an enum.
template <typename Enum>
Key ChoiceKey(std::string path, Need need, std::vector<std::string> choices, std::string meaning,
              std::function<Enum&(Case&, int)> ref) {
  Key k = Basic(std::move(path), KeyType::kString, "", std::move(meaning), need);
  k.choices = choices;
  k.get = [ref, choices](const Case& c, int e) {
    Case copy = c;
    return KeyValue(choices[static_cast<size_t>(ref(copy, e))]);
  };
  k.set = [ref, choices](Case& c, int e, const KeyValue& v) {
    for (size_t i = 0; i < choices.size(); ++i)
      if (choices[i] == std::get<std::string>(v)) ref(c, e) = static_cast<Enum>(i);
  };
  return k;
}

// A key naming a phase; the setter looks the name up among the phases read before.
Key PhaseKey(std::string path, std::string meaning, std::function<int&(Case&, int)> ref) {
  Key k = Basic(std::move(path), KeyType::kString, "", std::move(meaning), Need::kRequired);
  k.get = [ref](const Case& c, int e) {
    Case copy = c;
    const int i = ref(copy, e);
    return KeyValue(i < static_cast<int>(c.params.phases.size()) ? c.params.phases[i].name : "");
  };
  k.set = [ref](Case& c, int e, const KeyValue& v) {
    const std::string& name = std::get<std::string>(v);
    std::string known;
    for (size_t i = 0; i < c.params.phases.size(); ++i) {
      if (c.params.phases[i].name == name) {
        ref(c, e) = static_cast<int>(i);
        return;
      }
      known += (known.empty() ? "" : ", ") + c.params.phases[i].name;
    }
    throw std::invalid_argument("no phase named \"" + name + "\"; phases are: " + known);
  };
  return k;
}

// The rules a running case's walls keep, R <= theta <= A. A new static angle takes the end of
// the window it passes with it.
void MoveStaticAngle(WallSpec& w, double degrees) {
  if (w.HasWindow()) {
    w.receding_angle_deg = std::min(w.receding(), degrees);
    w.advancing_angle_deg = std::max(w.advancing(), degrees);
  }
  w.contact_angle_deg = degrees;
}

// A window end moved past the other end takes it with it, and past the static angle takes that.
void MoveWindowEnd(WallSpec& w, bool advancing, double v) {
  const double receding = advancing ? std::min(w.receding(), v) : v;
  const double advancing_end = advancing ? v : std::max(w.advancing(), v);
  w.receding_angle_deg = receding;
  w.advancing_angle_deg = advancing_end;
  w.contact_angle_deg = std::clamp(w.contact_angle_deg, receding, advancing_end);
}

Key WithDefault(Key k, std::string text) {
  k.default_text = std::move(text);
  return k;
}

Key WithWidget(Key k, Widget w, std::function<void(Params&, double)> live = nullptr) {
  k.widget = std::move(w);
  k.live = std::move(live);
  return k;
}

// The fluid box and its periodic axes.
void DomainKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(NumberKey("domain.x_min", "m", N::kRequired, {},
                "left edge of the fluid box (walls lie outside it)",
                [](Case& c, int) -> double& { return c.params.domain_min.x(); }));
  add(NumberKey("domain.x_max", "m", N::kRequired, {}, "right edge of the fluid box",
                [](Case& c, int) -> double& { return c.params.domain_max.x(); }));
  add(NumberKey("domain.y_min", "m", N::kRequired, {}, "bottom edge of the fluid box",
                [](Case& c, int) -> double& { return c.params.domain_min.y(); }));
  add(NumberKey("domain.y_max", "m", N::kRequired, {}, "top edge of the fluid box",
                [](Case& c, int) -> double& { return c.params.domain_max.y(); }));
  for (int axis = 0; axis < 2; ++axis) {
    const std::string x = axis ? "y" : "x";
    add(BoolKey(
        "domain.periodic_" + x,
        "periodic in " + x + " (no " + (axis ? "bottom or top" : "left or right") + " wall then)",
        [axis](Case& c) -> bool& { return c.params.periodic[axis]; }));
  }
}

// The liquids.
void PhaseKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  {
    Key name = Basic("phases[].name", KeyType::kString, "",
                     "name used by fill, events and surface.main_phase", N::kRequired);
    name.get = [](const Case& c, int e) { return KeyValue(c.params.phases[e].name); };
    name.set = [](Case& c, int e, const KeyValue& v) {
      const std::string& s = std::get<std::string>(v);
      for (int other = 0; other < e; ++other)
        if (c.params.phases[other].name == s)
          throw std::invalid_argument("\"" + s + "\" is defined twice");
      c.params.phases[e].name = s;
    };
    add(name);
  }
  add(NumberKey("phases[].density", "kg/m^3", N::kRequired, Positive(), "rest density",
                [](Case& c, int e) -> double& { return c.params.phases[e].rest_density; }));
  add(NumberKey("phases[].viscosity", "Pa s", N::kRequired, Positive(), "dynamic viscosity",
                [](Case& c, int e) -> double& { return c.params.phases[e].viscosity; }));
}

// The static angle and the hysteresis window of every wall, and sigma.
void ContactAngleKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  {
    Key angle = NumberKey("surface.contact_angle", "deg", N::kRequired, Open(0, 180),
                          "static contact angle of every wall, through the main phase; "
                          "walls.SIDE.contact_angle overrides it for one wall",
                          nullptr);
    angle.get = [](const Case& c, int) { return KeyValue(ShownContactAngle(c.params)); };
    angle.set = [](Case& c, int, const KeyValue& v) {
      for (WallSpec& w : c.params.walls) w.contact_angle_deg = std::get<double>(v);
    };
    // 1 to 179 degrees: 240 pixels wide (panels.cpp), under a degree a pixel, so that a drag
    // reaches every whole degree.
    angle.widget = Widget{"Contact angle", 1.0f, 179.0f, 1, "%.0f deg"};
    angle.live = [](Params& p, double v) {
      for (WallSpec& w : p.walls) MoveStaticAngle(w, v);
    };
    angle.shown = [](const Params& p) { return !WallsDiffer(p); };
    add(angle);
  }
  // The hysteresis window. A slider moved past the other end, or past the static angle, takes
  // them with it (MoveWindowEnd), so a running case always has R <= theta <= A.
  for (const bool advancing : {true, false}) {
    const std::string end = advancing ? "advancing" : "receding";
    Key window = NumberKey(
        "surface." + end + "_angle", "deg", N::kOptional, Open(0, 180),
        "the " + end + " angle of every wall, through the main phase: a contact line stays " +
            "pinned while its angle lies between the receding and the advancing angle, " +
            (advancing ? "advances at this one" : "recedes at this one") +
            " (README, Contact-angle hysteresis); walls.SIDE." + end +
            "_angle overrides it for one wall",
        nullptr);
    window.get = [advancing](const Case& c, int) {
      const WallSpec& w = ShownWall(c.params);
      return KeyValue(advancing ? w.advancing() : w.receding());
    };
    window.set = [advancing](Case& c, int, const KeyValue& v) {
      (advancing ? c.advancing_angle_deg : c.receding_angle_deg) = std::get<double>(v);
    };
    window.default_text = "surface.contact_angle (no hysteresis)";
    window.widget =
        Widget{advancing ? "Advancing angle" : "Receding angle", 1.0f, 179.0f, 1, "%.0f deg"};
    window.live = [advancing](Params& p, double v) {
      for (WallSpec& w : p.walls) MoveWindowEnd(w, advancing, v);
    };
    window.shown = [](const Params& p) { return !WallsDiffer(p); };
    add(window);
  }
  add(WithWidget(NumberKey("surface.sigma", "N/m", N::kRequired, Positive(), "interfacial tension",
                           [](Case& c, int) -> double& { return c.params.sigma; }),
                 {"Surface tension", 0.001f, 0.2f, 1, "%.4f N/m"},
                 [](Params& p, double v) { p.sigma = v; }));
}

// How the surface force and the contact lines are modelled.
void SurfaceKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(NumberKey("surface.turned_depth", "dx", N::kOptional, AtLeast(0),
                "contact-line fluid particles closer than this to a wall get the contact-angle "
                "normal: 1 turns the first fluid layer only, 3 (= 2h / dx) all within 2h as in "
                "METHOD.md, 0 none (the wall particles are turned too when "
                "surface.curvature_from_walls)",
                [](Case& c, int) -> double& { return c.params.turned_depth_dx; }));
  add(BoolKey("surface.curvature_from_walls",
              "true sums the wall particles' contact-angle normals into the curvature of the fluid "
              "near the wall, as METHOD.md does; false leaves them out (README, Where the method "
              "differs)",
              [](Case& c) -> bool& { return c.params.curvature_from_walls; }));
  add(ChoiceKey<WallColourRule>(
      "surface.wall_colour", N::kOptional, {"normal", "contact_angle"},
      "how wall particles get their colour: \"contact_angle\" continues the interface into the "
      "wall at the contact angle, \"normal\" copies the first fluid layer in front (the paper)",
      [](Case& c, int) -> WallColourRule& { return c.params.wall_colour; }));
  add(ChoiceKey<SurfaceForceKind>(
      "surface.force", N::kOptional, {"csf", "stress"},
      "the surface force: \"csf\" sigma kappa grad(cbar) with the CSPM curvature (the paper), "
      "\"stress\" the divergence of the surface stress, pairwise (README, Convergence)",
      [](Case& c, int) -> SurfaceForceKind& { return c.params.surface_force; }));
  add(ChoiceKey<ContactModel>(
      "surface.contact_model", N::kOptional, {"angle", "force"},
      "how contact lines meet the walls: \"force\" moves them by the unbalanced Young force, "
      "surface.line_friction and a static friction within the window; \"angle\" imposes the "
      "contact angle on the normals and the wall colour, a window pinning lines (the paper) "
      "(README, Contact lines)",
      [](Case& c, int) -> ContactModel& { return c.params.contact_model; }));
  // Live, for a class to slow a spreading line down and speed it up again (README, Contact
  // lines): the contact-line force reads it every step.
  Key friction = WithWidget(
      NumberKey("surface.line_friction", "Pa s", N::kOptional, AtLeast(0),
                "contact-line friction zeta: a line moving at U along the wall feels -zeta U per "
                "unit length, so where it dominates U = sigma (cos theta_s - cos theta_d) / zeta "
                "(surface.contact_model = \"force\" only)",
                [](Case& c, int) -> double& { return c.params.line_friction; }),
      {"Line friction", 0.0f, 1.0f, 1, "%.3f Pa s"},
      [](Params& p, double v) { p.line_friction = v; });
  friction.shown = [](const Params& p) { return p.contact_model == ContactModel::kForce; };
  add(friction);
  add(BoolKey("surface.wall_support",
              "true lets the wall carry the surface force's push into it on a contact line's "
              "particles closer to it than dx / 2 (surface.contact_model = \"force\" only; "
              "README, Contact lines)",
              [](Case& c) -> bool& { return c.params.wall_support; }));
  add(PhaseKey("surface.main_phase",
               "the phase with colour 1; contact angles are measured through it",
               [](Case& c, int) -> int& { return c.params.main_phase; }));
}

// Each wall: its layers, and its own angle and window.
void WallKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  for (int s = 0; s < 4; ++s) {
    const std::string side = kSideNames[s];
    Key layers =
        Basic("walls." + side + ".layers", KeyType::kInteger, "",
              "rows of wall particles, each dx thick; together at least the kernel support 2h. "
              "Leave the [walls." +
                  side + "] table out for an open (or periodic) side",
              N::kWithTable, AtLeast(1));
    layers.get = [s](const Case& c, int) { return KeyValue(long{c.params.walls[s].layers}); };
    layers.set = [s](Case& c, int, const KeyValue& v) {
      c.params.walls[s].layers = static_cast<int>(std::get<long>(v));
      c.params.walls[s].present = true;
    };
    layers.default_text = "required if the wall exists";
    add(layers);
    // Where the walls differ, the panel shows these sliders for each wall instead of the
    // surface.* ones for all.
    std::string shown_side = side;
    shown_side[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(shown_side[0])));
    const auto this_wall = [s](const Params& p) { return p.walls[s].present && WallsDiffer(p); };
    Key angle = WithDefault(
        NumberKey("walls." + side + ".contact_angle", "deg", N::kOptional, Open(0, 180),
                  "static contact angle of this wall, through the main phase",
                  [s](Case& c, int) -> double& { return c.params.walls[s].contact_angle_deg; }),
        "surface.contact_angle");
    angle.widget = Widget{shown_side + " wall angle", 1.0f, 179.0f, 1, "%.0f deg"};
    angle.live = [s](Params& p, double v) { MoveStaticAngle(p.walls[s], v); };
    angle.shown = this_wall;
    add(angle);
    for (const bool advancing : {true, false}) {
      const std::string end = advancing ? "advancing" : "receding";
      Key window =
          WithDefault(NumberKey("walls." + side + "." + end + "_angle", "deg", N::kOptional,
                                Open(0, 180), "the " + end + " angle of this wall",
                                [s, advancing](Case& c, int) -> double& {
                                  WallSpec& w = c.params.walls[s];
                                  return advancing ? w.advancing_angle_deg : w.receding_angle_deg;
                                }),
                      "surface." + end + "_angle");
      // The panel starts at the window's end, the static angle where the case sets none.
      window.get = [s, advancing](const Case& c, int) {
        const WallSpec& w = c.params.walls[s];
        return KeyValue(advancing ? w.advancing() : w.receding());
      };
      window.widget = Widget{shown_side + " wall " + end, 1.0f, 179.0f, 1, "%.0f deg"};
      window.live = [s, advancing](Params& p, double v) {
        MoveWindowEnd(p.walls[s], advancing, v);
      };
      window.shown = this_wall;
      add(window);
    }
  }
  add(BoolKey("walls.impermeable",
              "true puts a fluid particle whose centre crosses a wall's surface back on it and "
              "takes off its velocity into the wall; false (the paper) leaves the wall "
              "particles' pressure alone to keep fluid out, and a particle that reaches the "
              "first wall layer stops the run (README, Contact lines)",
              [](Case& c) -> bool& { return c.params.impermeable_walls; }));
}

// The regions the lattice is filled with.
void FillKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(PhaseKey("fill[].phase",
               "phase given to the lattice cells inside the region; later regions override "
               "earlier ones, cells in none stay empty",
               [](Case& c, int e) -> int& { return c.params.fills[e].phase; }));
  add(ChoiceKey<Shape>("fill[].shape", N::kRequired, {"rectangle", "circle", "ellipse"},
                       "the region's shape",
                       [](Case& c, int e) -> Shape& { return c.params.fills[e].shape; }));
  const auto corner = [&](const char* name, const char* meaning, bool max, int axis) {
    add(WithDefault(NumberKey(std::string("fill[].") + name, "m", N::kOptional, {}, meaning,
                              [max, axis](Case& c, int e) -> double& {
                                FillRegion& r = c.params.fills[e];
                                return max ? r.max[axis] : r.min[axis];
                              }),
                    "required for a rectangle"));
  };
  corner("x_min", "rectangle left edge", false, 0);
  corner("x_max", "rectangle right edge", true, 0);
  corner("y_min", "rectangle bottom edge", false, 1);
  corner("y_max", "rectangle top edge", true, 1);
  for (int axis = 0; axis < 2; ++axis)
    add(WithDefault(
        NumberKey(std::string("fill[].centre_") + (axis ? "y" : "x"), "m", N::kOptional, {},
                  std::string("centre ") + (axis ? "y" : "x"),
                  [axis](Case& c, int e) -> double& { return c.params.fills[e].centre[axis]; }),
        "required for a circle or ellipse"));
  {
    Key radius = WithDefault(
        NumberKey("fill[].radius", "m", N::kOptional, Positive(), "radius",
                  [](Case& c, int e) -> double& { return c.params.fills[e].radii.x(); }),
        "required for a circle");
    radius.set = [](Case& c, int e, const KeyValue& v) {
      c.params.fills[e].radii = Vec2::Constant(std::get<double>(v));
    };
    add(radius);
  }
  for (int axis = 0; axis < 2; ++axis)
    add(WithDefault(
        NumberKey(std::string("fill[].radius_") + (axis ? "y" : "x"), "m", N::kOptional, Positive(),
                  std::string("semi-axis along ") + (axis ? "y" : "x"),
                  [axis](Case& c, int e) -> double& { return c.params.fills[e].radii[axis]; }),
        "required for an ellipse"));
}

// How far the case runs, its outputs and its step.
void TimeKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(NumberKey("time.end", "s", N::kRequired, Positive(), "simulated time at which the run stops",
                [](Case& c, int) -> double& { return c.run.t_end; }));
  add(NumberKey("time.output_interval", "s", N::kRequired, Positive(),
                "interval of the rows of series.csv",
                [](Case& c, int) -> double& { return c.run.output_interval; }));
  add(NumberKey("time.acoustic_cfl", "", N::kOptional, Closed(0.05, 1),
                "C in the acoustic step limit C h / (c0 + max|v|); the leap-frog's linear limit "
                "is 1.86, and above 0.4 the density error grows (README, \"Where the method "
                "differs\")",
                [](Case& c, int) -> double& { return c.params.acoustic_cfl; }));
}

// The shear events.
void EventKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(NumberKey("events[].time", "s", N::kRequired, AtLeast(0), "when the event happens",
                [](Case& c, int e) -> double& { return c.params.events[e].time; }));
  add(ChoiceKey<ShearKind>(
      "events[].kind", N::kRequired, {"shear_flow", "shear_drive"},
      "\"shear_flow\": at the time, set V_x = D y (l - y) on a phase, y from domain.y_min, once "
      "(the paper's words); \"shear_drive\": the same, and from then on pull the phase above "
      "events[].above towards that profile at events[].rate, holding the flow (README, The "
      "shear drive)",
      [](Case& c, int e) -> ShearKind& { return c.params.events[e].kind; }));
  add(PhaseKey("events[].phase", "phase whose particles get the velocity",
               [](Case& c, int e) -> int& { return c.params.events[e].phase; }));
  add(WithWidget(NumberKey("events[].peak_speed", "m/s", N::kRequired, {}, "V_x at y = l / 2",
                           [](Case& c, int e) -> double& { return c.params.events[e].peak_speed; }),
                 {"Shear peak", 0.0f, 3.0f, 1, "%.2f m/s"},
                 // Every event: one still to come uses it, one past imposes it again at once.
                 [](Params& p, double v) {
                   for (ShearEvent& e : p.events) e.peak_speed = v;
                 }));
  add(NumberKey("events[].height", "m", N::kRequired, Positive(), "l, the height of the profile",
                [](Case& c, int e) -> double& { return c.params.events[e].height; }));
  add(NumberKey("events[].above", "m", N::kOptional, AtLeast(0),
                "shear_drive: only the phase higher than this above domain.y_min is pulled (keep "
                "it clear of the drop)",
                [](Case& c, int e) -> double& { return c.params.events[e].above; }));
  add(NumberKey("events[].rate", "1/s", N::kOptional, Positive(),
                "shear_drive: how fast the pulled fluid is brought to the profile (the time step "
                "is at most 0.5 / rate)",
                [](Case& c, int e) -> double& { return c.params.events[e].rate; }));
}

// The equation of state and the artificial stress.
void EosKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(WithDefault(
      NumberKey("eos.sound_speed", "m/s", N::kOptional, Positive(),
                "artificial sound speed c0; left out, v_max is the larger of the capillary speed "
                "sqrt(sigma / (rho_min L)) (L: smallest circle or ellipse radius, else the box "
                "width) and the events' peak speeds",
                [](Case& c, int) -> double& { return c.params.sound_speed; }),
      "10 v_max"));
  add(NumberKey("eos.background_pressure", "Pa", N::kOptional, AtLeast(0),
                "constant added to the Tait pressure; keeps the pressures positive where the "
                "case's own are smaller than the acoustic noise (the tank), so that the particles "
                "stay ordered; it also resists contact-line motion, so keep it small",
                [](Case& c, int) -> double& { return c.params.background_pressure; }));
  add(NumberKey("eos.transport_pressure", "Pa", N::kOptional, AtLeast(0),
                "p_t of a transport velocity (Adami, Hu & Adams 2013): the particles drift as a "
                "background pressure p_t would push them, which evens out their lattice, "
                "while the momentum equation keeps no background pressure; 0 (the default, the "
                "paper's) moves them with the fluid (README, Contact lines)",
                [](Case& c, int) -> double& { return c.params.transport_pressure; }));
  add(NumberKey("eos.artificial_stress", "", N::kOptional, Closed(0, 1),
                "eps of the artificial stress eps |P - P_b| / rho^2 against particle clumping "
                "(Monaghan 2000), for either sign of pressure as in the paper (P_b: "
                "eos.background_pressure)",
                [](Case& c, int) -> double& { return c.params.artificial_stress; }));
  add(BoolKey("eos.artificial_stress_gradient_free",
              "true weighs the artificial stress by f^4 - beta, beta the share of f^4 that "
              "answers a smooth pressure field on the lattice (0.293 at h = 1.5 dx), so that it "
              "resists clumping but carries none of the pressure gradient; false is the paper's "
              "f^4, which carries eps beta of it, so that a drop's Laplace jump reads low (README, "
              "Where the method differs)",
              [](Case& c) -> bool& { return c.params.artificial_stress_gradient_free; }));
}

// The body force and the drag.
void BodyForceKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  // The body force along the drop's wall is a slider, live: a class sees the drop hold, then
  // slide past the threshold (README, Body forces). +-40,000 m/s^2 is about four times the
  // paper's drop's 2D Furmidge threshold for a window of 30 degrees.
  for (int axis = 0; axis < 2; ++axis) {
    Key g = NumberKey(axis ? "gravity.y" : "gravity.x", "m/s^2", N::kOptional, {},
                      axis ? "body acceleration, y" : "body acceleration, x",
                      [axis](Case& c, int) -> double& { return c.params.gravity[axis]; });
    g.widget = Widget{"Body force along the wall", -4e4f, 4e4f, 1, "%.0f m/s^2"};
    // A force set by hand ends a ramp.
    g.live = [axis](Params& p, double v) {
      p.gravity[axis] = v;
      p.gravity_ramp_to = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    };
    g.shown = [axis](const Params& p) {
      return p.diagnostics == DiagnosticsKind::kDrop &&
             FrameOf(p, p.diagnostics_wall).along() == axis;
    };
    add(g);
  }
  for (int axis = 0; axis < 2; ++axis)
    add(WithDefault(
        NumberKey(axis ? "gravity.ramp_y" : "gravity.ramp_x", "m/s^2", N::kOptional, {},
                  std::string("the body force's ") + (axis ? "y" : "x") +
                      " the ramp goes to, linearly from gravity." + (axis ? "y" : "x") +
                      " between gravity.ramp_start and gravity.ramp_end, and holds after; a "
                      "slider moved ends the ramp",
                  [axis](Case& c, int) -> double& { return c.params.gravity_ramp_to[axis]; }),
        axis ? "gravity.y (no ramp)" : "gravity.x (no ramp)"));
  add(NumberKey("gravity.ramp_start", "s", N::kOptional, AtLeast(0), "when the ramp starts",
                [](Case& c, int) -> double& { return c.params.gravity_ramp_start; }));
  add(NumberKey("gravity.ramp_end", "s", N::kOptional, AtLeast(0),
                "when the ramp reaches its end value; equal to gravity.ramp_start, a step",
                [](Case& c, int) -> double& { return c.params.gravity_ramp_end; }));
  add(ChoiceKey<GravityForm>(
      "gravity.form", N::kOptional, {"auto", "buoyancy", "full"},
      "how the body force enters: \"buoyancy\" takes the surrounding phase's hydrostatic "
      "pressure out of the pressure (that phase feels no force, the others their buoyancy; "
      "needs a closed box), \"full\" puts g on every particle and its whole hydrostatic "
      "pressure in the equation of state (the paper), \"auto\" is buoyancy in a closed box, "
      "else full (README, Body forces)",
      [](Case& c, int) -> GravityForm& { return c.params.gravity_form; }));
  add(WithWidget(NumberKey("damping.rate", "1/s", N::kOptional, AtLeast(0),
                           "velocity drag -rate v that speeds up the approach to equilibrium; 0 "
                           "is off",
                           [](Case& c, int) -> double& { return c.params.damping_rate; }),
                 {"Damping", 0.0f, 2e4f, 1, "%.0f 1/s"},
                 // From now on, whatever damping.until was.
                 [](Params& p, double v) {
                   p.damping_rate = v;
                   p.damping_until = std::numeric_limits<double>::infinity();
                 }));
  add(WithDefault(NumberKey("damping.until", "s", N::kOptional, {}, "the drag acts while t < until",
                            [](Case& c, int) -> double& { return c.params.damping_until; }),
                  "time.end"));
}

// The lattice.
void ParticleKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(WithWidget(NumberKey("particles.dx", "m", N::kRequired, Positive(), "initial lattice spacing",
                           [](Case& c, int) -> double& { return c.params.dx; }),
                 {"Spacing", 2.0f, 20.0f, 1e6, "%.2f um"}));
  add(NumberKey("particles.h_over_dx", "", N::kOptional, Closed(1, 3), "smoothing length over dx",
                [](Case& c, int) -> double& { return c.params.h_over_dx; }));
  add(ChoiceKey<KernelKind>(
      "particles.kernel", N::kOptional, {"cubic_spline", "wendland_c2"},
      "the SPH kernel, of support 2h: \"cubic_spline\" (the paper's) or \"wendland_c2\", "
      "which does not let particles pair up (engine/kernel.h; README, Contact lines)",
      [](Case& c, int) -> KernelKind& { return c.params.kernel; }));
}

// What is measured.
void DiagnosticsKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(ChoiceKey<DiagnosticsKind>(
      "diagnostics.kind", N::kOptional, {"none", "meniscus", "drop", "free_drop"},
      "\"meniscus\" (tank: rise_left, rise_right, level_centre), \"drop\" (drop on the wall "
      "diagnostics.wall: contact_length, angle_left, angle_right, height, centroid_x, "
      "centroid_y, contact_left, contact_right, contact_speed, wall_fraction), "
      "\"free_drop\" (drop away from walls: pressure_jump, deformation, centroid_x, centroid_y, "
      "mean_speed) or \"none\"",
      [](Case& c, int) -> DiagnosticsKind& { return c.params.diagnostics; }));
  add(ChoiceKey<Side>(
      "diagnostics.wall", N::kOptional, {"left", "right", "bottom", "top"},
      "the wall a drop rests on: its diagnostics are measured along it, left and right as seen "
      "with the picture turned so that this wall is the floor",
      [](Case& c, int) -> Side& { return c.params.diagnostics_wall; }));
  add(WithDefault(NumberKey("diagnostics.level", "m", N::kOptional, {},
                            "initial interface height the meniscus columns are measured from",
                            [](Case& c, int) -> double& { return c.params.meniscus_level; }),
                  "required for a meniscus"));
  add(NumberKey("diagnostics.equilibrium_fraction", "", N::kOptional, Range{0, 1, true, false},
                "last part of the run averaged into summary.json's equilibrium",
                [](Case& c, int) -> double& { return c.run.equilibrium_fraction; }));
}

// What is written, and what a case may cost.
void OutputKeys(std::vector<Key>& k) {
  using N = Need;
  const auto add = [&](Key key) { k.push_back(std::move(key)); };
  add(BoolKey("output.vtk",
              "also write, at every row of series.csv, the particles as vtk/particles_NNNNNN.vtp "
              "and the collection particles.pvd in the output folder, for ParaView (README, "
              "Output files); droplab run --vtk does the same",
              [](Case& c) -> bool& { return c.vtk; }));

  {
    Key memory = Basic("limits.memory_gb", KeyType::kNumber, "GB",
                       "a case whose particles and neighbour lists are estimated to need more is "
                       "refused before anything is allocated (droplab check prints the estimate)",
                       N::kOptional, Positive());
    memory.default_text = "half the machine's memory";
    memory.get = [](const Case& c, int) { return KeyValue(c.memory_limit_bytes / 1e9); };
    memory.set = [](Case& c, int, const KeyValue& v) {
      c.memory_limit_bytes = std::get<double>(v) * 1e9;
    };
    add(memory);
  }
}

std::vector<Key> MakeKeys() {
  std::vector<Key> k;
  // Keys are read in this order, so it matters where one key's value depends on another's:
  // phases before the keys that name them, surface.contact_angle (every wall) before each
  // wall's own angle. The Parameters panel shows its sliders in this order too.
  DomainKeys(k);
  PhaseKeys(k);
  ContactAngleKeys(k);
  SurfaceKeys(k);
  WallKeys(k);
  FillKeys(k);
  TimeKeys(k);
  EventKeys(k);
  EosKeys(k);
  BodyForceKeys(k);
  ParticleKeys(k);
  DiagnosticsKeys(k);
  OutputKeys(k);
  return k;
}

}  // namespace

const std::vector<Key>& CaseKeys() {
  static const std::vector<Key> keys = MakeKeys();
  return keys;
}

}  // namespace droplab

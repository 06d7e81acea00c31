#pragma once
// What is fixed for a run (the case), as opposed to State, which evolves. Filled and validated by
// the case loader (app/); the engine only asserts what the loader guarantees. SI units throughout.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kernel.h"
#include "vec.h"

namespace droplab {

struct Phase {
  std::string name;
  double rest_density = 0;  // kg/m^3
  double viscosity = 0;     // dynamic, Pa s
};

enum Side { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };
inline constexpr std::array<const char*, 4> kSideNames = {"left", "right", "bottom", "top"};

struct WallSpec {
  bool present = false;
  int layers = 0;                 // rows of dummy particles, each dx thick
  double contact_angle_deg = 90;  // static angle through the main phase
  // The hysteresis window through the main phase (contact_hysteresis.h): a contact line on this
  // wall is pinned while its angle lies in [receding, advancing]. NaN: the static angle, so
  // that an unset end closes the window there.
  double advancing_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double receding_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double advancing() const {
    return advancing_angle_deg == advancing_angle_deg ? advancing_angle_deg : contact_angle_deg;
  }
  double receding() const {
    return receding_angle_deg == receding_angle_deg ? receding_angle_deg : contact_angle_deg;
  }
  bool HasWindow() const { return present && advancing() > receding(); }
};

enum class Shape { kRectangle, kCircle, kEllipse };

// A region of the initial lattice given to one phase; later regions override earlier ones.
struct FillRegion {
  Shape shape = Shape::kRectangle;
  int phase = 0;
  Vec2 min = Vec2::Zero(), max = Vec2::Zero();  // rectangle
  Vec2 centre = Vec2::Zero();                   // circle, ellipse
  Vec2 radii = Vec2::Zero();                    // circle: both equal
  bool Contains(const Vec2& p) const;
};

// The paper's shear flow (eq. 22): V_x = D y (l - y), y measured from the bottom of the domain,
// peak `peak_speed` at y = l / 2.
// kSetOnce (the paper's words, "then give the water particles a velocity"): at `time`, every
// particle of `phase` gets that velocity, once.
// kDrive: the same at `time`, and from then on the particles of `phase` higher than `above` are
// pulled towards it, dv_x/dt += rate (V_x(y) - v_x): the flow far from the drop is held by what
// drives it, as a channel's pressure gradient would, instead of decaying as the drop and the
// wall slow it.
enum class ShearKind { kSetOnce, kDrive };
struct ShearEvent {
  double time = 0;
  ShearKind kind = ShearKind::kSetOnce;
  int phase = 0;
  double peak_speed = 0;  // m/s
  double height = 0;      // l, m
  double above = 0;       // m from the bottom; kDrive only
  double rate = 1e5;      // 1/s; kDrive only
  double SpeedAt(double y) const {
    const double D = 4.0 * peak_speed / (height * height);
    return y > 0 && y < height ? D * y * (height - y) : 0.0;
  }
};

// How wall particles get their colour (wall_adhesion.h).
enum class WallColourRule { kAlongNormal, kAlongContactAngle };

// Which discretisation of the surface force (surface_tension.h): CSF, sigma kappa grad(cbar), or
// the divergence of the surface stress sigma (|grad cbar| I / 2 - grad cbar grad cbar / |grad
// cbar|).
enum class SurfaceForceKind { kCsf, kStress };

// How contact lines meet the wall: kAngle imposes the static angle (normals turned to it, the
// wall colour continuing the interface at it, a window pinning lines kinematically:
// wall_adhesion.h, contact_hysteresis.h), as the paper does; kForce moves them by the unbalanced
// Young force, line friction and a static friction within the window (contact_line_force.h),
// the default: it meets more of the checks of README, Contact lines.
enum class ContactModel { kAngle, kForce };

// How a body force enters (momentum.h): kFull puts g on every particle and its hydrostatic
// pressure in the equation of state, as the paper does; kBuoyancy takes the surrounding phase's
// hydrostatic pressure rho_ref g . x out of the pressure analytically, exact where fluid fills
// the box; kAuto is kBuoyancy in a closed box (every side a wall or periodic), else kFull.
enum class GravityForm { kAuto, kBuoyancy, kFull };

enum class DiagnosticsKind { kNone, kMeniscus, kDrop, kFreeDrop };

struct Params {
  Vec2 domain_min = Vec2::Zero(), domain_max = Vec2::Zero();  // the fluid box, walls outside it
  std::array<bool, 2> periodic = {false, false};
  std::array<WallSpec, 4> walls;
  // Whether a fluid particle whose centre crosses a wall's surface is put back on it, its
  // velocity into the wall taken off (wall_boundary.h, KeepOutOfWalls). On by default: the wall
  // particles' pressure alone lets a particle in tension beside a moving line into the wall
  // (README, Contact lines); false is the paper's.
  bool impermeable_walls = true;

  std::vector<Phase> phases;
  int main_phase = 0;  // colour 1; every other phase has colour 0
  double sigma = 0;    // interfacial tension, N/m
  WallColourRule wall_colour = WallColourRule::kAlongContactAngle;
  SurfaceForceKind surface_force = SurfaceForceKind::kCsf;
  ContactModel contact_model = ContactModel::kForce;
  // zeta, Pa s: the contact-line force model's friction -zeta U per unit length on a line
  // moving at U along the wall (contact_line_force.h).
  double line_friction = 0;
  // Whether the wall takes the part of the surface force that presses a contact line's sunk
  // particles (closer to it than the first layer's dx / 2) into it (contact_line_force.h).
  bool wall_support = false;
  // Contact-line fluid particles closer than this to the wall surface get the turned normal
  // (wall_adhesion.h); in units of dx. 1 turns the first fluid layer only; METHOD.md turns all
  // within 2h (3 at h = 1.5 dx).
  double turned_depth_dx = 1.0;
  // Whether the wall particles' turned normals take part in the curvature of the fluid near the
  // wall, as in METHOD.md section 3 step 4 (surface_tension.h says why the default leaves them
  // out).
  bool curvature_from_walls = false;

  double dx = 0;  // initial lattice spacing, m
  double h_over_dx = 1.5;
  KernelKind kernel = KernelKind::kCubicSpline;  // of support 2h (kernel.h)

  double sound_speed = 0;  // c0, m/s; the loader derives it when the case leaves it out
  // Pa, added to the Tait pressure. A constant does not change the pressure gradient of the
  // continuum, but it keeps the pressures positive, so that where the case's own pressures are
  // smaller than the acoustic noise the particles are pushed apart, not together (momentum.h).
  double background_pressure = 0;
  // p_t, Pa: the particles drift with a transport velocity that evens out their lattice as a
  // background pressure p_t would, without the pressure in the momentum equation
  // (transport_velocity.h); 0: they move with the fluid's velocity, as in the paper.
  double transport_pressure = 0;
  // eps of the artificial stress R_i = eps |P_i| / rho_i^2 (momentum.h); 0.2 is the paper's.
  double artificial_stress = 0.2;
  // Whether the artificial stress's weight f^4 loses the share that answers a smooth pressure
  // field (momentum.h); false is the paper's f^4.
  bool artificial_stress_gradient_free = true;
  Vec2 gravity = Vec2::Zero();
  GravityForm gravity_form = GravityForm::kAuto;
  // A ramp of the body force: from `gravity` at gravity_ramp_start to gravity_ramp_to at
  // gravity_ramp_end (s), linearly, held after; a component left NaN keeps gravity's. Both NaN:
  // no ramp. Equal times make it a step.
  Vec2 gravity_ramp_to = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  double gravity_ramp_start = 0, gravity_ramp_end = 0;
  double damping_rate = 0;  // 1/s; a drag -rate * v that speeds the approach to equilibrium
  double damping_until = std::numeric_limits<double>::infinity();  // s; acts while t < until

  double acoustic_cfl = 0.4;  // C in the acoustic step limit C h / (c0 + max|v|), time_step.h
  std::vector<FillRegion> fills;
  std::vector<ShearEvent> events;

  DiagnosticsKind diagnostics = DiagnosticsKind::kNone;
  Side diagnostics_wall = kBottom;  // the wall a drop's diagnostics are measured along
  double meniscus_level = 0;        // initial interface height for the meniscus diagnostics, m

  double h() const { return h_over_dx * dx; }
  // A side with no wall and not on a periodic axis: a free surface bounds the fluid there.
  bool SideOpen(int side) const {
    return !walls[side].present && !periodic[(side == kLeft || side == kRight) ? 0 : 1];
  }
  // Every side a wall or on a periodic axis: nothing bounds the fluid but walls.
  bool ClosedBox() const {
    for (int s = 0; s < 4; ++s)
      if (SideOpen(s)) return false;
    return true;
  }
  // The phase around the main one: the first that is not the main one (the main one if alone).
  int SurroundingPhase() const {
    for (size_t k = 0; k < phases.size(); ++k)
      if (static_cast<int>(k) != main_phase) return static_cast<int>(k);
    return main_phase;
  }
  bool BuoyancyForm() const {
    return gravity_form == GravityForm::kBuoyancy ||
           (gravity_form == GravityForm::kAuto && ClosedBox());
  }
  // rho_ref of the buoyancy form, the surrounding phase's density; 0 in the full form.
  double HydrostaticReferenceDensity() const {
    if (!BuoyancyForm() || phases.empty()) return 0;
    return phases[SurroundingPhase()].rest_density;
  }
  bool GravityRamps() const {
    return !std::isnan(gravity_ramp_to.x()) || !std::isnan(gravity_ramp_to.y());
  }
  // The body force at time t, the ramp's where there is one.
  Vec2 GravityAt(double t) const {
    if (!GravityRamps() || t < gravity_ramp_start) return gravity;
    Vec2 to = gravity;
    for (int a = 0; a < 2; ++a)
      if (!std::isnan(gravity_ramp_to[a])) to[a] = gravity_ramp_to[a];
    if (t >= gravity_ramp_end) return to;
    const double f = (t - gravity_ramp_start) / (gravity_ramp_end - gravity_ramp_start);
    return gravity + f * (to - gravity);
  }
  // The body force per unit mass on a particle of `phase` at time t: g(t) (1 - rho_ref / rho_0).
  Vec2 BodyAcceleration(int phase, double t) const {
    return GravityAt(t) * (1.0 - HydrostaticReferenceDensity() / phases[phase].rest_density);
  }
  // Whether contact lines are found on this wall and set the angles of its particles near
  // them: every wall under the contact-line force, the walls with a window under the angle
  // model.
  bool LinesOn(int side) const {
    return walls[side].present &&
           (contact_model == ContactModel::kForce || walls[side].HasWindow());
  }
  bool AnyWindow() const {
    for (const WallSpec& w : walls)
      if (w.HasWindow()) return true;
    return false;
  }
  // One Tait stiffness for all phases, the stiffest, so pressure is continuous at the interface.
  double TaitB() const;
  double MeanRestDensity() const;
  double MinRestDensity() const;
};

}  // namespace droplab

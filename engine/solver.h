#pragma once
// The solver: one case (Params, fixed) and its State (evolving), advanced by kick-drift-kick
// leap-frog. Step() is the only place that decides the order of the stages:
//   kick (v by dt/2) -> drift (x by dt) -> neighbours -> continuity (rho by dt, from the
//   half-step velocities) -> equation of state -> wall colour -> wall pressure and velocity
//   -> smoothed colour -> normals -> contact angle -> curvature -> surface force -> momentum
//   -> kick (v by dt/2) -> events -> checks.
// The evaluation's stages run as Solver::kEvaluation lists them (solver.cpp), each timed into
// Profile; the wall colour reads the smoothed colour of the evaluation before (why a fresh
// solver evaluates twice). A step that produces NaN, a fluid particle inside a wall or
// a density error over 10 % returns an error naming the time and step; the state is then the
// state of that failed step and should not be stepped again.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "contact_hysteresis.h"
#include "kernel.h"
#include "momentum.h"
#include "neighbours.h"
#include "params.h"
#include "state.h"
#include "time_step.h"
#include "wall_adhesion.h"

namespace droplab {

// The solver's stages in the order a step runs them, timed apart (Profile, droplab run --profile).
enum Stage {
  kStageNeighbours,  // candidates when stale, the pairs with kernel values and gradients
  kStageWalls,       // continuity, density, equation of state, wall colour and extrapolation
  kStageColour,      // smoothed colour cbar
  kStageNormals,     // CSPM normals
  kStageAdhesion,    // contact-angle turn of the normals
  kStageCurvature,   // CSPM curvature
  kStageForces,      // surface force and momentum
  kStageIntegrate,   // the kicks and the drift, events
  kStageCount
};
inline constexpr std::array<const char*, kStageCount> kStageNames = {
    "neighbours", "walls", "colour", "normals", "adhesion", "curvature", "forces", "integrate"};

struct Profile {
  std::array<double, kStageCount> seconds{};
  double Total() const;
};

inline constexpr double kMaxDensityError = 0.10;
// Two stop times closer than this fraction of a step are one time: an event due at an output
// time that rounding put a few ulps from it happens at that output, not a 1e-20 s step apart.
inline constexpr double kStopTolerance = 1e-3;

class Solver {
 public:
  explicit Solver(Params params);
  // Starts from `initial`. With `resume`, the state is one a solver left (a restart file with
  // accelerations and smoothed colour), and the run continues exactly as that solver would
  // have; without, forces are evaluated from it as from a fresh start.
  Solver(Params params, State initial, bool resume = false);

  // Advances one step, never past `stop` (a time the caller wants to land on exactly).
  // Returns an error message when the run blew up.
  std::optional<std::string> Step(double stop);

  const Params& params() const { return params_; }
  const State& state() const { return state_; }
  const CellGrid& grid() const { return neighbours_.grid(); }
  const NeighbourList& neighbours() const { return neighbours_; }
  const Kernel2D& kernel() const { return kernel_; }
  const Profile& profile() const { return profile_; }
  StepLimits limits() const { return limits_; }
  double last_dt() const { return last_dt_; }
  // The contact lines of the last evaluation: on every wall under the contact-line force, else
  // on walls with a hysteresis window (none without).
  const std::vector<ContactLine>& contact_lines() const { return contact_lines_; }
  // Main-phase particles within dx of Params::diagnostics_wall when this solver started (from
  // time 0 or a restart): what a drop's wall_fraction is measured against (diagnostics.h).
  int first_layer_main_at_start() const { return first_layer_main_at_start_; }

  // Takes `next` as the parameters from the next step on, recomputing what depends on the
  // fields that changed: the walls' angles and the points their colour is read at (a wall's
  // angle or window), the held contact lines (the last window gone), the flow of an event
  // already past (its peak speed: it imposes its profile again at once). `next` may differ from
  // params() only in what a running case may change, the keys of the parameter table with a live
  // setter (app/case/parameter_table.h, which also keeps the rules between them): the walls'
  // angles and windows, sigma, gravity and its ramp, damping and the events' peak speeds.
  void SetParams(const Params& next);

 private:
  void Evaluate(double dt);  // advances density by dt, then all forces: kEvaluation in order
  // One stage of the evaluation (Stage) and the member that runs it, given the step's dt.
  struct StageStep {
    Stage stage;
    void (Solver::*run)(double dt);
  };
  static const std::array<StageStep, 7> kEvaluation;
  void NeighboursStage(double dt);
  void WallsStage(double dt);
  void ColourStage(double dt);
  void NormalsStage(double dt);
  void AdhesionStage(double dt);
  void CurvatureStage(double dt);
  void ForcesStage(double dt);
  void ApplyDueEvents(double tolerance);
  std::optional<std::string> Check() const;

  Params params_;
  Kernel2D kernel_;
  double stress_offset_;  // beta of momentum.h, fixed by the kernel and dx: summed once
  NeighbourList neighbours_;
  State state_;
  PairList pairs_;
  WallReadings wall_readings_;
  std::vector<int> contact_scratch_, turned_scratch_;
  std::vector<ContactLine> contact_lines_;  // of the last evaluation (contact_lines())
  std::vector<Held> held_;                  // the particles pinned contact lines hold
  std::vector<MomentumSide> momentum_scratch_;
  std::vector<double> contact_r2_scratch_;
  std::vector<Mat2> stress_scratch_;
  // The transport velocity's push and the velocity the particles drifted with this step
  // (transport_velocity.h); empty while Params::transport_pressure is 0.
  std::vector<Vec2> transport_accel_, drift_;
  std::vector<bool> event_done_;
  Profile profile_;
  StepLimits limits_{};
  double last_dt_ = 0;
  int first_layer_main_at_start_ = 0;
};

}  // namespace droplab

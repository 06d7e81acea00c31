#include "snapshot.h"

#include "solver.h"

namespace droplab {

Snapshot TakeSnapshot(const Solver& solver) {
  const State& s = solver.state();
  const Params& p = solver.params();
  Snapshot snap;
  snap.time = s.time;
  snap.step = s.step;
  snap.n_fluid = s.n_fluid;
  snap.dx = p.dx;
  snap.h = p.h();
  snap.main_phase = p.main_phase;
  for (const Phase& ph : p.phases) {
    snap.phase_names.push_back(ph.name);
    snap.rest_density.push_back(ph.rest_density);
  }
  snap.domain_min = p.domain_min;
  snap.domain_max = p.domain_max;
  snap.pos = s.pos;
  snap.vel = s.vel;
  snap.normal = s.normal;
  snap.accel_surface = s.accel_surface;
  snap.pressure = s.pressure;
  snap.rho = s.rho;
  snap.cbar = s.cbar;
  snap.curvature = s.curvature;
  snap.phase = s.phase;
  snap.reliable = s.reliable;
  snap.wall.assign(s.size(), 0);
  for (int i = s.n_fluid; i < s.size(); ++i) {
    snap.wall[i] = 1;
    snap.vel[i] = Vec2::Zero();  // walls are still; State keeps their no-slip ghost velocity
  }
  return snap;
}

}  // namespace droplab

#include "state.h"

namespace droplab {

void State::Resize(int n, int n_fluid_particles) {
  n_fluid = n_fluid_particles;
  pos.assign(n, Vec2::Zero());
  vel.assign(n, Vec2::Zero());
  rho.assign(n, 0.0);
  pressure.assign(n, 0.0);
  mass.assign(n, 0.0);
  volume.assign(n, 0.0);
  phase.assign(n, -1);
  colour.assign(n, 0.0);
  cbar.assign(n, 0.0);
  normal.assign(n, Vec2::Zero());
  unit_normal.assign(n, Vec2::Zero());
  reliable.assign(n, 0);
  curvature.assign(n, 0.0);
  accel.assign(n, Vec2::Zero());
  accel_surface.assign(n, Vec2::Zero());
  drho.assign(n, 0.0);
  const int nw = n - n_fluid_particles;
  wall_normal.assign(nw, Vec2::Zero());
  wall_cos.assign(nw, 0.0);
  wall_sin.assign(nw, 1.0);
  wall_probe.assign(nw, Vec2::Zero());
  wall_side.assign(nw, -1);
}

}  // namespace droplab

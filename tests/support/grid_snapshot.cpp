#include "support/grid_snapshot.h"

namespace droplab::test {

Snapshot GridSnapshot(int nx, int ny, double spacing,
                      const std::function<int(const Vec2&)>& phase_of, bool wall_row) {
  Snapshot s;
  s.dx = 1.0;
  s.h = 1.5;
  s.domain_min = Vec2(0, 0);
  s.domain_max = Vec2(nx * spacing, ny * spacing);
  s.phase_names = {"water", "oil"};
  s.main_phase = 1;  // cbar is 1 in phase 1 (below)
  s.rest_density = {1000, 819};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p((i + 0.5) * spacing, (j + 0.5) * spacing);
      s.pos.push_back(p);
      s.phase.push_back(phase_of(p));
    }
  s.n_fluid = static_cast<int>(s.pos.size());
  if (wall_row)
    for (int i = 0; i < nx; ++i) {
      s.pos.emplace_back((i + 0.5) * spacing, -0.5);
      s.phase.push_back(-1);
    }
  const int n = static_cast<int>(s.pos.size());
  s.vel.assign(n, Vec2::Zero());
  s.normal.assign(n, Vec2::Zero());
  s.accel_surface.assign(n, Vec2::Zero());
  s.pressure.assign(n, 0);
  s.rho.assign(n, 1000);
  s.cbar.assign(n, 0);
  s.curvature.assign(n, 0);
  s.reliable.assign(n, 0);
  s.wall.assign(n, 0);
  for (int i = s.n_fluid; i < n; ++i) s.wall[i] = 1;
  for (int i = 0; i < s.n_fluid; ++i) s.cbar[i] = s.phase[i] == 1 ? 1.0 : 0.0;
  return s;
}

}  // namespace droplab::test

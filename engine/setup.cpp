#include "setup.h"

#include <cmath>
#include <numbers>

namespace droplab {
namespace {

struct Lattice {
  int nx, ny;
};

Lattice FluidLattice(const Params& p) {
  return {static_cast<int>(std::lround((p.domain_max.x() - p.domain_min.x()) / p.dx)),
          static_cast<int>(std::lround((p.domain_max.y() - p.domain_min.y()) / p.dx))};
}

}  // namespace

void AssignWallAngles(const Params& p, State& s) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  for (int k = 0; k < s.n_wall(); ++k) {
    double deg;
    if (s.wall_side[k] >= 0) {
      deg = p.walls[s.wall_side[k]].contact_angle_deg;
    } else {
      // A corner particle sits between two walls: it takes the mean of their angles.
      const Vec2& x = s.pos[s.n_fluid + k];
      const int sx = x.x() < p.domain_min.x() ? kLeft : kRight;
      const int sy = x.y() < p.domain_min.y() ? kBottom : kTop;
      deg = 0.5 * (p.walls[sx].contact_angle_deg + p.walls[sy].contact_angle_deg);
    }
    s.wall_cos[k] = std::cos(deg * kDegToRad);
    s.wall_sin[k] = std::sin(deg * kDegToRad);
  }
}

State BuildInitialState(const Params& p) {
  const Lattice lat = FluidLattice(p);
  const double dx = p.dx;
  std::vector<Vec2> fluid_pos;
  std::vector<int> fluid_phase;
  for (int j = 0; j < lat.ny; ++j) {
    for (int i = 0; i < lat.nx; ++i) {
      const Vec2 x = p.domain_min + Vec2((i + 0.5) * dx, (j + 0.5) * dx);
      int phase = -1;
      for (const FillRegion& r : p.fills)
        if (r.Contains(x)) phase = r.phase;
      if (phase < 0) continue;
      fluid_pos.push_back(x);
      fluid_phase.push_back(phase);
    }
  }

  // Walls: every lattice point of the box grown by each present wall's layers that lies outside
  // the fluid box. A point outside on both axes is a corner particle.
  const int l_left = p.walls[kLeft].present ? p.walls[kLeft].layers : 0;
  const int l_right = p.walls[kRight].present ? p.walls[kRight].layers : 0;
  const int l_bottom = p.walls[kBottom].present ? p.walls[kBottom].layers : 0;
  const int l_top = p.walls[kTop].present ? p.walls[kTop].layers : 0;
  struct WallParticle {
    Vec2 pos, normal, probe;
    int side;
  };
  std::vector<WallParticle> walls;
  for (int j = -l_bottom; j < lat.ny + l_top; ++j) {
    for (int i = -l_left; i < lat.nx + l_right; ++i) {
      const int out_x = i < 0 ? -1 : (i >= lat.nx ? 1 : 0);
      const int out_y = j < 0 ? -1 : (j >= lat.ny ? 1 : 0);
      if (out_x == 0 && out_y == 0) continue;
      WallParticle w;
      w.pos = p.domain_min + Vec2((i + 0.5) * dx, (j + 0.5) * dx);
      const int ci = i < 0 ? 0 : (i >= lat.nx ? lat.nx - 1 : i);
      const int cj = j < 0 ? 0 : (j >= lat.ny ? lat.ny - 1 : j);
      w.probe = p.domain_min + Vec2((ci + 0.5) * dx, (cj + 0.5) * dx);
      if (out_x != 0 && out_y != 0) {
        w.side = -1;
        w.normal = (w.pos - w.probe).normalized();
      } else if (out_x != 0) {
        w.side = out_x < 0 ? kLeft : kRight;
        w.normal = Vec2(out_x, 0);
      } else {
        w.side = out_y < 0 ? kBottom : kTop;
        w.normal = Vec2(0, out_y);
      }
      walls.push_back(w);
    }
  }

  State s;
  const int nf = static_cast<int>(fluid_pos.size());
  s.Resize(nf + static_cast<int>(walls.size()), nf);
  const int main = p.main_phase;
  for (int i = 0; i < nf; ++i) {
    const Phase& ph = p.phases[fluid_phase[i]];
    s.pos[i] = fluid_pos[i];
    s.phase[i] = fluid_phase[i];
    s.rho[i] = ph.rest_density;
    s.mass[i] = ph.rest_density * dx * dx;
    s.volume[i] = dx * dx;
    s.colour[i] = fluid_phase[i] == main ? 1.0 : 0.0;
  }
  for (int k = 0; k < static_cast<int>(walls.size()); ++k) {
    const int i = nf + k;
    s.pos[i] = walls[k].pos;
    s.rho[i] = 1.0;
    s.volume[i] = dx * dx;
    s.wall_normal[k] = walls[k].normal;
    s.wall_probe[k] = walls[k].probe;
    s.wall_side[k] = walls[k].side;
  }
  AssignWallAngles(p, s);
  return s;
}

void ApplyShearEvent(const Params& p, const ShearEvent& e, State& s) {
  for (int i = 0; i < s.n_fluid; ++i) {
    if (s.phase[i] != e.phase) continue;
    s.vel[i] = Vec2(e.SpeedAt(s.pos[i].y() - p.domain_min.y()), 0.0);
  }
}

void ApplyShearDrive(const Params& p, const ShearEvent& e, State& s) {
#pragma omp parallel for schedule(static)
  for (int i = 0; i < s.n_fluid; ++i) {
    const double y = s.pos[i].y() - p.domain_min.y();
    if (s.phase[i] != e.phase || y <= e.above) continue;
    s.accel[i].x() += e.rate * (e.SpeedAt(y) - s.vel[i].x());
  }
}

}  // namespace droplab

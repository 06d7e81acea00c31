#include "contact_hysteresis.h"

#include <algorithm>
#include <array>

#include "wall_frame.h"

namespace droplab {

std::vector<ContactLine> ApplyHysteresis(const Params& p, const std::vector<int>& contact, State& s,
                                         std::vector<Held>& held) {
  held.clear();
  const int nf = s.n_fluid;
  std::array<bool, 4> windows{};
  for (int side = 0; side < 4; ++side) windows[side] = p.LinesOn(side);
  std::vector<ContactLine> lines = FindContactLinesOn(p, contact, s, windows);
  for (ContactLine& line : lines) {
    const WallSpec& w = p.walls[line.side];
    line.imposed_deg = std::clamp(line.measured_deg, w.receding(), w.advancing());
    line.pinned = line.imposed_deg == line.measured_deg;
  }
  // A pinned line holds the fluid of the first two layers across its particles' extent (and a
  // spacing either side): a hold on the first alone lets particles of the second layer take
  // their places, and the line creeps.
  for (int i = 0; i < nf; ++i) {
    for (const ContactLine& line : lines) {
      if (!line.pinned) continue;
      const WallFrame f = FrameOf(p, line.side);
      const double along = s.pos[i][f.along()];
      if (f.Distance(s.pos[i]) < 2 * p.dx && along > line.lo - p.dx && along < line.hi + p.dx) {
        held.push_back({i, line.side});
        break;
      }
    }
  }

  // The wall particles take their wall's static angle, or the angle of a line within 3h.
  SetWallAnglesNearLines(p, lines, windows, s);
  return lines;
}

void HoldAlongWalls(const std::vector<Held>& held, State& s) {
  for (const auto& [i, side] : held) {
    const int across = AcrossAxis(side);
    Vec2 nw = Vec2::Zero();
    nw[across] = 1;
    s.vel[i] = s.vel[i].dot(nw) * nw;
    s.accel[i] = s.accel[i].dot(nw) * nw;
  }
}

}  // namespace droplab

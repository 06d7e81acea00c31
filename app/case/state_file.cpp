#include "app/case/state_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/case/case_file.h"
#include "app/case/outputs.h"
#include "engine/setup.h"

namespace droplab {
namespace {
// Version 1 (before the curvature and the wall angles were stored) is still read.
constexpr const char* kHeader = "x,y,vx,vy,rho,phase,ax,ay,cbar,curvature";
constexpr const char* kHeaderVersion1 = "x,y,vx,vy,rho,phase,ax,ay,cbar";
}  // namespace

void WriteStateFile(const std::string& path, const Params& p, const State& s) {
  std::string text = "# DropLab state, version 2\n";
  char buf[320];
  std::snprintf(buf, sizeof buf, "# time %.17g\n# step %lld\n", s.time,
                static_cast<long long>(s.step));
  text += buf;
  // The wall particles whose angle is not their wall's static one: those a contact line set.
  State fresh;
  fresh.n_fluid = s.n_fluid;
  fresh.pos = s.pos;
  fresh.wall_side = s.wall_side;
  fresh.wall_cos.resize(s.n_wall());
  fresh.wall_sin.resize(s.n_wall());
  AssignWallAngles(p, fresh);
  for (int k = 0; k < s.n_wall(); ++k) {
    if (s.wall_cos[k] == fresh.wall_cos[k] && s.wall_sin[k] == fresh.wall_sin[k]) continue;
    std::snprintf(buf, sizeof buf, "# wall_angle %d %.17g %.17g\n", k, s.wall_cos[k],
                  s.wall_sin[k]);
    text += buf;
  }
  text += std::string(kHeader) + "\n";
  for (int i = 0; i < s.n_fluid; ++i) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g,%.17g,%.17g,%.17g\n",
                  s.pos[i].x(), s.pos[i].y(), s.vel[i].x(), s.vel[i].y(), s.rho[i],
                  p.phases[s.phase[i]].name.c_str(), s.accel[i].x(), s.accel[i].y(), s.cbar[i],
                  s.curvature[i]);
    text += buf;
  }
  WriteFileAtomically(path, text);
}

namespace {

// The whole field as a finite number, or false ("1.5e-3x", "nan" and "inf" are not).
bool FiniteNumber(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(v);
}

}  // namespace

State ReadStateFile(const std::string& path, const Params& p) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the state file");
  return ReadState(in, path, p);
}

namespace {

struct Row {
  Vec2 x, v, a;
  double rho, cbar, curvature;
  int phase;
};
struct WallAngle {
  long long k;
  double cos, sin;
  std::string where;
};
// What the lines before the header and the comments say.
struct Header {
  double time = 0;
  long long step = 0;
  std::vector<WallAngle> wall_angles;
};

// A "# ..." line: the time, the step, or a wall particle's angle; others are comments.
void ReadCommentLine(const std::string& line, const std::string& where, Header& header) {
  std::istringstream h(line.substr(1));
  std::string key;
  h >> key;
  if (key == "time" && !(h >> header.time && std::isfinite(header.time) && header.time >= 0))
    throw InputError(where + "expected '# time SECONDS', a time >= 0");
  if (key == "step" && !(h >> header.step && header.step >= 0))
    throw InputError(where + "expected '# step N', N >= 0");
  if (key == "wall_angle") {
    WallAngle a{-1, 0, 0, where};
    std::string extra;
    if (!(h >> a.k >> a.cos >> a.sin) || (h >> extra) || a.k < 0 ||
        !(std::abs(a.cos) <= 1 && std::abs(a.sin) <= 1))
      throw InputError(where +
                       "expected '# wall_angle K COS SIN', K a wall particle's index >= 0 "
                       "and COS, SIN in [-1, 1]");
    header.wall_angles.push_back(a);
  }
}

// One particle's line of `columns` values (9 in version 1, without the curvature).
Row ReadRow(const std::string& line, const std::string& where, int columns, const Params& p) {
  std::istringstream r(line);
  std::string f[11];
  int k = 0;
  while (k < 11 && std::getline(r, f[k], ',')) ++k;
  if (k != columns)
    throw InputError(where + "expected " + std::to_string(columns) + " comma-separated values");
  double v[10] = {};
  for (int c = 0; c < columns; ++c)
    if (c != 5 && !FiniteNumber(f[c], v[c]))
      throw InputError(where + "expected a finite number in column " + std::to_string(c + 1) +
                       ", got '" + f[c] + "'");
  Row row;
  row.x = Vec2(v[0], v[1]);
  row.v = Vec2(v[2], v[3]);
  row.rho = v[4];
  row.a = Vec2(v[6], v[7]);
  row.cbar = v[8];
  row.curvature = v[9];
  row.phase = -1;
  for (size_t q = 0; q < p.phases.size(); ++q)
    if (p.phases[q].name == f[5]) row.phase = static_cast<int>(q);
  if (row.phase < 0) throw InputError(where + "no phase named \"" + f[5] + "\" in the case");
  if (!(row.rho > 0)) throw InputError(where + "density must be positive");
  // A particle inside a wall would stop the run at its first step.
  const double half = 0.5 * p.dx;
  const auto& w = p.walls;
  if ((w[kLeft].present && row.x.x() < p.domain_min.x() - half) ||
      (w[kRight].present && row.x.x() > p.domain_max.x() + half) ||
      (w[kBottom].present && row.x.y() < p.domain_min.y() - half) ||
      (w[kTop].present && row.x.y() > p.domain_max.y() + half))
    throw InputError(where + "the particle lies inside a wall of the case");
  return row;
}

// The fluid of the file and the case's own walls, with the angles the file stored for them.
State Assemble(const std::vector<Row>& rows, const Header& header, const Params& p) {
  const State walls = BuildInitialState(p);
  State s;
  const int nf = static_cast<int>(rows.size());
  s.Resize(nf + walls.n_wall(), nf);
  s.time = header.time;
  s.step = header.step;
  for (int i = 0; i < nf; ++i) {
    const Phase& ph = p.phases[rows[i].phase];
    s.pos[i] = rows[i].x;
    s.vel[i] = rows[i].v;
    s.rho[i] = rows[i].rho;
    s.phase[i] = rows[i].phase;
    s.mass[i] = ph.rest_density * p.dx * p.dx;
    s.volume[i] = s.mass[i] / s.rho[i];
    s.colour[i] = rows[i].phase == p.main_phase ? 1.0 : 0.0;
    s.accel[i] = rows[i].a;
    s.cbar[i] = rows[i].cbar;
    s.curvature[i] = rows[i].curvature;
  }
  for (int k = 0; k < walls.n_wall(); ++k) {
    const int i = nf + k, w = walls.n_fluid + k;
    s.pos[i] = walls.pos[w];
    s.rho[i] = walls.rho[w];
    s.volume[i] = walls.volume[w];
  }
  s.wall_normal = walls.wall_normal;
  s.wall_cos = walls.wall_cos;
  s.wall_sin = walls.wall_sin;
  s.wall_probe = walls.wall_probe;
  s.wall_side = walls.wall_side;
  // Only on the walls whose contact lines this case measures (Params::LinesOn): there the
  // lines set the angles afresh at every step, and the stored ones are what the first step's
  // wall colour reads. Elsewhere the wall keeps the case's static angle (a restart into a case
  // without lines).
  for (const WallAngle& a : header.wall_angles) {
    if (a.k >= walls.n_wall())
      throw InputError(a.where + "no wall particle " + std::to_string(a.k) +
                       " in the case (it has " + std::to_string(walls.n_wall()) + ")");
    if (s.wall_side[a.k] < 0 || !p.LinesOn(s.wall_side[a.k])) continue;
    s.wall_cos[a.k] = a.cos;
    s.wall_sin[a.k] = a.sin;
  }
  return s;
}

}  // namespace

State ReadState(std::istream& in, const std::string& path, const Params& p) {
  std::vector<Row> rows;
  Header header;
  bool have_header = false;
  int columns = 10;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (line.empty()) continue;
    if (line[0] == '#') {
      ReadCommentLine(line, where, header);
    } else if (!have_header) {
      if (line == kHeaderVersion1)
        columns = 9;
      else if (line != kHeader)
        throw InputError(where + "expected the header " + kHeader);
      have_header = true;
    } else {
      rows.push_back(ReadRow(line, where, columns, p));
    }
  }
  if (!have_header || rows.empty()) throw InputError(path + ": no particles in the state file");
  return Assemble(rows, header, p);
}

}  // namespace droplab

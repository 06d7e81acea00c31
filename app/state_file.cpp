#include "state_file.h"

#include <fstream>
#include <sstream>

#include "case_file.h"
#include "engine/setup.h"
#include "outputs.h"

namespace droplab {
namespace {
constexpr const char* kHeader = "x,y,vx,vy,rho,phase,ax,ay,cbar";
}  // namespace

void WriteStateFile(const std::string& path, const Params& p, const State& s) {
  std::string text = "# DropLab state, version 1\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "# time %.17g\n# step %lld\n%s\n", s.time,
                static_cast<long long>(s.step), kHeader);
  text += buf;
  for (int i = 0; i < s.n_fluid; ++i) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g,%.17g,%.17g\n",
                  s.pos[i].x(), s.pos[i].y(), s.vel[i].x(), s.vel[i].y(), s.rho[i],
                  p.phases[s.phase[i]].name.c_str(), s.accel[i].x(), s.accel[i].y(), s.cbar[i]);
    text += buf;
  }
  WriteFileAtomically(path, text);
}

State ReadStateFile(const std::string& path, const Params& p) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open the state file");
  struct Row {
    Vec2 x, v, a;
    double rho, cbar;
    int phase;
  };
  std::vector<Row> rows;
  double time = 0;
  long long step = 0;
  bool have_header = false;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::istringstream h(line.substr(1));
      std::string key;
      h >> key;
      if (key == "time" && !(h >> time)) throw CaseError(where + "expected '# time SECONDS'");
      if (key == "step" && !(h >> step)) throw CaseError(where + "expected '# step N'");
      continue;
    }
    if (!have_header) {
      if (line != kHeader) throw CaseError(where + "expected the header " + kHeader);
      have_header = true;
      continue;
    }
    std::istringstream r(line);
    std::string f[10];
    int k = 0;
    while (k < 10 && std::getline(r, f[k], ',')) ++k;
    if (k != 9) throw CaseError(where + "expected 9 comma-separated values");
    Row row;
    try {
      row.x = Vec2(std::stod(f[0]), std::stod(f[1]));
      row.v = Vec2(std::stod(f[2]), std::stod(f[3]));
      row.rho = std::stod(f[4]);
      row.a = Vec2(std::stod(f[6]), std::stod(f[7]));
      row.cbar = std::stod(f[8]);
    } catch (const std::exception&) {
      throw CaseError(where + "expected numbers in every column but phase");
    }
    row.phase = -1;
    for (size_t q = 0; q < p.phases.size(); ++q)
      if (p.phases[q].name == f[5]) row.phase = static_cast<int>(q);
    if (row.phase < 0) throw CaseError(where + "no phase named \"" + f[5] + "\" in the case");
    if (!(row.rho > 0)) throw CaseError(where + "density must be positive");
    rows.push_back(row);
  }
  if (!have_header || rows.empty()) throw CaseError(path + ": no particles in the state file");

  const State walls = BuildInitialState(p);
  State s;
  const int nf = static_cast<int>(rows.size());
  s.Resize(nf + walls.n_wall(), nf);
  s.time = time;
  s.step = step;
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
  return s;
}

}  // namespace droplab

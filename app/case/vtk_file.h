#pragma once
// VTK output for ParaView (README, "Output files"): at every output row of a run, one VTK XML
// PolyData file of the particles, vtk/particles_NNNNNN.vtp, and the collection particles.pvd
// that gives each file its simulated time, so that ParaView plays the run as a time series.
// The XML is written here rather than through Debian's VTK library: the format is a short,
// documented text header over raw arrays, and linking libvtk9 (over a hundred libraries) into
// the case library for it would weigh more than the writer. The tests read the files back with
// VTK's own reader (tests/case/vtk_read_back.py).
#include <string>
#include <utility>
#include <vector>

#include "engine/params.h"
#include "engine/state.h"

namespace droplab {

// One point per particle, fluid then wall, with point arrays phase (int32, -1 for walls),
// velocity and normal (3 components, z = 0), pressure, density (NaN for walls), colour
// (smoothed), curvature and wall (uint8, 0/1); binary appended data, uint64 headers. Written to a
// temporary name and renamed. Throws std::runtime_error naming the file on failure.
void WriteVtp(const std::string& path, const State& s);

// particles.pvd in `dir`, with a vtk/ folder for the files; Add writes the next file and
// rewrites the collection (atomically), so a stopped run leaves a collection of whole files.
class VtkSeries {
 public:
  explicit VtkSeries(std::string dir);  // creates dir/vtk; throws naming it on failure
  void Add(const State& s);
  const std::string& collection_path() const { return pvd_; }

 private:
  std::string dir_, pvd_;
  std::vector<std::pair<double, std::string>> files_;  // time, path relative to dir
};

}  // namespace droplab

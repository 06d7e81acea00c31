#include "app/case/vtk_file.h"

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "app/case/outputs.h"

namespace droplab {
namespace {

// The appended block: each array as a uint64 byte count and its bytes, in the order the XML
// header lists them with their offsets.
class Appended {
 public:
  template <typename T>
  void Array(std::ostringstream& xml, const char* vtk_type, const char* name, int components,
             const std::vector<T>& values) {
    xml << "        <DataArray type=\"" << vtk_type << "\"";
    if (name) xml << " Name=\"" << name << "\"";
    if (components > 1) xml << " NumberOfComponents=\"" << components << "\"";
    xml << " format=\"appended\" offset=\"" << data_.size() << "\"/>\n";
    const std::uint64_t bytes = values.size() * sizeof(T);
    Put(&bytes, sizeof bytes);
    Put(values.data(), bytes);
  }
  const std::string& data() const { return data_; }

 private:
  void Put(const void* p, size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

std::vector<double> Xyz(const std::vector<Vec2>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec2& x : v) out.insert(out.end(), {x.x(), x.y(), 0.0});
  return out;
}

}  // namespace

void WriteVtp(const std::string& path, const State& s) {
  const int n = s.size();
  std::vector<std::int32_t> phase(s.phase.begin(), s.phase.end());
  std::vector<std::uint8_t> wall(n, 0);
  for (int i = s.n_fluid; i < n; ++i) wall[i] = 1;
  // A wall particle has no density of its own: its rho is the factor of wall_boundary.h, by
  // which each fluid particle sees it at that particle's rest density. NaN, which ParaView
  // leaves out of colour ranges.
  std::vector<double> density(s.rho.begin(), s.rho.end());
  for (int i = s.n_fluid; i < n; ++i) density[i] = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (int i = 0; i < n; ++i) {
    connectivity[i] = i;
    offsets[i] = i + 1;
  }

  std::ostringstream xml;
  Appended data;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <PointData Scalars=\"phase\" Vectors=\"velocity\" Normals=\"normal\">\n";
  data.Array(xml, "Int32", "phase", 1, phase);
  data.Array(xml, "Float64", "velocity", 3, Xyz(s.vel));
  data.Array(xml, "Float64", "normal", 3, Xyz(s.normal));
  data.Array(xml, "Float64", "pressure", 1, s.pressure);
  data.Array(xml, "Float64", "density", 1, density);
  data.Array(xml, "Float64", "colour", 1, s.cbar);
  data.Array(xml, "Float64", "curvature", 1, s.curvature);
  data.Array(xml, "UInt8", "wall", 1, wall);
  xml << "      </PointData>\n      <Points>\n";
  data.Array(xml, "Float64", nullptr, 3, Xyz(s.pos));
  xml << "      </Points>\n      <Verts>\n";
  data.Array(xml, "Int64", "connectivity", 1, connectivity);
  data.Array(xml, "Int64", "offsets", 1, offsets);
  xml << "      </Verts>\n    </Piece>\n  </PolyData>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  std::string text = xml.str();
  text += data.data();
  text += "\n  </AppendedData>\n</VTKFile>\n";
  WriteFileAtomically(path, text);
}

VtkSeries::VtkSeries(std::string dir) : dir_(std::move(dir)), pvd_(dir_ + "/particles.pvd") {
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/vtk", ec);
  if (ec) throw std::runtime_error(dir_ + "/vtk: cannot create the folder: " + ec.message());
}

void VtkSeries::Add(const State& s) {
  char name[64];
  std::snprintf(name, sizeof name, "vtk/particles_%06zu.vtp", files_.size());
  WriteVtp(dir_ + "/" + name, s);
  files_.emplace_back(s.time, name);
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  char t[32];
  for (const auto& [time, file] : files_) {
    std::snprintf(t, sizeof t, "%.9g", time);  // as series.csv
    pvd << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  WriteFileAtomically(pvd_, pvd.str());
}

}  // namespace droplab

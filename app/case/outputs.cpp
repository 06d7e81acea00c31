#include "app/case/outputs.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace droplab {
namespace {

std::string Json(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string JsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

std::string JsonObject(const Diagnostics& d, const char* indent) {
  std::string o = "{";
  for (size_t k = 0; k < d.names.size(); ++k)
    o += std::string(k ? "," : "") + "\n" + indent + "  " + JsonString(d.names[k]) + ": " +
         Json(d.values[k]);
  return o + (d.names.empty() ? "}" : std::string("\n") + indent + "}");
}

}  // namespace

double Measured(const RunSummary& s, const std::string& q) {
  for (size_t k = 0; k < s.over_run.names.size(); ++k)
    if (s.over_run.names[k] == q) return s.over_run.values[k];
  return s.equilibrium.mean.Get(q);
}

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& names)
    : file_(std::fopen(path.c_str(), "w")) {
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  std::fprintf(file_, "t");
  for (const std::string& n : names) std::fprintf(file_, ",%s", n.c_str());
  std::fprintf(file_, "\n");
  std::fflush(file_);
}

SeriesWriter::~SeriesWriter() { std::fclose(file_); }

void SeriesWriter::Write(double t, const Diagnostics& d) {
  std::fprintf(file_, "%.9g", t);
  for (double v : d.values) std::fprintf(file_, ",%.9g", v);
  std::fprintf(file_, "\n");
  std::fflush(file_);
}

Series::Window Series::MeanFrom(double from) const {
  Window w;
  if (rows.empty()) return w;
  Diagnostics& mean = w.mean;
  mean.names = rows.front().names;
  mean.values.assign(mean.names.size(), 0.0);
  std::vector<int> count(mean.names.size(), 0);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (t[r] < from) continue;
    ++w.rows;
    for (size_t k = 0; k < mean.names.size(); ++k) {
      if (!std::isfinite(rows[r].values[k])) continue;
      mean.values[k] += rows[r].values[k];
      ++count[k];
    }
  }
  for (size_t k = 0; k < mean.names.size(); ++k) {
    mean.values[k] = count[k] ? mean.values[k] / count[k] : NAN;
    if (count[k] < w.rows) {
      w.undefined.names.push_back(mean.names[k]);
      w.undefined.values.push_back(w.rows - count[k]);
    }
  }
  return w;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp + ": cannot create: " + std::strerror(errno));
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename from " + tmp + ": " + ec.message());
}

void WriteSummary(const std::string& path, const RunSummary& s) {
  std::ostringstream o;
  o << "{\n  \"case\": " << JsonString(s.case_name)
    << ",\n  \"case_file\": " << JsonString(s.case_path)
    << ",\n  \"status\": " << JsonString(RunStatusName(s.status))
    << ",\n  \"message\": " << JsonString(s.message) << ",\n  \"particles\": {";
  for (size_t k = 0; k < s.particles.size(); ++k)
    o << (k ? ", " : "") << JsonString(s.particles[k].first) << ": " << s.particles[k].second;
  o << "},\n  \"dx\": " << Json(s.dx) << ",\n  \"sound_speed\": " << Json(s.sound_speed)
    << ",\n  \"steps\": " << s.steps << ",\n  \"simulated_time\": " << Json(s.simulated_time)
    << ",\n  \"wall_time\": " << Json(s.wall_time)
    << ",\n  \"particle_steps_per_second\": " << Json(s.particle_steps_per_second)
    << ",\n  \"threads\": " << s.threads << ",\n  \"simd\": " << JsonString(s.simd)
    << ",\n  \"final\": " << JsonObject(s.final_values, "  ")
    << ",\n  \"equilibrium_window\": {\"from\": " << Json(s.equilibrium_from)
    << ", \"to\": " << Json(s.equilibrium_to) << ", \"rows\": " << s.equilibrium.rows
    << ", \"meaning\": "
    << JsonString("mean of the series.csv rows with from <= t <= to where the value is defined")
    << "}"
    << ",\n  \"equilibrium\": " << JsonObject(s.equilibrium.mean, "  ")
    << ",\n  \"equilibrium_undefined_rows\": " << JsonObject(s.equilibrium.undefined, "  ")
    << ",\n  \"over_run\": " << JsonObject(s.over_run, "  ")
    << ",\n  \"detached_at\": " << Json(s.detached_at)
    << ",\n  \"reference\": " << JsonObject(s.reference, "  ");
  if (!s.profile.empty()) {
    o << ",\n  \"profile_seconds\": {";
    for (size_t k = 0; k < s.profile.size(); ++k)
      o << (k ? "," : "") << "\n    " << JsonString(s.profile[k].first) << ": "
        << Json(s.profile[k].second);
    o << "\n  }";
  }
  o << "\n}\n";
  WriteFileAtomically(path, o.str());
}

}  // namespace droplab

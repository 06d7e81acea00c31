#include "app/cli/compare_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "video/image_compare.h"
#include "video/png_writer.h"

namespace droplab {
namespace {

namespace fs = std::filesystem;

struct Tolerance {
  int max_channel = 0;      // a pixel differs when a channel differs by more than this
  double max_fraction = 0;  // the frames match while at most this fraction of pixels differs
};

enum Outcome { kMatch = 0, kDiffer = 1, kUnusable = 2 };

std::string Psnr(double db) {
  if (std::isinf(db)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f dB", db);
  return buf;
}

// Compares two PNG files; `report` gets the lines to print; a diff is written when they differ
// beyond the tolerance and `diff` is not empty.
Outcome CompareFiles(const std::string& expected, const std::string& actual,
                     const std::string& diff, const Tolerance& tol, std::string& report) {
  Image a, b;
  std::string error;
  if (!ReadPng(expected, a, &error) || !ReadPng(actual, b, &error)) {
    report = error;
    return kUnusable;
  }
  if (a.width != b.width || a.height != b.height) {
    report = "sizes differ: " + expected + " is " + std::to_string(a.width) + "x" +
             std::to_string(a.height) + ", " + actual + " is " + std::to_string(b.width) + "x" +
             std::to_string(b.height);
    return kUnusable;
  }
  const Comparison c = CompareImages(a, b, tol.max_channel);
  const bool ok = c.fraction <= tol.max_fraction;
  char line[512];
  std::snprintf(line, sizeof line,
                "size %dx%d, largest channel difference %d, pixels differing by more than %d: %lld "
                "(%.4g %% of %lld), PSNR %s: %s",
                a.width, a.height, c.max_channel, tol.max_channel, c.differing, 100 * c.fraction,
                c.pixels, Psnr(c.psnr).c_str(),
                ok ? "within tolerance" : "DIFFERS beyond tolerance");
  report = line;
  if (!ok && !diff.empty()) {
    const Image d = DiffImage(a, b, tol.max_channel);
    std::error_code ec;
    if (fs::path(diff).has_parent_path()) fs::create_directories(fs::path(diff).parent_path(), ec);
    if (!WritePng(diff, d.width, d.height, d.rgba)) {
      report += "\ncannot write the diff " + diff;
      return kUnusable;
    }
    report += "\ndiff: " + diff;
  }
  return ok ? kMatch : kDiffer;
}

std::set<std::string> PngNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png")
      names.insert(e.path().filename().string());
  return names;
}

// Two folders of frames, name by name.
int CompareDirs(const fs::path& a, const fs::path& b, fs::path diff_dir, const Tolerance& tol) {
  if (diff_dir.empty()) diff_dir = b.string() + "_diff";
  const std::set<std::string> in_a = PngNames(a), in_b = PngNames(b);
  std::ostringstream summary;
  int worst = kMatch, differing = 0, missing = 0, extra = 0;
  for (const std::string& n : in_a) {
    if (!in_b.count(n)) {
      summary << n << ": missing from " << b.string() << "\n";
      ++missing;
      continue;
    }
    std::string report;
    const Outcome o =
        CompareFiles((a / n).string(), (b / n).string(), (diff_dir / n).string(), tol, report);
    // Within folders a frame that cannot be compared (a new size, a broken file) is a difference.
    if (o != kMatch) ++differing;
    worst = std::max(worst, o == kMatch ? kMatch : static_cast<int>(kDiffer));
    std::istringstream lines(report);
    for (std::string l; std::getline(lines, l);) summary << n << ": " << l << "\n";
  }
  for (const std::string& n : in_b)
    if (!in_a.count(n)) {
      summary << n << ": extra in " << b.string() << " (not in " << a.string() << ")\n";
      ++extra;
    }
  if (missing || extra) worst = std::max(worst, static_cast<int>(kDiffer));
  char total[256];
  std::snprintf(total, sizeof total, "%zu frames compared: %d differ, %d missing, %d extra\n",
                in_a.size() - missing, differing, missing, extra);
  summary << total;
  std::fputs(summary.str().c_str(), stdout);
  if (worst != kMatch) {
    std::error_code ec;
    fs::create_directories(diff_dir, ec);
    std::ofstream out(diff_dir / "summary.txt");
    out << summary.str();
    if (!out) {
      std::fprintf(stderr, "droplab: compare: cannot write %s\n",
                   (diff_dir / "summary.txt").c_str());
      return kUnusable;
    }
    std::printf("summary: %s\n", (diff_dir / "summary.txt").c_str());
  }
  return worst;
}

}  // namespace

int Compare(const CompareOptions& options) {
  const Tolerance tol{options.max_channel, options.max_fraction};
  const std::vector<std::string> paths = {options.expected, options.actual};
  const std::string& diff = options.diff;
  std::error_code ec;
  const bool dir_a = fs::is_directory(paths[0], ec), dir_b = fs::is_directory(paths[1], ec);
  if (dir_a != dir_b) {
    std::fprintf(stderr, "droplab: compare: %s and %s: one is a folder, the other not\n",
                 paths[0].c_str(), paths[1].c_str());
    return kUnusable;
  }
  if (dir_a) return CompareDirs(paths[0], paths[1], diff, tol);
  std::string report;
  const Outcome o = CompareFiles(paths[0], paths[1], diff, tol, report);
  std::fprintf(o == kUnusable ? stderr : stdout, "%s%s\n",
               o == kUnusable ? "droplab: compare: " : "", report.c_str());
  return o;
}

}  // namespace droplab

#include "app/cli/record_command.h"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/case/case_file.h"
#include "app/interactive/snapshot_queue.h"
#include "engine/output_times.h"
#include "engine/snapshot.h"
#include "engine/solver.h"
#include "render/frame_renderer.h"
#include "video/mp4_writer.h"
#include "video/png_writer.h"

namespace droplab {
namespace {

std::atomic<bool> g_stop{false};
void OnInterrupt(int) { g_stop = true; }

struct RecordOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  std::string mode = "phase", overlays = "interface,caption", png_dir, mp4_path;
  int fps = 30, threads = 0, width = 1280, height = 720;
  double frame_dt = 0;  // 0: time.output_interval
  std::optional<WorldRect> zoom;
};

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double Number(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw BadInput(opt + ": expected a number, got '" + s + "'");
  return v;
}

RecordOptions Parse(int argc, char** argv) {
  RecordOptions o;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw BadInput(a + ": missing value");
      return argv[++i];
    };
    if (a == "--set")
      o.overrides.push_back(value());
    else if (a == "--mode")
      o.mode = value();
    else if (a == "--overlay")
      o.overlays = value();
    else if (a == "--png")
      o.png_dir = value();
    else if (a == "--mp4")
      o.mp4_path = value();
    else if (a == "--fps")
      o.fps = static_cast<int>(Number(a, value()));
    else if (a == "--frame-dt")
      o.frame_dt = Number(a, value());
    else if (a == "--threads")
      o.threads = static_cast<int>(Number(a, value()));
    else if (a == "--size") {
      const std::string v = value();
      const size_t x = v.find('x');
      if (x == std::string::npos) throw BadInput("--size: expected WxH, e.g. 1280x720");
      o.width = static_cast<int>(Number(a, v.substr(0, x)));
      o.height = static_cast<int>(Number(a, v.substr(x + 1)));
    } else if (a == "--zoom") {
      std::istringstream in(value());
      double c[4];
      std::string part;
      for (double& x : c) {
        if (!std::getline(in, part, ',')) throw BadInput("--zoom: expected X0,Y0,X1,Y1 in metres");
        x = Number(a, part);
      }
      o.zoom = WorldRect{c[0], c[1], c[2], c[3]};
    } else if (a.rfind("--", 0) == 0) {
      throw BadInput("unknown option " + a);
    } else if (o.case_path.empty()) {
      o.case_path = a;
    } else {
      throw BadInput("unexpected argument " + a);
    }
  }
  if (o.case_path.empty())
    throw BadInput("record: which case? e.g. droplab record cases/wetting.toml");
  return o;
}

void CheckWritableFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string probe = dir + "/.droplab_write_test";
  std::ofstream f(probe);
  if (ec || !f) throw BadInput(what + ": cannot write to the folder " + dir);
  f.close();
  std::filesystem::remove(probe, ec);
}

}  // namespace

int RecordCommand(int argc, char** argv) {
  RecordOptions o;
  Case c;
  View view;
  std::unique_ptr<FrameRenderer> renderer;
  std::unique_ptr<Mp4Writer> mp4;
  std::unique_ptr<PngSequenceWriter> png;
  std::unique_ptr<Solver> solver;
  // Everything that can be refused is refused before the first step.
  try {
    o = Parse(argc, argv);
    c = LoadCase(o.case_path, o.overrides);
    if (o.threads < 0) throw BadInput("--threads: expected a positive number");
    if (o.threads > 0) omp_set_num_threads(o.threads);
    if (!ParseColourMode(o.mode, view.mode)) {
      std::string names;
      for (const char* n : kColourModeNames) names += std::string(names.empty() ? "" : ", ") + n;
      throw BadInput("--mode: unknown mode '" + o.mode + "'; expected one of " + names);
    }
    std::string bad;
    if (!ParseOverlays(o.overlays, view.overlays, bad)) {
      std::string names;
      for (const char* n : kOverlayNames) names += std::string(names.empty() ? "" : ", ") + n;
      throw BadInput("--overlay: unknown overlay '" + bad +
                     "'; expected a comma-separated list of " + names);
    }
    if (o.width < 1 || o.height < 1 || o.width > 8192 || o.height > 8192)
      throw BadInput("--size: width and height must be from 1 to 8192 pixels");
    if (o.fps < 1 || o.fps > 240) throw BadInput("--fps: expected 1 to 240");
    if (o.frame_dt == 0) o.frame_dt = c.params.output_interval;
    if (!(o.frame_dt > 0)) throw BadInput("--frame-dt: expected a positive time in seconds");
    if (o.png_dir.empty() && o.mp4_path.empty())
      o.mp4_path = "out/" + c.name + "/" + c.name + ".mp4";
    if (!o.mp4_path.empty() && (o.width % 2 || o.height % 2))
      throw BadInput("--size: an MP4 needs an even width and height");
    view.width = o.width;
    view.height = o.height;
    view.case_name = c.name;
    view.contact_angle_deg = c.params.ShownContactAngle();
    solver = std::make_unique<Solver>(c.params);
    CheckOutputInterval(
        o.frame_dt == c.params.output_interval ? "time.output_interval" : "--frame-dt", o.frame_dt,
        solver->limits());
    if (o.zoom) {
      const WorldRect d = DomainWithWalls(TakeSnapshot(*solver));
      const WorldRect& z = *o.zoom;
      if (!(z.x1 > z.x0 && z.y1 > z.y0) || z.x0 < d.x0 || z.y0 < d.y0 || z.x1 > d.x1 || z.y1 > d.y1)
        throw BadInput("--zoom: the rectangle must lie inside the domain and its walls, [" +
                       std::to_string(d.x0) + ", " + std::to_string(d.x1) + "] x [" +
                       std::to_string(d.y0) + ", " + std::to_string(d.y1) +
                       "] m, with X0 < X1, Y0 < Y1");
      view.zoom = o.zoom;
    }
    if (!o.png_dir.empty()) CheckWritableFolder(o.png_dir, "--png");
    if (!o.mp4_path.empty()) {
      const auto parent = std::filesystem::path(o.mp4_path).parent_path();
      CheckWritableFolder(parent.empty() ? "." : parent.string(), "--mp4");
    }
    std::string error;
    renderer = FrameRenderer::Create(o.width, o.height, &error);
    if (!renderer) throw BadInput("renderer: " + error);
    if (!o.mp4_path.empty()) {
      mp4 = Mp4Writer::Open(o.mp4_path, o.width, o.height, o.fps, &error);
      if (!mp4) throw BadInput("--mp4: " + error);
    }
    if (!o.png_dir.empty()) png = std::make_unique<PngSequenceWriter>(o.png_dir, 1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return 1;
  }

  g_stop = false;
  std::signal(SIGINT, OnInterrupt);
  SnapshotQueue queue(4);
  std::string engine_error;
  const double t_end = c.params.t_end;
  std::thread engine([&] {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    double last = 0;
    long long k = 0;
    const OutputTimes frames(o.frame_dt, t_end, kStopTolerance * solver->limits().Min());
    queue.Push(TakeSnapshot(*solver));
    while (!g_stop && solver->state().time < t_end) {
      const double next = frames.NextAfter(solver->state().time);
      if (auto err = solver->Step(next)) {
        engine_error = *err;
        break;
      }
      if (solver->state().time >= next) {
        ++k;
        queue.Push(TakeSnapshot(*solver));
      }
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      if (wall - last >= 1) {
        last = wall;
        std::fprintf(stderr, "\r%s: t = %.4g s of %.4g, %lld frames   ", c.name.c_str(),
                     solver->state().time, t_end, k + 1);
      }
    }
    queue.Close();
  });

  long long frames = 0;
  bool write_ok = true;
  while (auto snap = queue.Pop()) {
    Frame f = renderer->Render(*snap, view);
    if (mp4) write_ok = mp4->Write(f.rgba) && write_ok;
    if (png) png->Write(frames, f.width, f.height, std::move(f.rgba));
    ++frames;
  }
  engine.join();
  std::signal(SIGINT, SIG_DFL);
  if (mp4) write_ok = mp4->Close() && write_ok;
  if (png) write_ok = png->Finish() && write_ok;
  std::fprintf(stderr, "\n%s: %lld frames\n", c.name.c_str(), frames);
  if (!o.mp4_path.empty()) std::printf("%s\n", o.mp4_path.c_str());
  if (!o.png_dir.empty()) std::printf("%s/\n", o.png_dir.c_str());
  if (!write_ok) {
    std::fprintf(stderr, "droplab: writing the frames failed\n");
    return 1;
  }
  if (!engine_error.empty()) {
    std::fprintf(stderr, "droplab: %s: the run blew up: %s (the movie holds the frames before)\n",
                 c.name.c_str(), engine_error.c_str());
    return 3;
  }
  return g_stop ? 130 : 0;
}

}  // namespace droplab

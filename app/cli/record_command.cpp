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
#include "app/case/input_error.h"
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

void CheckWritableFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string probe = dir + "/.droplab_write_test";
  std::ofstream f(probe);
  if (ec || !f) throw InputError(what + ": cannot write to the folder " + dir);
  f.close();
  std::filesystem::remove(probe, ec);
}

}  // namespace

int Record(RecordOptions o) {
  Case c;
  View view;
  std::unique_ptr<FrameRenderer> renderer;
  std::unique_ptr<Mp4Writer> mp4;
  std::unique_ptr<PngSequenceWriter> png;
  std::unique_ptr<Solver> solver;
  // Everything that can be refused is refused before the first step.
  try {
    c = LoadCase(o.case_path, o.overrides);
    if (o.threads > 0) omp_set_num_threads(o.threads);
    if (!ParseColourMode(o.mode, view.mode)) {
      std::string names;
      for (const char* n : kColourModeNames) names += std::string(names.empty() ? "" : ", ") + n;
      throw InputError("--mode: unknown mode '" + o.mode + "'; expected one of " + names);
    }
    std::string bad;
    if (!ParseOverlays(o.overlays, view.overlays, bad)) {
      std::string names;
      for (const char* n : kOverlayNames) names += std::string(names.empty() ? "" : ", ") + n;
      throw InputError("--overlay: unknown overlay '" + bad +
                       "'; expected a comma-separated list of " + names);
    }
    if (o.frame_dt == 0) o.frame_dt = c.params.output_interval;
    if (o.png_dir.empty() && o.mp4_path.empty())
      o.mp4_path = "out/" + c.name + "/" + c.name + ".mp4";
    if (!o.mp4_path.empty() && (o.width % 2 || o.height % 2))
      throw InputError("--size: an MP4 needs an even width and height");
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
        throw InputError("--zoom: the rectangle must lie inside the domain and its walls, [" +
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
    if (!renderer) throw InputError("renderer: " + error);
    if (!o.mp4_path.empty()) {
      mp4 = Mp4Writer::Open(o.mp4_path, o.width, o.height, o.fps, &error);
      if (!mp4) throw InputError("--mp4: " + error);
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

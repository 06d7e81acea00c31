#include "app/cli/record_command.h"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "app/case/case_file.h"
#include "app/case/input_error.h"
#include "app/case/run_driver.h"
#include "app/interactive/record_view.h"
#include "app/interactive/snapshot_queue.h"
#include "engine/snapshot.h"
#include "engine/solver.h"
#include "render/frame_renderer.h"
#include "video/mp4_writer.h"
#include "video/png_writer.h"

namespace droplab {
namespace {

void CheckWritableFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string probe = dir + "/.droplab_write_test";
  std::ofstream f(probe);
  if (ec || !f) throw InputError(what + ": cannot write to the folder " + dir);
  f.close();
  std::filesystem::remove(probe, ec);
}

// A recording set up: every part of it exists, so nothing can be refused once it starts.
struct Recording {
  Case c;
  View view;
  std::unique_ptr<Solver> solver;
  std::unique_ptr<FrameRenderer> renderer;
  std::unique_ptr<Mp4Writer> mp4;
  std::unique_ptr<PngSequenceWriter> png;
};

Recording Prepare(RecordOptions& o) {
  Recording r;
  r.c = LoadCase(o.case_path, o.overrides);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  r.view = RecordView(Look{o.mode, o.style, o.overlays, o.width, o.height}, r.c);
  if (o.frame_dt == 0) o.frame_dt = r.c.run.output_interval;
  if (o.png_dir.empty() && o.mp4_path.empty())
    o.mp4_path = "out/" + r.c.name + "/" + r.c.name + ".mp4";
  if (!o.mp4_path.empty() && (o.width % 2 || o.height % 2))
    throw InputError("--size: an MP4 needs an even width and height");
  r.solver = std::make_unique<Solver>(r.c.params);
  CheckOutputInterval(o.frame_dt == r.c.run.output_interval ? "time.output_interval" : "--frame-dt",
                      o.frame_dt, r.solver->limits());
  if (o.zoom) {
    CheckZoom(*o.zoom, *r.solver);
    r.view.zoom = o.zoom;
  }
  if (!o.png_dir.empty()) CheckWritableFolder(o.png_dir, "--png");
  if (!o.mp4_path.empty()) {
    const auto parent = std::filesystem::path(o.mp4_path).parent_path();
    CheckWritableFolder(parent.empty() ? "." : parent.string(), "--mp4");
  }
  std::string error;
  r.renderer = FrameRenderer::Create(o.width, o.height, &error);
  if (!r.renderer) throw InputError("renderer: " + error);
  if (!o.mp4_path.empty()) {
    r.mp4 = Mp4Writer::Open(o.mp4_path, o.width, o.height, o.fps, &error);
    if (!r.mp4) throw InputError("--mp4: " + error);
  }
  if (!o.png_dir.empty()) r.png = std::make_unique<PngSequenceWriter>(o.png_dir, 1);
  return r;
}

}  // namespace

int Record(RecordOptions o) {
  Recording r;
  try {
    r = Prepare(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "droplab: %s\n", e.what());
    return kExitError;
  }

  InterruptGuard guard;
  SnapshotQueue queue(4);
  RunDriver driver(*r.solver, o.frame_dt, r.c.run.t_end);
  std::thread engine([&] {
    // OpenMP keeps the thread count per thread: Prepare's call set only this one's.
    if (o.threads > 0) omp_set_num_threads(o.threads);
    ProgressLine progress(r.c.name, *r.solver, r.c.run.t_end);
    driver.Run([&] { queue.Push(TakeSnapshot(*r.solver)); }, &progress);
    queue.Close();
  });

  // This thread renders and encodes each frame as the engine hands it over.
  long long frames = 0;
  bool write_ok = true;
  while (auto snap = queue.Pop()) {
    Frame f = r.renderer->Render(*snap, r.view);
    if (r.mp4) write_ok = r.mp4->Write(f.rgba) && write_ok;
    if (r.png) r.png->Write(frames, f.width, f.height, std::move(f.rgba));
    ++frames;
  }
  engine.join();
  if (r.mp4) write_ok = r.mp4->Close() && write_ok;
  if (r.png) write_ok = r.png->Finish() && write_ok;
  std::fprintf(stderr, "%s: %lld frames\n", r.c.name.c_str(), frames);
  if (!o.mp4_path.empty()) std::printf("%s\n", o.mp4_path.c_str());
  if (!o.png_dir.empty()) std::printf("%s/\n", o.png_dir.c_str());
  if (!write_ok) {
    std::fprintf(stderr, "droplab: writing the frames failed\n");
    return kExitError;
  }
  if (driver.status() == RunStatus::kBlewUp)
    std::fprintf(stderr, "droplab: %s: the run blew up: %s (the movie holds the frames before)\n",
                 r.c.name.c_str(), driver.message().c_str());
  return ExitCode(driver.status());
}

}  // namespace droplab

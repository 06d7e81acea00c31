// Frames per second of the renderer (phase colours, interface line, caption) alone and with
// MP4 encoding, for each paper case at 1280x720 and 1920x1080, in the particle style and the
// smooth one.
//   build/bench/droplab_render_bench     (scripts/update-tables.sh makes README's table)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "app/case/case_file.h"
#include "engine/snapshot.h"
#include "engine/solver.h"
#include "render/frame_renderer.h"
#include "video/mp4_writer.h"

namespace {

const char* kCases[] = {"tank", "wetting", "shear"};

droplab::Snapshot CaseSnapshot(int c) {
  const droplab::Params p =
      droplab::LoadCase(std::string(DROPLAB_SOURCE_DIR "/cases/") + kCases[c] + ".toml").params;
  droplab::Solver solver(p);
  for (int k = 0; k < 20; ++k) solver.Step(1.0);
  return droplab::TakeSnapshot(solver);
}

void RenderFrame(benchmark::State& bench) {
  const int c = static_cast<int>(bench.range(0));
  const int w = static_cast<int>(bench.range(1)), h = w == 1280 ? 720 : 1080;
  const bool encode = bench.range(2) != 0;
  const bool smooth = bench.range(3) != 0;
  const droplab::Snapshot snap = CaseSnapshot(c);
  droplab::View view;
  view.width = w;
  view.height = h;
  view.overlays[droplab::kOverlayInterface] = view.overlays[droplab::kOverlayCaption] = true;
  view.case_name = kCases[c];
  view.style = smooth ? droplab::RenderStyle::kSmooth : droplab::RenderStyle::kParticles;
  std::string error;
  auto renderer = droplab::FrameRenderer::Create(w, h, &error);
  const std::string path = (std::filesystem::temp_directory_path() / "droplab_bench.mp4").string();
  std::unique_ptr<droplab::Mp4Writer> mp4;
  if (encode) mp4 = droplab::Mp4Writer::Open(path, w, h, 30, &error);
  if (!renderer || (encode && !mp4)) {
    bench.SkipWithError(error.c_str());
    return;
  }
  // One frame first: the smooth style compiles its shaders on its first frame (the particle
  // style in Create), and the table is of frames after that.
  renderer->Render(snap, view);
  for (auto _ : bench) {
    const droplab::Frame f = renderer->Render(snap, view);
    if (mp4) mp4->Write(f.rgba);
  }
  bench.SetLabel(std::string(kCases[c]) + (encode ? " render+encode" : " render") +
                 (smooth ? " smooth" : ""));
  bench.counters["particles"] = snap.size();
  bench.counters["frames_per_second"] =
      benchmark::Counter(bench.iterations(), benchmark::Counter::kIsRate);
}

BENCHMARK(RenderFrame)
    ->ArgsProduct({{0, 1, 2}, {1280, 1920}, {0, 1}, {0, 1}})
    ->ArgNames({"case", "width", "encode", "smooth"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();

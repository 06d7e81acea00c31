// Particle-steps per second of the wetting case with all physics on, at 1x, 4x, 16x and 64x the
// paper's particle count (dx, dx/2, dx/4, dx/8), on 1 thread and on all threads, on the widest
// instruction set the CPU has and on the baseline (engine/simd.h; the same bytes on both): the
// cost of a step should grow linearly with the particles.
//   build/bench/droplab_bench            (scripts/update-tables.sh makes README's table of it)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdio>
#include <limits>
#include <string>

#include "app/case/case_file.h"
#include "engine/simd.h"
#include "engine/solver.h"

namespace {

void WettingStep(benchmark::State& bench) {
  const int refine = static_cast<int>(bench.range(0));  // dx divided by this
  const int threads = static_cast<int>(bench.range(1));
  const droplab::SimdPath path = droplab::SetSimdPath(
      bench.range(2) ? droplab::SimdPath::kAvx2 : droplab::SimdPath::kBaseline);
  omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs());
  char dx[32];
  std::snprintf(dx, sizeof dx, "%.17g", 5e-6 / refine);
  droplab::Params p = droplab::LoadCase(DROPLAB_SOURCE_DIR "/cases/wetting.toml",
                                        {std::string("particles.dx=") + dx})
                          .params;
  droplab::Solver solver(p);
  constexpr double kNoStop = std::numeric_limits<double>::infinity();
  // Past the first touch of the drop, into the spreading that most of a run is made of.
  for (int k = 0; k < 100; ++k) solver.Step(kNoStop);
  for (auto _ : bench) {
    if (auto err = solver.Step(kNoStop)) {
      bench.SkipWithError(err->c_str());
      break;
    }
  }
  const double n = solver.state().size();
  bench.counters["particles"] = n;
  bench.counters["threads"] = omp_get_max_threads();
  bench.counters["vector_avx2"] = path == droplab::SimdPath::kAvx2;
  bench.counters["particle_steps_per_second"] =
      benchmark::Counter(n * bench.iterations(), benchmark::Counter::kIsRate);
}

BENCHMARK(WettingStep)
    ->ArgsProduct({{1, 2, 4, 8}, {1, 0}, {1, 0}})
    ->ArgNames({"refine", "threads", "avx2"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();

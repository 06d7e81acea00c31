#include "simd.h"

#include <atomic>

namespace droplab {
namespace {

SimdPath Widest() { return CpuHasAvx2() ? SimdPath::kAvx2 : SimdPath::kBaseline; }

std::atomic<SimdPath>& Active() {
  static std::atomic<SimdPath> path{Widest()};
  return path;
}

}  // namespace

bool CpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

SimdPath ActiveSimdPath() { return Active().load(std::memory_order_relaxed); }

SimdPath SetSimdPath(SimdPath path) {
  if (path == SimdPath::kAvx2 && !CpuHasAvx2()) path = SimdPath::kBaseline;
  Active().store(path, std::memory_order_relaxed);
  return path;
}

const char* SimdPathName(SimdPath path) { return path == SimdPath::kAvx2 ? "avx2" : "baseline"; }

}  // namespace droplab

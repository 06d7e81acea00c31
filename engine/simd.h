#pragma once
// Which vector instructions the solver's hot loops use, chosen at run time, so that one binary
// runs on any x86-64 machine and uses AVX2 where the CPU has it. Every path writes the same
// bytes: each lane is a different pair or particle, computed by the scalar code's operations in
// its order (no contraction, no fused multiply-add, no reassociation, no flush-to-zero), and IEEE
// rounds each add, multiply, divide and square root exactly.
namespace droplab {

enum class SimdPath { kBaseline, kAvx2 };

// The path in use: the widest this CPU has, unless SetSimdPath chose another.
SimdPath ActiveSimdPath();
// The path to use from now on (for `DROPLAB_SIMD`, tests and benchmarks); a path the CPU lacks
// falls back to the baseline. Returns the path set.
SimdPath SetSimdPath(SimdPath path);
bool CpuHasAvx2();
const char* SimdPathName(SimdPath path);  // "baseline", "avx2"

}  // namespace droplab

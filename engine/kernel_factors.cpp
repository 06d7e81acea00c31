// KernelWAndGradFactors and WendlandWAndGradFactors (kernel.h) on each instruction set: the
// baseline x86-64 path two pairs to an SSE2 instruction, the AVX2 path four. Written with
// intrinsics rather than left to the compiler: Eigen's arrays chose between the kernel's pieces a
// lane at a time (three times slower than SSE2 intrinsics on the same operations), and a target
// attribute does not reach Eigen's packet choice, which is fixed when the header is compiled. Each
// lane repeats KernelWAndGradFactor's operations in its order, constants grouped as it groups them,
// so every path gives its bytes (tests/engine/kernel_test.cpp).
#include <cmath>

#include "kernel.h"
#include "simd.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace droplab {
namespace {

void Tail(double inv_h, double norm, int k, int n, const double* r2, double* w, double* f) {
  for (; k < n; ++k) KernelWAndGradFactor(inv_h, norm, std::sqrt(r2[k]), w[k], f[k]);
}

#if defined(__x86_64__)
void Sse2(double inv_h, double norm, int n, const double* r2, double* w, double* f) {
  const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0), vinv_h = _mm_set1_pd(inv_h);
  const __m128d vnorm = _mm_set1_pd(norm), minus3 = _mm_set1_pd(-3.0), c225 = _mm_set1_pd(2.25);
  const __m128d c15 = _mm_set1_pd(1.5), c075 = _mm_set1_pd(0.75);
  const __m128d inner_f = _mm_set1_pd(norm * inv_h * inv_h);
  const __m128d outer_f = _mm_set1_pd(-norm * inv_h * 0.75);
  const __m128d outer_w = _mm_set1_pd(norm * 0.25);
  int k = 0;
  for (; k + 2 <= n; k += 2) {
    const __m128d r = _mm_sqrt_pd(_mm_loadu_pd(r2 + k));
    const __m128d q = _mm_mul_pd(r, vinv_h);
    const __m128d t = _mm_sub_pd(two, q);
    const __m128d inner = _mm_cmplt_pd(q, one), inside = _mm_cmplt_pd(q, two);
    const __m128d fi = _mm_mul_pd(inner_f, _mm_add_pd(minus3, _mm_mul_pd(c225, q)));
    const __m128d fo = _mm_div_pd(_mm_mul_pd(_mm_mul_pd(outer_f, t), t), r);
    const __m128d q2 = _mm_mul_pd(_mm_mul_pd(c15, q), q);
    const __m128d q3 = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(c075, q), q), q);
    const __m128d wi = _mm_mul_pd(vnorm, _mm_add_pd(_mm_sub_pd(one, q2), q3));
    const __m128d wo = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(outer_w, t), t), t);
    const __m128d fk = _mm_or_pd(_mm_and_pd(inner, fi), _mm_andnot_pd(inner, fo));
    const __m128d wk = _mm_or_pd(_mm_and_pd(inner, wi), _mm_andnot_pd(inner, wo));
    _mm_storeu_pd(f + k, _mm_and_pd(fk, inside));
    _mm_storeu_pd(w + k, _mm_and_pd(wk, inside));
  }
  Tail(inv_h, norm, k, n, r2, w, f);
}

__attribute__((target("avx2"))) void Avx2(double inv_h, double norm, int n, const double* r2,
                                          double* w, double* f) {
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0);
  const __m256d vinv_h = _mm256_set1_pd(inv_h), vnorm = _mm256_set1_pd(norm);
  const __m256d minus3 = _mm256_set1_pd(-3.0), c225 = _mm256_set1_pd(2.25);
  const __m256d c15 = _mm256_set1_pd(1.5), c075 = _mm256_set1_pd(0.75);
  const __m256d inner_f = _mm256_set1_pd(norm * inv_h * inv_h);
  const __m256d outer_f = _mm256_set1_pd(-norm * inv_h * 0.75);
  const __m256d outer_w = _mm256_set1_pd(norm * 0.25);
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d r = _mm256_sqrt_pd(_mm256_loadu_pd(r2 + k));
    const __m256d q = _mm256_mul_pd(r, vinv_h);
    const __m256d t = _mm256_sub_pd(two, q);
    const __m256d inner = _mm256_cmp_pd(q, one, _CMP_LT_OQ);
    const __m256d inside = _mm256_cmp_pd(q, two, _CMP_LT_OQ);
    const __m256d fi = _mm256_mul_pd(inner_f, _mm256_add_pd(minus3, _mm256_mul_pd(c225, q)));
    const __m256d fo = _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(outer_f, t), t), r);
    const __m256d q2 = _mm256_mul_pd(_mm256_mul_pd(c15, q), q);
    const __m256d q3 = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(c075, q), q), q);
    const __m256d wi = _mm256_mul_pd(vnorm, _mm256_add_pd(_mm256_sub_pd(one, q2), q3));
    const __m256d wo = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(outer_w, t), t), t);
    _mm256_storeu_pd(f + k, _mm256_and_pd(_mm256_blendv_pd(fo, fi, inner), inside));
    _mm256_storeu_pd(w + k, _mm256_and_pd(_mm256_blendv_pd(wo, wi, inner), inside));
  }
  Sse2(inv_h, norm, n - k, r2 + k, w + k, f + k);
}

// Wendland C2: one piece, no division.
void WendlandSse2(double inv_h, double norm, int n, const double* r2, double* w, double* f) {
  const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0), half = _mm_set1_pd(0.5);
  const __m128d vinv_h = _mm_set1_pd(inv_h), vnorm = _mm_set1_pd(norm);
  const __m128d gf = _mm_set1_pd(-5.0 * norm * inv_h * inv_h);
  int k = 0;
  for (; k + 2 <= n; k += 2) {
    const __m128d q = _mm_mul_pd(_mm_sqrt_pd(_mm_loadu_pd(r2 + k)), vinv_h);
    const __m128d t = _mm_sub_pd(one, _mm_mul_pd(half, q));
    const __m128d t3 = _mm_mul_pd(_mm_mul_pd(t, t), t);
    const __m128d wk =
        _mm_mul_pd(_mm_mul_pd(vnorm, _mm_mul_pd(t3, t)), _mm_add_pd(_mm_mul_pd(two, q), one));
    const __m128d inside = _mm_cmplt_pd(q, two);
    _mm_storeu_pd(f + k, _mm_and_pd(_mm_mul_pd(gf, t3), inside));
    _mm_storeu_pd(w + k, _mm_and_pd(wk, inside));
  }
  for (; k < n; ++k) WendlandWAndGradFactor(inv_h, norm, std::sqrt(r2[k]), w[k], f[k]);
}

__attribute__((target("avx2"))) void WendlandAvx2(double inv_h, double norm, int n,
                                                  const double* r2, double* w, double* f) {
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0);
  const __m256d half = _mm256_set1_pd(0.5), vinv_h = _mm256_set1_pd(inv_h);
  const __m256d vnorm = _mm256_set1_pd(norm);
  const __m256d gf = _mm256_set1_pd(-5.0 * norm * inv_h * inv_h);
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d q = _mm256_mul_pd(_mm256_sqrt_pd(_mm256_loadu_pd(r2 + k)), vinv_h);
    const __m256d t = _mm256_sub_pd(one, _mm256_mul_pd(half, q));
    const __m256d t3 = _mm256_mul_pd(_mm256_mul_pd(t, t), t);
    const __m256d wk = _mm256_mul_pd(_mm256_mul_pd(vnorm, _mm256_mul_pd(t3, t)),
                                     _mm256_add_pd(_mm256_mul_pd(two, q), one));
    const __m256d inside = _mm256_cmp_pd(q, two, _CMP_LT_OQ);
    _mm256_storeu_pd(f + k, _mm256_and_pd(_mm256_mul_pd(gf, t3), inside));
    _mm256_storeu_pd(w + k, _mm256_and_pd(wk, inside));
  }
  WendlandSse2(inv_h, norm, n - k, r2 + k, w + k, f + k);
}
#endif

}  // namespace

void WendlandWAndGradFactors(double inv_h, double norm, int n, const double* r2, double* w,
                             double* f) {
#if defined(__x86_64__)
  if (ActiveSimdPath() == SimdPath::kAvx2) return WendlandAvx2(inv_h, norm, n, r2, w, f);
  WendlandSse2(inv_h, norm, n, r2, w, f);
#else
  for (int k = 0; k < n; ++k) WendlandWAndGradFactor(inv_h, norm, std::sqrt(r2[k]), w[k], f[k]);
#endif
}

void KernelWAndGradFactors(double inv_h, double norm, int n, const double* r2, double* w,
                           double* f) {
#if defined(__x86_64__)
  if (ActiveSimdPath() == SimdPath::kAvx2) return Avx2(inv_h, norm, n, r2, w, f);
  Sse2(inv_h, norm, n, r2, w, f);
#else
  Tail(inv_h, norm, 0, n, r2, w, f);
#endif
}

}  // namespace droplab

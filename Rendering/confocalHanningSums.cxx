#include "confocalHanningSums.h"

#include <type_traits>

// These sums are the inner loops of the exact path (with the eye inside, the exact normals near
// it are a fifth of the fast path's time): with GCC on x86-64 they are also compiled for AVX2 and
// chosen at load time. Both versions do the same IEEE operations in the same order (the lanes are
// independent sums; AVX2 has no FMA for GCC to contract to, AVX-512 would), so they give the same
// bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define CONFOCAL_SUM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CONFOCAL_SUM_CLONES
#endif

namespace confocal::rendering
{

namespace
{

constexpr std::size_t L = HanningValueWeights::Lanes;
static_assert(L == 8 && HanningDerivative::Lanes == L, "two vectors of four doubles per sum");
// GCC's vector types: element-wise IEEE operations whatever the instruction set (two SSE2
// operations or one AVX2 operation per vector).
typedef float Float8 __attribute__((vector_size(32)));
typedef double Double4 __attribute__((vector_size(32)));
typedef int Int8 __attribute__((vector_size(32)));
/// Four weights in place (no alignment beyond a double's).
typedef double Weights4 __attribute__((vector_size(32), aligned(8), may_alias));

/// sum_o w_a(o) v(o) for the K weights, the voxels normalised as VolumeView::Normalised does:
/// through the table of the 256 normalised 8-bit values (Table), else with ValueScale's
/// arithmetic on eight values at a time (the same floats).
template <int K, bool Table, typename T>
inline __attribute__((always_inline)) void Sum(const HanningLaneWeights<K>& w, const T* data,
  std::ptrdiff_t centre, const float* table, const ValueScale& scale, double out[K])
{
  const std::ptrdiff_t* e = w.Elements.data();
  const T* at = data + centre;
  const std::size_t n = w.Elements.size();
  const Float8 zero = {}, one = zero + 1.0f;
  Double4 low[K] = {}, high[K] = {}; // lanes 0-3 and 4-7
  for (std::size_t t = 0; t < n; t += L)
  {
    // The reads are a gather: no vector instruction gathers 8- or 16-bit elements.
    Float8 v;
    if constexpr (Table)
    {
      for (std::size_t l = 0; l < L; ++l)
      {
        v[l] = table[static_cast<unsigned char>(at[e[t + l]])];
      }
    }
    else if constexpr (std::is_integral<T>::value)
    {
      // (integers to float in one vector conversion: exact, as one by one)
      Int8 raw;
      for (std::size_t l = 0; l < L; ++l)
      {
        raw[l] = at[e[t + l]];
      }
      v = __builtin_convertvector(raw, Float8);
    }
    else
    {
      for (std::size_t l = 0; l < L; ++l)
      {
        v[l] = static_cast<float>(at[e[t + l]]);
      }
    }
    if constexpr (!Table)
    {
      v = (v - scale.Low) * scale.Scale;
      v = v > zero ? v : zero; // also maps NaN to 0
      v = v < one ? v : one;
    }
    const Double4 v0 = { v[0], v[1], v[2], v[3] }, v1 = { v[4], v[5], v[6], v[7] };
    for (int a = 0; a < K; ++a)
    {
      low[a] += *reinterpret_cast<const Weights4*>(w.W[a].data() + t) * v0;
      high[a] += *reinterpret_cast<const Weights4*>(w.W[a].data() + t + 4) * v1;
    }
  }
  for (int a = 0; a < K; ++a)
  {
    const Double4 h = low[a] + high[a];
    out[a] = (h[0] + h[1]) + (h[2] + h[3]);
  }
}

template <bool Table, typename T>
inline __attribute__((always_inline)) double Weighted(const HanningValueWeights& w, const T* data,
  std::ptrdiff_t centre, const float* table, const ValueScale& scale)
{
  double sum[1];
  Sum<1, Table>(w, data, centre, table, scale, sum);
  return sum[0];
}

template <bool Table, typename T>
inline __attribute__((always_inline)) Vec3 Derivative(const HanningDerivative& d, const T* data,
  std::ptrdiff_t centre, const float* table, const ValueScale& scale)
{
  Vec3 g;
  Sum<3, Table>(d, data, centre, table, scale, g.V);
  return g;
}

} // namespace

#define CONFOCAL_HANNING_SUMS(T, How, table, scale)                                                \
  CONFOCAL_SUM_CLONES double HanningWeightedSum(                                                   \
    const HanningValueWeights& w, const T* data, std::ptrdiff_t centre, How how)                   \
  {                                                                                                \
    return Weighted<std::is_pointer<How>::value>(w, data, centre, table, scale);                   \
  }                                                                                                \
  CONFOCAL_SUM_CLONES Vec3 HanningDerivativeSum(                                                   \
    const HanningDerivative& d, const T* data, std::ptrdiff_t centre, How how)                     \
  {                                                                                                \
    return Derivative<std::is_pointer<How>::value>(d, data, centre, table, scale);                 \
  }
CONFOCAL_HANNING_SUMS(unsigned char, const float*, how, ValueScale())
CONFOCAL_HANNING_SUMS(signed char, const float*, how, ValueScale())
CONFOCAL_HANNING_SUMS(unsigned char, const ValueScale&, nullptr, how)
CONFOCAL_HANNING_SUMS(signed char, const ValueScale&, nullptr, how)
CONFOCAL_HANNING_SUMS(unsigned short, const ValueScale&, nullptr, how)
CONFOCAL_HANNING_SUMS(short, const ValueScale&, nullptr, how)
CONFOCAL_HANNING_SUMS(float, const ValueScale&, nullptr, how)
CONFOCAL_HANNING_SUMS(double, const ValueScale&, nullptr, how)
#undef CONFOCAL_HANNING_SUMS

} // namespace confocal::rendering

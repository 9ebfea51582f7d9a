#include "confocalHanningDerivative.h"

// The sum is the inner loop of the exact path's normals (fig18: 35 million of them at 512²): with
// GCC on x86-64 it is also compiled for AVX2 and chosen at load time. Both versions do the same
// IEEE operations in the same order (the lanes are independent sums; AVX2 has no FMA, which
// GCC would contract to: not AVX-512, which has), so they give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define CONFOCAL_DERIVATIVE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CONFOCAL_DERIVATIVE_CLONES
#endif

namespace confocal::rendering
{

namespace
{

constexpr std::size_t L = HanningDerivative::Lanes;
static_assert(L == 8, "the sums are two vectors of four doubles");
// GCC's vector types: element-wise IEEE operations whatever the instruction set (two SSE2
// operations or one AVX2 operation per vector).
typedef float Float8 __attribute__((vector_size(32)));
typedef double Double4 __attribute__((vector_size(32)));
/// Four weights in place (no alignment beyond a double's).
typedef double Weights4 __attribute__((vector_size(32), aligned(8), may_alias));

/// The sums, the voxels normalised as VolumeView::Normalised does: through the table of the
/// 256 normalised 8-bit values (Table), else with ValueScale's arithmetic on eight values at a
/// time (the same floats).
template <bool Table, typename T>
inline __attribute__((always_inline)) Vec3 Sum(const HanningDerivative& d, const T* data,
  std::ptrdiff_t centre, const float* table, const ValueScale& scale)
{
  const std::ptrdiff_t* e = d.Elements.data();
  const double *d0 = d.D[0].data(), *d1 = d.D[1].data(), *d2 = d.D[2].data();
  const T* at = data + centre;
  const std::size_t n = d.Elements.size();
  const Float8 zero = {}, one = zero + 1.0f;
  Double4 x0 = {}, x1 = {}, y0 = {}, y1 = {}, z0 = {}, z1 = {}; // lanes 0-3 and 4-7 per axis
  for (std::size_t t = 0; t < n; t += L)
  {
    // The reads are a gather: no vector instruction gathers 8- or 16-bit elements.
    Float8 v;
    for (std::size_t l = 0; l < L; ++l)
    {
      if constexpr (Table)
      {
        v[l] = table[static_cast<unsigned char>(at[e[t + l]])];
      }
      else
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
    const Double4 low = { v[0], v[1], v[2], v[3] }, high = { v[4], v[5], v[6], v[7] };
    x0 += *reinterpret_cast<const Weights4*>(d0 + t) * low;
    x1 += *reinterpret_cast<const Weights4*>(d0 + t + 4) * high;
    y0 += *reinterpret_cast<const Weights4*>(d1 + t) * low;
    y1 += *reinterpret_cast<const Weights4*>(d1 + t + 4) * high;
    z0 += *reinterpret_cast<const Weights4*>(d2 + t) * low;
    z1 += *reinterpret_cast<const Weights4*>(d2 + t + 4) * high;
  }
  const auto total = [](const Double4& a, const Double4& b)
  {
    const Double4 h = a + b;
    return (h[0] + h[1]) + (h[2] + h[3]);
  };
  return Vec3(total(x0, x1), total(y0, y1), total(z0, z1));
}

} // namespace

#define CONFOCAL_DERIVATIVE_SUM(T)                                                                 \
  CONFOCAL_DERIVATIVE_CLONES Vec3 HanningDerivativeSum(                                            \
    const HanningDerivative& d, const T* data, std::ptrdiff_t centre, const ValueScale& scale)     \
  {                                                                                                \
    return Sum<false>(d, data, centre, nullptr, scale);                                            \
  }
#define CONFOCAL_DERIVATIVE_TABLE_SUM(T)                                                           \
  CONFOCAL_DERIVATIVE_CLONES Vec3 HanningDerivativeSum(                                            \
    const HanningDerivative& d, const T* data, std::ptrdiff_t centre, const float* table)          \
  {                                                                                                \
    return Sum<true>(d, data, centre, table, ValueScale());                                        \
  }

CONFOCAL_DERIVATIVE_TABLE_SUM(unsigned char)
CONFOCAL_DERIVATIVE_TABLE_SUM(signed char)
CONFOCAL_DERIVATIVE_SUM(unsigned char)
CONFOCAL_DERIVATIVE_SUM(signed char)
CONFOCAL_DERIVATIVE_SUM(unsigned short)
CONFOCAL_DERIVATIVE_SUM(short)
CONFOCAL_DERIVATIVE_SUM(float)
CONFOCAL_DERIVATIVE_SUM(double)

#undef CONFOCAL_DERIVATIVE_SUM
#undef CONFOCAL_DERIVATIVE_TABLE_SUM

} // namespace confocal::rendering

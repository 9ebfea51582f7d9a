/**
 * @file confocalHanningSums.h
 * @brief The exact path's inner sums over a window (eq. 14-16), in lanes: the weighted sum of a
 * channel's normalised values over the window's taps, and the filtered gradient with eq. 13's
 * central differences folded into the window: the gradient of the weighted mean at voxel P is
 * sum_o D_a(o) v(P + o) with D_a(o) = (w(o - e_a) - w(o + e_a)) / 2, one read per voxel of the
 * window's support (grown by one voxel) instead of six per tap.
 *
 * The sums run in double, in HanningLaneWeights::Lanes interleaved partial sums added in a fixed
 * order at the end, so the version compiled for AVX2 (chosen at load time with GCC on x86-64)
 * gives the bits of the plain one. VTK-free.
 */
#ifndef confocalHanningSums_h
#define confocalHanningSums_h

#include "confocalVec3.h"
#include "confocalVolumeSampler.h"

#include <cstddef>
#include <vector>

namespace confocal::rendering
{

/// K weights per voxel of a window, in the order they are summed; the arrays are padded to a
/// multiple of Lanes with zero weights at offset 0.
template <int K>
struct HanningLaneWeights
{
  static constexpr std::size_t Lanes = 8;
  std::vector<std::ptrdiff_t> Elements; ///< offsets in the volume's elements
  std::vector<double> W[K];

  void Clear()
  {
    this->Elements.clear();
    for (auto& w : this->W)
    {
      w.clear();
    }
  }
  void Add(std::ptrdiff_t element, const double w[K])
  {
    this->Elements.push_back(element);
    for (int a = 0; a < K; ++a)
    {
      this->W[a].push_back(w[a]);
    }
  }
  /// Pads with zero weights to a multiple of Lanes (after the last Add).
  void Pad()
  {
    const double zero[K] = {};
    while (this->Elements.size() % Lanes != 0)
    {
      this->Add(0, zero);
    }
  }
};

/// A window's weights (eq. 15).
using HanningValueWeights = HanningLaneWeights<1>;
/// A window's derivative weights D_0, D_1, D_2 (value per index step).
using HanningDerivative = HanningLaneWeights<3>;

///@{
/// sum_o w(o) v(centre + o) over a window, v the normalised value of the element (ValueScale,
/// or a table of the 256 normalised 8-bit values); and the same for the derivative weights.
#define CONFOCAL_HANNING_SUMS(T, How)                                                              \
  double HanningWeightedSum(                                                                       \
    const HanningValueWeights& w, const T* data, std::ptrdiff_t centre, How how);                  \
  Vec3 HanningDerivativeSum(                                                                       \
    const HanningDerivative& d, const T* data, std::ptrdiff_t centre, How how);
CONFOCAL_HANNING_SUMS(unsigned char, const float*)
CONFOCAL_HANNING_SUMS(signed char, const float*)
CONFOCAL_HANNING_SUMS(unsigned char, const ValueScale&)
CONFOCAL_HANNING_SUMS(signed char, const ValueScale&)
CONFOCAL_HANNING_SUMS(unsigned short, const ValueScale&)
CONFOCAL_HANNING_SUMS(short, const ValueScale&)
CONFOCAL_HANNING_SUMS(float, const ValueScale&)
CONFOCAL_HANNING_SUMS(double, const ValueScale&)
#undef CONFOCAL_HANNING_SUMS
///@}

/// How channel c of a view is normalised: through its table when it has one, else its scale;
/// `sum` is called with the one or the other.
template <typename T, typename Sum>
auto HanningViewSum(const VolumeView<T>& view, int c, Sum sum)
{
  if constexpr (HasNormalTable<T>)
  {
    if (view.Table)
    {
      return sum(static_cast<const float*>(view.Table->Values[c]));
    }
  }
  return sum(view.Scales[c]);
}

/// The sums for channel c of a view.
template <typename T>
double HanningWeightedSum(
  const HanningValueWeights& w, const VolumeView<T>& view, std::ptrdiff_t centre, int c)
{
  return HanningViewSum(
    view, c, [&](const auto& how) { return HanningWeightedSum(w, view.Data, centre, how); });
}
template <typename T>
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const VolumeView<T>& view, std::ptrdiff_t centre, int c)
{
  return HanningViewSum(
    view, c, [&](const auto& how) { return HanningDerivativeSum(d, view.Data, centre, how); });
}

} // namespace confocal::rendering

#endif

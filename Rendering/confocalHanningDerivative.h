/**
 * @file confocalHanningDerivative.h
 * @brief Eq. 16's filtered gradient with eq. 13's central differences folded into the window:
 * the gradient of the window's weighted mean at voxel P is sum_o D_a(o) v(P + o) with
 * D_a(o) = (w(o - e_a) - w(o + e_a)) / 2, one read per voxel of the window's support (grown by
 * one voxel) instead of six per tap. The sums run in double, in HanningDerivative::Lanes
 * interleaved partial sums added in a fixed order at the end, so the version compiled for
 * AVX2 (chosen at load time with GCC on x86-64) gives the bits of the plain one.
 * VTK-free.
 */
#ifndef confocalHanningDerivative_h
#define confocalHanningDerivative_h

#include "confocalVec3.h"
#include "confocalVolumeSampler.h"

#include <cstddef>
#include <vector>

namespace confocal::rendering
{

/// The derivative weights of a window, in the order they are summed; the arrays are padded to
/// a multiple of Lanes with zero weights at offset 0.
struct HanningDerivative
{
  static constexpr std::size_t Lanes = 8;
  std::vector<std::ptrdiff_t> Elements; ///< offsets in the volume's elements
  std::vector<double> D[3];             ///< per axis, value per index step

  void Clear()
  {
    this->Elements.clear();
    for (auto& d : this->D)
    {
      d.clear();
    }
  }
  void Add(std::ptrdiff_t element, const double d[3])
  {
    this->Elements.push_back(element);
    for (int a = 0; a < 3; ++a)
    {
      this->D[a].push_back(d[a]);
    }
  }
  /// Pads with zero weights to a multiple of Lanes (after the last Add).
  void Pad()
  {
    const double zero[3] = { 0.0, 0.0, 0.0 };
    while (this->Elements.size() % Lanes != 0)
    {
      this->Add(0, zero);
    }
  }
  bool Empty() const { return this->Elements.empty(); }
};

///@{
/// sum_o D(o) v(centre + o) over the derivative of a window, v the normalised value of the
/// element (ValueScale, or a table of the 256 normalised 8-bit values).
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const unsigned char* data, std::ptrdiff_t centre, const float* table);
Vec3 HanningDerivativeSum(const HanningDerivative& d, const unsigned char* data,
  std::ptrdiff_t centre, const ValueScale& scale);
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const signed char* data, std::ptrdiff_t centre, const float* table);
Vec3 HanningDerivativeSum(const HanningDerivative& d, const signed char* data,
  std::ptrdiff_t centre, const ValueScale& scale);
Vec3 HanningDerivativeSum(const HanningDerivative& d, const unsigned short* data,
  std::ptrdiff_t centre, const ValueScale& scale);
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const short* data, std::ptrdiff_t centre, const ValueScale& scale);
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const float* data, std::ptrdiff_t centre, const ValueScale& scale);
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const double* data, std::ptrdiff_t centre, const ValueScale& scale);
///@}

/// The sum for channel c of a view (its table when it has one).
template <typename T>
Vec3 HanningDerivativeSum(
  const HanningDerivative& d, const VolumeView<T>& view, std::ptrdiff_t centre, int c)
{
  if constexpr (HasNormalTable<T>)
  {
    if (view.Table)
    {
      return HanningDerivativeSum(d, view.Data, centre, view.Table->Values[c]);
    }
  }
  return HanningDerivativeSum(d, view.Data, centre, view.Scales[c]);
}

} // namespace confocal::rendering

#endif

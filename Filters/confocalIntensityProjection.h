/**
 * @file confocalIntensityProjection.h
 * @brief The 2D processing of the paper's Fig. 6: FIP, MIP, SIP and AIP along an axis.
 *
 * A volume of `Components` interleaved channels, x fastest, is reduced along one axis over a
 * slab of indices [SlabBegin, SlabEnd]. The result is a 2D image over the two remaining axes
 * (u, v), u the lower-numbered one, u fastest, with the same interleaved channels:
 * - First (FIP): the first value above the threshold met when walking the column (from the
 *   slab's low end, or from its high end if `FromHighEnd`), 0 if none;
 * - Maximum (MIP): the largest value of the column;
 * - Sum (SIP): the sum of the column, accumulated in 64-bit integers for integer data and in
 *   double for floating-point data, so that it does not overflow;
 * - Average (AIP): the sum divided by the number of slices in the slab.
 *
 * Work is split into ranges of output rows (v), which callers run in parallel. Each output
 * value depends on its column only, so any split gives the same bytes. The loops read whole
 * contiguous rows of the volume, so the cost is one streaming pass over the slab.
 */
#ifndef confocalIntensityProjection_h
#define confocalIntensityProjection_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace confocal
{

enum class ProjectionMode
{
  First,
  Maximum,
  Sum,
  Average
};

/// The geometry of a projection: the volume's shape and what to reduce.
struct ProjectionLayout
{
  std::size_t Dimensions[3] = { 1, 1, 1 }; ///< voxels along x, y, z
  std::size_t Components = 1;              ///< interleaved channels per voxel
  int Axis = 2;                            ///< 0, 1 or 2: the axis reduced
  std::size_t SlabBegin = 0;               ///< first index along Axis, inclusive
  std::size_t SlabEnd = 0;                 ///< last index along Axis, inclusive

  std::size_t SlabLength() const { return this->SlabEnd - this->SlabBegin + 1; }
  /// The remaining axes, u (fastest in the output) then v.
  int AxisU() const { return this->Axis == 0 ? 1 : 0; }
  int AxisV() const { return this->Axis == 2 ? 1 : 2; }
  std::size_t OutputWidth() const { return this->Dimensions[this->AxisU()]; }
  std::size_t OutputHeight() const { return this->Dimensions[this->AxisV()]; }
};

/// The accumulator type of a sum: 64-bit integers for integer data, double otherwise.
template <typename T>
using ProjectionSum = std::conditional_t<std::is_integral<T>::value,
  std::conditional_t<std::is_signed<T>::value, std::int64_t, std::uint64_t>, double>;

/// The output type of each mode: the input type for FIP and MIP, double for SIP and AIP.
template <typename T, ProjectionMode Mode>
using ProjectionOutput =
  std::conditional_t<Mode == ProjectionMode::First || Mode == ProjectionMode::Maximum, T, double>;

namespace detail
{
// Folds `count` contiguous values into the accumulators (one per value).
template <ProjectionMode Mode, typename T, typename A>
inline void FoldRow(const T* row, std::size_t count, A* acc, unsigned char* found, double threshold)
{
  if constexpr (Mode == ProjectionMode::Maximum)
  {
    for (std::size_t k = 0; k < count; ++k)
    {
      acc[k] = std::max(acc[k], static_cast<A>(row[k]));
    }
  }
  else if constexpr (Mode == ProjectionMode::First)
  {
    for (std::size_t k = 0; k < count; ++k)
    {
      if (!found[k] && static_cast<double>(row[k]) > threshold)
      {
        acc[k] = static_cast<A>(row[k]);
        found[k] = 1;
      }
    }
  }
  else
  {
    for (std::size_t k = 0; k < count; ++k)
    {
      acc[k] += static_cast<A>(row[k]);
    }
  }
}

template <ProjectionMode Mode, typename T>
using Accumulator =
  std::conditional_t<Mode == ProjectionMode::Sum || Mode == ProjectionMode::Average,
    ProjectionSum<T>, T>;

template <ProjectionMode Mode, typename T>
inline Accumulator<Mode, T> InitialValue()
{
  if constexpr (Mode == ProjectionMode::Maximum)
  {
    return std::numeric_limits<T>::lowest();
  }
  else
  {
    return Accumulator<Mode, T>(0);
  }
}
} // namespace detail

/**
 * Projects output rows [vBegin, vEnd) of `layout` from `volume` into `output`, which holds
 * OutputWidth() * OutputHeight() * Components values of ProjectionOutput<T, Mode>.
 * `threshold` is used by FIP only: values strictly above it count as hits (compared in double,
 * which holds every value of the supported types exactly).
 */
template <ProjectionMode Mode, typename T>
void ProjectRows(const T* volume, const ProjectionLayout& layout, double threshold,
  bool fromHighEnd, ProjectionOutput<T, Mode>* output, std::size_t vBegin, std::size_t vEnd)
{
  using A = detail::Accumulator<Mode, T>;
  const std::size_t nx = layout.Dimensions[0];
  const std::size_t ny = layout.Dimensions[1];
  const std::size_t nc = layout.Components;
  const std::size_t rowValues = layout.OutputWidth() * nc;
  const std::size_t slab = layout.SlabLength();

  std::vector<A> acc(rowValues);
  std::vector<unsigned char> found(Mode == ProjectionMode::First ? rowValues : 0);
  // The slab indices in walking order (FIP depends on it; the other modes do not).
  auto sliceAt = [&](std::size_t step)
  { return fromHighEnd ? layout.SlabEnd - step : layout.SlabBegin + step; };

  for (std::size_t v = vBegin; v < vEnd; ++v)
  {
    std::fill(acc.begin(), acc.end(), detail::InitialValue<Mode, T>());
    std::fill(found.begin(), found.end(), static_cast<unsigned char>(0));
    if (layout.Axis == 0)
    {
      // Columns run along rows of the volume: reduce each row (y = u, z = v) over x.
      for (std::size_t y = 0; y < ny; ++y)
      {
        const T* row = volume + (v * ny + y) * nx * nc;
        for (std::size_t step = 0; step < slab; ++step)
        {
          detail::FoldRow<Mode>(row + sliceAt(step) * nc, nc, acc.data() + y * nc,
            found.empty() ? nullptr : found.data() + y * nc, threshold);
        }
      }
    }
    else
    {
      // Columns cross rows of the volume: fold whole rows (x = u) into the accumulators.
      for (std::size_t step = 0; step < slab; ++step)
      {
        const std::size_t w = sliceAt(step);
        const std::size_t y = layout.Axis == 1 ? w : v;
        const std::size_t z = layout.Axis == 1 ? v : w;
        detail::FoldRow<Mode>(volume + (z * ny + y) * nx * nc, rowValues, acc.data(),
          found.empty() ? nullptr : found.data(), threshold);
      }
    }

    ProjectionOutput<T, Mode>* out = output + v * rowValues;
    for (std::size_t k = 0; k < rowValues; ++k)
    {
      if constexpr (Mode == ProjectionMode::Average)
      {
        out[k] = static_cast<double>(acc[k]) / static_cast<double>(slab);
      }
      else
      {
        out[k] = static_cast<ProjectionOutput<T, Mode>>(acc[k]);
      }
    }
  }
}

} // namespace confocal

#endif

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

namespace confocal::filters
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

/// The accumulator of a sum that can never overflow: 64-bit integers for integer data, double
/// otherwise.
template <typename T>
using ProjectionSum = std::conditional_t<std::is_integral<T>::value,
  std::conditional_t<std::is_signed<T>::value, std::int64_t, std::uint64_t>, double>;

/// Whether `slabLength` values of type T always sum without overflow in the integer type N.
/// Narrow accumulators let the compiler vectorise the widening additions with fewer bytes
/// (16 bits for 8-bit data over at most 257 slices, 32 bits for 16-bit data over 65537).
template <typename T, typename N>
constexpr bool SumFitsIn(std::size_t slabLength)
{
  if constexpr (std::is_integral<T>::value && sizeof(T) < sizeof(N) &&
    std::is_signed<T>::value == std::is_signed<N>::value)
  {
    const auto largest = static_cast<std::uint64_t>(std::max<std::int64_t>(
      std::numeric_limits<T>::max(), -std::int64_t(std::numeric_limits<T>::lowest())));
    return slabLength * largest <= static_cast<std::uint64_t>(std::numeric_limits<N>::max());
  }
  else
  {
    return false;
  }
}

/// The output type of each mode: the input type for FIP and MIP, double for SIP and AIP.
template <typename T, ProjectionMode Mode>
using ProjectionOutput =
  std::conditional_t<Mode == ProjectionMode::First || Mode == ProjectionMode::Maximum, T, double>;

namespace detail
{
// Folds `count` contiguous values into as many accumulators; for FIP returns the number of
// new hits.
template <ProjectionMode Mode, typename T, typename A>
inline std::size_t FoldRow(
  const T* row, std::size_t count, A* acc, unsigned char* found, double threshold)
{
  std::size_t hits = 0;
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
        ++hits;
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
  return hits;
}

// Reduces the values row[0], row[stride], ... (`count` of them, in walking order).
template <ProjectionMode Mode, typename T, typename A>
inline A ReduceStrided(const T* row, std::ptrdiff_t stride, std::size_t count, double threshold)
{
  if constexpr (Mode == ProjectionMode::Maximum)
  {
    A result = std::numeric_limits<A>::lowest();
    for (std::size_t i = 0; i < count; ++i)
    {
      result = std::max(result, static_cast<A>(row[static_cast<std::ptrdiff_t>(i) * stride]));
    }
    return result;
  }
  else if constexpr (Mode == ProjectionMode::First)
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      const T value = row[static_cast<std::ptrdiff_t>(i) * stride];
      if (static_cast<double>(value) > threshold)
      {
        return static_cast<A>(value);
      }
    }
    return A(0);
  }
  else
  {
    A result = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
      result += static_cast<A>(row[static_cast<std::ptrdiff_t>(i) * stride]);
    }
    return result;
  }
}
} // namespace detail

/**
 * Projects output rows [vBegin, vEnd) of `layout` from `volume` into `output`, which holds
 * OutputWidth() * OutputHeight() * Components values of ProjectionOutput<T, Mode>.
 * `threshold` is used by FIP only: values strictly above it count as hits (compared in double,
 * which holds every value of the supported types exactly). `A` is the accumulator: T for FIP
 * and MIP; for SIP and AIP ProjectionSum<T>, or a narrower integer N where SumFitsIn<T, N>(slab
 * length).
 */
template <ProjectionMode Mode, typename T, typename A>
void ProjectRows(const T* volume, const ProjectionLayout& layout, double threshold,
  bool fromHighEnd, ProjectionOutput<T, Mode>* output, std::size_t vBegin, std::size_t vEnd)
{
  const std::size_t nx = layout.Dimensions[0];
  const std::size_t ny = layout.Dimensions[1];
  const std::size_t nc = layout.Components;
  const std::size_t rowValues = layout.OutputWidth() * nc;
  const std::size_t slab = layout.SlabLength();
  const A initial = Mode == ProjectionMode::Maximum ? std::numeric_limits<A>::lowest() : A(0);
  auto store = [&](ProjectionOutput<T, Mode>* out, A value)
  {
    if constexpr (Mode == ProjectionMode::Average)
    {
      *out = static_cast<double>(value) / static_cast<double>(slab);
    }
    else
    {
      *out = static_cast<ProjectionOutput<T, Mode>>(value);
    }
  };

  if (layout.Axis == 0 && Mode == ProjectionMode::First)
  {
    // Columns run along rows of the volume and FIP depends on the walking order: walk each
    // channel of each row (y = u, z = v) and stop at its first hit.
    const std::size_t first = fromHighEnd ? layout.SlabEnd : layout.SlabBegin;
    const std::ptrdiff_t stride =
      fromHighEnd ? -static_cast<std::ptrdiff_t>(nc) : static_cast<std::ptrdiff_t>(nc);
    for (std::size_t v = vBegin; v < vEnd; ++v)
    {
      for (std::size_t y = 0; y < ny; ++y)
      {
        const T* row = volume + ((v * ny + y) * nx + first) * nc;
        for (std::size_t c = 0; c < nc; ++c)
        {
          store(output + (v * ny + y) * nc + c,
            detail::ReduceStrided<Mode, T, A>(row + c, stride, slab, threshold));
        }
      }
    }
    return;
  }
  if (layout.Axis == 0)
  {
    // MIP, SIP, AIP along rows of the volume: the order does not matter, so fold each row's
    // interleaved channels in chunks of 32 voxels into 32 * nc lanes (a contiguous, vectorised
    // loop), then reduce the lanes of each channel.
    const std::size_t lanes = 32 * nc;
    const std::size_t values = slab * nc;
    const std::size_t whole = values / lanes * lanes;
    std::vector<A> lane(lanes);
    for (std::size_t v = vBegin; v < vEnd; ++v)
    {
      for (std::size_t y = 0; y < ny; ++y)
      {
        const T* row = volume + ((v * ny + y) * nx + layout.SlabBegin) * nc;
        std::fill(lane.begin(), lane.end(), initial);
        for (std::size_t offset = 0; offset < whole; offset += lanes)
        {
          detail::FoldRow<Mode>(row + offset, lanes, lane.data(), nullptr, threshold);
        }
        detail::FoldRow<Mode>(row + whole, values - whole, lane.data(), nullptr, threshold);
        for (std::size_t c = 0; c < nc; ++c)
        {
          A result = lane[c];
          for (std::size_t k = c + nc; k < lanes; k += nc)
          {
            result = Mode == ProjectionMode::Maximum ? std::max(result, lane[k]) : result + lane[k];
          }
          store(output + (v * ny + y) * nc + c, result);
        }
      }
    }
    return;
  }

  // Columns cross rows of the volume: fold whole rows (x = u) into a row of accumulators.
  std::vector<A> acc(rowValues);
  std::vector<unsigned char> found(Mode == ProjectionMode::First ? rowValues : 0);
  for (std::size_t v = vBegin; v < vEnd; ++v)
  {
    std::fill(acc.begin(), acc.end(), initial);
    std::fill(found.begin(), found.end(), static_cast<unsigned char>(0));
    std::size_t hits = 0;
    for (std::size_t step = 0; step < slab; ++step)
    {
      const std::size_t w = fromHighEnd ? layout.SlabEnd - step : layout.SlabBegin + step;
      const std::size_t y = layout.Axis == 1 ? w : v;
      const std::size_t z = layout.Axis == 1 ? v : w;
      hits += detail::FoldRow<Mode>(
        volume + (z * ny + y) * nx * nc, rowValues, acc.data(), found.data(), threshold);
      if (Mode == ProjectionMode::First && hits == rowValues)
      {
        break; // every column of this row has its first hit
      }
    }
    for (std::size_t k = 0; k < rowValues; ++k)
    {
      store(output + v * rowValues + k, acc[k]);
    }
  }
}

} // namespace confocal::filters

#endif

/**
 * The value range of every channel of an interleaved stack in one pass: the smallest and largest
 * finite value per channel (NaN and infinities of float data left out), or an empty range
 * (+inf, -inf) for a channel without finite values. VTK-free; vtkConfocalChannelRanges is its
 * adapter for vtkDataArray. The pass is cut into fixed chunks whose ranges are merged in order,
 * so any number of threads gives the same answer (min and max do not depend on the order anyway).
 */
#ifndef confocalChannelRanges_h
#define confocalChannelRanges_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace confocal
{

/// Whether a voxel value counts for the range (NaN and infinities do not).
template <typename T>
inline bool CountsForRange(T x)
{
  if constexpr (std::is_floating_point<T>::value)
  {
    return x >= std::numeric_limits<T>::lowest() && x <= std::numeric_limits<T>::max();
  }
  else
  {
    (void)x;
    return true;
  }
}

/// The extremes of C consecutive channels of `tuples` tuples `stride` values apart, C known at
/// compile time so that they stay in registers (a loop over a run-time channel count took
/// 2.4 ns per 8-bit value); false when no value counts.
template <typename T, int C>
bool ChannelExtremes(const T* v, std::int64_t tuples, int stride, T low[C], T high[C])
{
  T lo[C], hi[C];
  for (int c = 0; c < C; ++c)
  {
    lo[c] = std::numeric_limits<T>::max();
    hi[c] = std::numeric_limits<T>::lowest();
  }
  bool any = false;
  std::int64_t t = 0;
  if (stride == C)
  {
    // Contiguous tuples: element-wise extremes over blocks of L tuples, which the compiler
    // vectorises (C L values a block; value i of a block belongs to channel i % C).
    constexpr int L = static_cast<int>(64 / sizeof(T));
    T blockLow[C * L], blockHigh[C * L];
    bool counted[C * L];
    std::fill(blockLow, blockLow + C * L, std::numeric_limits<T>::max());
    std::fill(blockHigh, blockHigh + C * L, std::numeric_limits<T>::lowest());
    std::fill(counted, counted + C * L, false);
    for (; t + L <= tuples; t += L, v += C * L)
    {
      for (int i = 0; i < C * L; ++i)
      {
        const T x = v[i];
        const bool counts = CountsForRange(x);
        blockLow[i] = counts && x < blockLow[i] ? x : blockLow[i];
        blockHigh[i] = counts && x > blockHigh[i] ? x : blockHigh[i];
        counted[i] = counted[i] || counts;
      }
    }
    for (int i = 0; i < C * L; ++i)
    {
      lo[i % C] = std::min(lo[i % C], blockLow[i]);
      hi[i % C] = std::max(hi[i % C], blockHigh[i]);
      any = any || counted[i];
    }
  }
  for (; t < tuples; ++t, v += stride)
  {
    for (int c = 0; c < C; ++c)
    {
      const T x = v[c];
      const bool counts = CountsForRange(x);
      lo[c] = counts && x < lo[c] ? x : lo[c];
      hi[c] = counts && x > hi[c] ? x : hi[c];
      any = any || counts;
    }
  }
  std::copy(lo, lo + C, low);
  std::copy(hi, hi + C, high);
  return any;
}

/// Merges the extremes of C channels from `first` on into `ranges`.
template <typename T, int C>
void MergeChannelExtremes(const T* v, std::int64_t tuples, int stride, int first, double* ranges)
{
  T low[C], high[C];
  if (!ChannelExtremes<T, C>(v + first, tuples, stride, low, high))
  {
    return;
  }
  for (int c = 0; c < C; ++c)
  {
    if (low[c] <= high[c])
    {
      double* range = ranges + 2 * (first + c);
      range[0] = std::min(range[0], static_cast<double>(low[c]));
      range[1] = std::max(range[1], static_cast<double>(high[c]));
    }
  }
}

/// Ranges of the tuples [begin, end) of `values` (`channels` values per tuple), merged into
/// `ranges` (2 per channel: low, high).
template <typename T>
void AccumulateChannelRanges(
  const T* values, std::int64_t begin, std::int64_t end, int channels, double* ranges)
{
  const T* v = values + begin * channels;
  const std::int64_t tuples = end - begin;
  switch (channels)
  {
    case 1:
      MergeChannelExtremes<T, 1>(v, tuples, 1, 0, ranges);
      break;
    case 2:
      MergeChannelExtremes<T, 2>(v, tuples, 2, 0, ranges);
      break;
    case 3:
      MergeChannelExtremes<T, 3>(v, tuples, 3, 0, ranges);
      break;
    case 4:
      MergeChannelExtremes<T, 4>(v, tuples, 4, 0, ranges);
      break;
    default:
      for (int c = 0; c < channels; ++c)
      {
        MergeChannelExtremes<T, 1>(v, tuples, channels, c, ranges);
      }
  }
}

/// Empty ranges (+inf, -inf) for `channels` channels.
inline void ClearChannelRanges(int channels, double* ranges)
{
  for (int c = 0; c < channels; ++c)
  {
    ranges[2 * c] = std::numeric_limits<double>::infinity();
    ranges[2 * c + 1] = -std::numeric_limits<double>::infinity();
  }
}

} // namespace confocal

#endif

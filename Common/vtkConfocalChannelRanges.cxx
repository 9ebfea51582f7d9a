#include "vtkConfocalChannelRanges.h"

#include "confocalChannelRanges.h"

#include "vtkDataArray.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace
{
template <typename T>
void ComputeRanges(const T* values, std::int64_t tuples, int channels, double* ranges)
{
  // Fixed chunks, each range merged in chunk order (the same for any number of threads).
  constexpr std::int64_t chunk = std::int64_t(1) << 20;
  const std::int64_t chunks = (tuples + chunk - 1) / chunk;
  std::vector<double> parts(static_cast<std::size_t>(chunks * 2 * channels));
  for (std::int64_t p = 0; p < chunks; ++p)
  {
    confocal::ClearChannelRanges(channels, parts.data() + p * 2 * channels);
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType p = first; p < last; ++p)
      {
        confocal::AccumulateChannelRanges(values, p * chunk,
          std::min<std::int64_t>(tuples, (p + 1) * chunk), channels,
          parts.data() + p * 2 * channels);
      }
    });
  confocal::ClearChannelRanges(channels, ranges);
  for (std::int64_t p = 0; p < chunks; ++p)
  {
    const double* part = parts.data() + p * 2 * channels;
    for (int c = 0; c < channels; ++c)
    {
      ranges[2 * c] = std::min(ranges[2 * c], part[2 * c]);
      ranges[2 * c + 1] = std::max(ranges[2 * c + 1], part[2 * c + 1]);
    }
  }
}
}

void vtkConfocalChannelRanges::Compute(vtkDataArray* scalars, double* ranges)
{
  const int channels = scalars->GetNumberOfComponents();
  const std::int64_t tuples = scalars->GetNumberOfTuples();
  if (scalars->HasStandardMemoryLayout())
  {
    const void* data = scalars->GetVoidPointer(0);
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(ComputeRanges(static_cast<const VTK_TT*>(data), tuples, channels, ranges);
                       return );
      default:
        break;
    }
  }
  for (int c = 0; c < channels; ++c)
  {
    scalars->GetFiniteRange(ranges + 2 * c, c);
  }
}

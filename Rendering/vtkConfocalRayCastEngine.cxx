#include "vtkConfocalRayCastEngine.h"

#include "vtkConfocalRayCastEngineInternals.h"

#include "confocalPseudocolor.h"

#include "vtkColorTransferFunction.h"
#include "vtkConfocalChannelRanges.h"
#include "vtkConfocalStackMetadata.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace cr = confocal::rendering;

using confocal::rendering::engine::ChannelRangeCache;
using confocal::rendering::engine::ConvertedVolumeCache;
using confocal::rendering::engine::FilteredVolumeCache;
using confocal::rendering::engine::MaxChannels;
using confocal::rendering::engine::VolumeKey;

namespace
{
/// The fast Hanning path in central projection: a brick with a voxel within this many voxel
/// diagonals of the eye is evaluated exactly. The rays through a voxel spread over
/// asin(diagonal / D) about the direction to its centre, a voxel's filtered values are off by
/// that much, and next to the eye the bricks would be refined at nearly every sample (fig18:
/// 0.44 % RMS of the exact picture at 2, 2.9 % at 1, 0.29 % at 3 for 8 % more time;
/// docs/hanning.md).
constexpr double HanningExactDiagonals = 2.0;
} // namespace

namespace confocal::rendering::engine
{
namespace
{
/// The key of this rendering's filtered volume, and the channels it must store.
FilteredVolumeKey FilteredKeyOf(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip,
  const FilteredVolumeCache& cache, std::uint8_t& channels)
{
  FilteredVolumeKey key;
  key.Voxels = VolumeKey::Of(volume);
  key.Geometry = volume.Geometry;
  std::copy(scales, scales + MaxChannels, key.Scales);
  cr::FilterDirections& d = key.Directions;
  d.N = s.Hanning.N;
  d.Radius = s.Hanning.Radius;
  d.Units = s.Hanning.Units;
  d.Metric = confocal::filters::HanningMetric::Make(
    d.Units, volume.Geometry.IndexToWorld, volume.Geometry.WorldToIndex);
  d.Parallel = camera.IsParallel();
  if (d.Parallel)
  {
    d.Direction = camera.GetForward();
  }
  else
  {
    d.Eye = camera.GetEye();
    d.Tolerance = fastTolerance;
    // A voxel sample is within half a diagonal of its ray, a trilinear corner within one (and a
    // Bresenham voxel clamped at a face within one): one diagonal for all.
    d.Reach = cr::VoxelDiagonal(volume.Geometry);
    d.ExactDistance = HanningExactDiagonals * d.Reach;
  }
  const cr::BlockLayout layout = cr::FilteredVolume::LayoutOf(volume.Geometry);
  channels = cr::ContributingChannels(skip, layout.Dims[0] * layout.Dims[1] * layout.Dims[2], s);
  if (keepDirections && cache.Valid && cache.Key.Directions.Parallel == d.Parallel)
  {
    key.Directions = cache.Key.Directions; // (a preview: the earlier directions will do)
  }
  return key;
}
} // namespace

bool FilteredVolumeServes(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip,
  const FilteredVolumeCache& cache)
{
  std::uint8_t channels = 0;
  const FilteredVolumeKey key =
    FilteredKeyOf(volume, camera, s, scales, fastTolerance, keepDirections, skip, cache, channels);
  return cache.Valid && cache.Key == key && (channels & ~cache.Store.GetStoredMask()) == 0;
}

/// Makes the cache's filtered volume the one of this rendering: kept when its key is the same
/// and it stores every channel that can contribute, else started again (bricks are then
/// computed as the rays need them).
void UpdateFilteredVolume(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip, FilteredVolumeCache& cache)
{
  std::uint8_t channels = 0;
  const FilteredVolumeKey key =
    FilteredKeyOf(volume, camera, s, scales, fastTolerance, keepDirections, skip, cache, channels);
  cr::FilteredVolume& store = cache.Store;
  const bool same = cache.Valid && cache.Key == key;
  if (!same || (channels & ~store.GetStoredMask()) != 0)
  {
    const std::uint8_t stored =
      static_cast<std::uint8_t>(channels | (same ? store.GetStoredMask() : 0));
    cache.Valid = true;
    cache.Key = key;
    store.Reset(cache.Key.Geometry, s.Channels, stored, cache.Key.Directions);
    ++cache.Starts;
  }
}
} // namespace confocal::rendering::engine

//------------------------------------------------------------------------------
vtkConfocalRayCastEngine::vtkConfocalRayCastEngine()
  : Caches(new Internals)
{
}

vtkConfocalRayCastEngine::~vtkConfocalRayCastEngine() = default;

std::string vtkConfocalRayCastEngine::ImageGeometry(vtkImageData* image, cr::VolumeGeometry& g)
{
  int dims[3], extent[6];
  image->GetDimensions(dims);
  image->GetExtent(extent);
  double first[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
  return cr::VolumeGeometry::Make(
    dims, first, image->GetSpacing(), image->GetDirectionMatrix()->GetData(), g);
}

std::string vtkConfocalRayCastEngine::DescribeVolume(
  vtkImageData* image, vtkDataArray* scalars, Volume& volume)
{
  if (!image || image->GetNumberOfPoints() < 1)
  {
    return "the input has no voxels";
  }
  if (!scalars)
  {
    return "the input has no point scalars (array to process)";
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels < 1 || channels > MaxChannels)
  {
    std::ostringstream message;
    message << "the scalars \"" << (scalars->GetName() ? scalars->GetName() : "") << "\" have "
            << channels << " components (1 to " << MaxChannels << " channels are supported)";
    return message.str();
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints() ||
    !scalars->HasStandardMemoryLayout())
  {
    return "the scalars are not one contiguous tuple per point";
  }
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(break);
    default:
      return std::string("the scalar type ") + scalars->GetDataTypeAsString() + " is not supported";
  }
  volume.Image = image;
  volume.Scalars = scalars;
  volume.Channels = channels;
  return ImageGeometry(image, volume.Geometry);
}

int vtkConfocalRayCastEngine::GhostLevels(const cr::RenderSettings& s)
{
  const bool cells =
    s.Traversal == cr::TraversalMethod::Trilinear || (s.Hanning.Active() && s.Hanning.Interpolate);
  return (cells ? 1 : 0) + (s.Hanning.Active() ? s.Hanning.N : 0) +
    (s.Shade && s.IsCompositing() ? 1 : 0);
}

std::string vtkConfocalRayCastEngine::SetPiece(
  Volume& volume, const int ownExtent[6], const int wholeExtent[6])
{
  int extent[6];
  volume.Image->GetExtent(extent);
  int ownLo[3], ownHi[3], wholeLo[3], wholeHi[3];
  for (int a = 0; a < 3; ++a)
  {
    ownLo[a] = ownExtent[2 * a] - extent[2 * a];
    ownHi[a] = ownExtent[2 * a + 1] - extent[2 * a];
    wholeLo[a] = wholeExtent[2 * a] - extent[2 * a];
    wholeHi[a] = wholeExtent[2 * a + 1] - extent[2 * a];
  }
  return volume.Geometry.SetPiece(ownLo, ownHi, wholeLo, wholeHi);
}

void vtkConfocalRayCastEngine::AutomaticRange(double range[2])
{
  if (!(range[0] <= range[1]))
  {
    range[0] = 0.0;
    range[1] = 1.0;
  }
  else if (range[1] == range[0] && range[1] > 0.0)
  {
    range[0] = 0.0;
  }
}

void vtkConfocalRayCastEngine::AutomaticRanges(const Volume& volume, double* ranges)
{
  ChannelRangeCache& cache = this->Caches->Ranges;
  const VolumeKey key = VolumeKey::Of(volume);
  if (!cache.Valid || !(cache.Key == key))
  {
    std::vector<double> all(2 * static_cast<std::size_t>(volume.Scalars->GetNumberOfComponents()));
    vtkConfocalChannelRanges::Compute(volume.Scalars, all.data());
    for (int c = 0; c < volume.Channels; ++c)
    {
      AutomaticRange(all.data() + 2 * c);
    }
    std::copy(all.begin(), all.begin() + 2 * volume.Channels, cache.Ranges);
    cache.Key = key;
    cache.Valid = true;
  }
  std::copy(cache.Ranges, cache.Ranges + 2 * volume.Channels, ranges);
}

void vtkConfocalRayCastEngine::ChooseChannelColors(
  vtkImageData* image, int channels, const bool set[], const cr::Rgb colours[], cr::Rgb chosen[])
{
  const std::vector<std::array<double, 3>> stack =
    vtkConfocalStackMetadata::ChannelColorsFor(image, channels);
  const std::vector<cr::Rgb> defaults = cr::DefaultChannelColors(channels);
  for (int c = 0; c < channels; ++c)
  {
    const std::size_t k = static_cast<std::size_t>(c);
    if (set[c])
    {
      chosen[c] = colours[c];
    }
    else if (!std::isnan(stack[k][0]))
    {
      const auto& rgb = stack[k];
      chosen[c] = { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
        static_cast<float>(rgb[2]) };
    }
    else
    {
      chosen[c] = defaults[k];
    }
  }
}

void vtkConfocalRayCastEngine::FillTransferTable(cr::TransferTable& table,
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color, double low, double high,
  double unitDistance)
{
  constexpr int n = cr::TransferTable::Size;
  std::vector<float> values(3 * n);
  if (opacity)
  {
    opacity->GetTable(low, high, n, values.data());
    if (unitDistance != 1.0 && unitDistance > 0.0)
    {
      for (int i = 0; i < n; ++i)
      {
        float& alpha = values[static_cast<std::size_t>(i)];
        const double a = std::min(std::max(static_cast<double>(alpha), 0.0), 1.0);
        alpha = a < 1.0 ? static_cast<float>(-std::expm1(std::log1p(-a) / unitDistance)) : 1.0f;
      }
    }
  }
  else
  {
    for (int i = 0; i < n; ++i)
    {
      values[static_cast<std::size_t>(i)] = static_cast<float>(i) / (n - 1);
    }
  }
  table.SetOpacity(values.data());
  if (color)
  {
    color->GetTable(low, high, n, values.data());
    table.SetColor(values.data());
  }
  else
  {
    table.SetColor(nullptr);
  }
}

bool vtkConfocalRayCastEngine::Render(const Volume& volume, const cr::RayCamera& camera,
  const cr::RenderSettings& settings, const cr::ValueScale scales[], double fastTolerance,
  const cr::RenderTarget& target, const RenderControl& control)
{
  Internals& caches = *this->Caches;
  caches.FilteredMemoryLimit = this->FilteredMemoryLimit;
  auto render = [&](const auto* voxels)
  {
    return caches.Render(voxels, volume, camera, settings, scales, fastTolerance,
      this->KeepFilterDirections, target, control);
  };
  const void* voxels = volume.Scalars->GetVoidPointer(0);
  // The kernels are compiled for the types of microscope data (8 and 16 bits, float) and double;
  // other types are rendered from a copy as double, exact for every integer up to 2^53. Each
  // type the kernels know adds every traversal, filter and mode to the build.
  switch (volume.Scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      return render(static_cast<const unsigned char*>(voxels));
    case VTK_SIGNED_CHAR:
      return render(static_cast<const signed char*>(voxels));
    case VTK_UNSIGNED_SHORT:
      return render(static_cast<const unsigned short*>(voxels));
    case VTK_SHORT:
      return render(static_cast<const short*>(voxels));
    case VTK_FLOAT:
      return render(static_cast<const float*>(voxels));
    case VTK_DOUBLE:
      return render(static_cast<const double*>(voxels));
    default:
      break;
  }
  ConvertedVolumeCache& converted = caches.Converted;
  const VolumeKey key = VolumeKey::Of(volume);
  if (!converted.Valid || !(converted.Key == key))
  {
    const std::size_t n = static_cast<std::size_t>(volume.Scalars->GetNumberOfValues());
    converted.Values.resize(n);
    double* out = converted.Values.data();
    switch (volume.Scalars->GetDataType())
    {
      vtkTemplateMacro(std::copy_n(static_cast<const VTK_TT*>(voxels), n, out));
      default:
        return false; // (DescribeVolume refuses other types)
    }
    converted.Valid = true;
    converted.Key = key;
  }
  return render(static_cast<const double*>(converted.Values.data()));
}

std::size_t vtkConfocalRayCastEngine::GetFilteredVolumeBytes() const
{
  const FilteredVolumeCache& cache = this->Caches->Filtered;
  return cache.Valid ? cache.Store.GetBytes() : 0;
}

bool vtkConfocalRayCastEngine::GetLastFilterWasFast() const
{
  return this->Caches->UsedFast;
}

cr::FilterWork vtkConfocalRayCastEngine::GetLastFilterWork() const
{
  return this->Caches->LastWork;
}

int vtkConfocalRayCastEngine::GetNumberOfBlockGridBuilds() const
{
  return this->Caches->Grid.Builds;
}

int vtkConfocalRayCastEngine::GetNumberOfFilteredVolumeStarts() const
{
  return this->Caches->Filtered.Starts;
}

int vtkConfocalRayCastEngine::GetNumberOfFilteredBricks() const
{
  const FilteredVolumeCache& cache = this->Caches->Filtered;
  return cache.Valid ? cache.Store.GetNumberOfBricks() : 0;
}

double vtkConfocalRayCastEngine::GetFastErrorBound() const
{
  const FilteredVolumeCache& cache = this->Caches->Filtered;
  return cache.Valid ? cache.Store.GetErrorBound() : 0.0;
}

void vtkConfocalRayCastEngine::ReleaseFilteredVolume()
{
  FilteredVolumeCache& cache = this->Caches->Filtered;
  cache.Valid = false;
  cache.Store.Release();
}

void vtkConfocalRayCastEngine::ReleaseCaches()
{
  this->Caches = std::unique_ptr<Internals>(new Internals);
}

std::size_t vtkConfocalRayCastEngine::GetNumberOfFreedFilteredBricks() const
{
  const FilteredVolumeCache& cache = this->Caches->Filtered;
  return cache.Valid ? cache.Store.GetNumberOfFreedBricks() : 0;
}

#include "vtkConfocalRayCastEngine.h"

#include "confocalBlockGrid.h"
#include "confocalFilteredVolume.h"
#include "confocalRayCaster.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace cr = confocal::rendering;

namespace
{
constexpr int MaxChannels = cr::MaxChannels;

/// Rows of image tiles: one vtkSMPTools::For per band of TileSize rows, BandDone between bands.
constexpr int TileSize = 16;
/// Voxels around the volume within which an eye makes the fast Hanning path fall back to exact.
constexpr double HanningBrickMargin = 16.0;

/// What identifies the voxels a cache was built from.
struct VolumeKey
{
  const void* Data = nullptr;
  vtkMTimeType ImageTime = 0;
  vtkMTimeType ArrayTime = 0;
  int Type = -1;
  int Channels = 0;
  int Dims[3] = { 0, 0, 0 };

  static VolumeKey Of(const vtkConfocalRayCastEngine::Volume& volume)
  {
    VolumeKey key;
    key.Data = volume.Scalars->GetVoidPointer(0);
    key.ImageTime = volume.Image->GetMTime();
    key.ArrayTime = volume.Scalars->GetMTime();
    key.Type = volume.Scalars->GetDataType();
    key.Channels = volume.Channels;
    std::copy(volume.Geometry.Dims, volume.Geometry.Dims + 3, key.Dims);
    return key;
  }
  bool operator==(const VolumeKey& o) const
  {
    return this->Data == o.Data && this->ImageTime == o.ImageTime &&
      this->ArrayTime == o.ArrayTime && this->Type == o.Type && this->Channels == o.Channels &&
      std::equal(this->Dims, this->Dims + 3, o.Dims);
  }
};

/// The block grid of the last input, kept until the input (or the filter's apron) changes.
struct BlockGridCache
{
  cr::BlockGrid Grid;
  bool Valid = false;
  VolumeKey Key;
  int Apron = 0;
};

/// What the fast path's bricks depend on besides the voxels: the geometry, n, r, the value
/// scales, the directions (the view direction in parallel projection; the eye, the tolerance
/// and the traversal's reach in central projection).
struct FilteredVolumeKey
{
  VolumeKey Voxels;
  cr::VolumeGeometry Geometry;
  cr::FilterDirections Directions;
  cr::ValueScale Scales[MaxChannels];

  bool operator==(const FilteredVolumeKey& o) const
  {
    auto same = [](const confocal::Vec3& a, const confocal::Vec3& b) { return a == b; };
    const cr::FilterDirections &d = this->Directions, &e = o.Directions;
    bool equal = this->Voxels == o.Voxels && same(this->Geometry.Origin, o.Geometry.Origin) &&
      d.N == e.N && d.Radius == e.Radius && d.Units == e.Units && d.Parallel == e.Parallel &&
      (d.Parallel ? same(d.Direction, e.Direction)
                  : same(d.Eye, e.Eye) && d.Tolerance == e.Tolerance && d.Reach == e.Reach);
    for (int a = 0; a < 3 && equal; ++a)
    {
      for (int b = 0; b < 3 && equal; ++b)
      {
        equal = this->Geometry.IndexToWorld[a][b] == o.Geometry.IndexToWorld[a][b];
      }
    }
    for (int c = 0; c < this->Voxels.Channels && equal; ++c)
    {
      equal = this->Scales[c].Low == o.Scales[c].Low && this->Scales[c].Scale == o.Scales[c].Scale;
    }
    return equal;
  }
};

/// The fast path's filtered volume, kept until its key changes; bricks a later rendering needs
/// are added, a channel it needs is a reason to start again.
struct FilteredVolumeCache
{
  bool Valid = false;
  FilteredVolumeKey Key;
  cr::FilteredVolume Store;
};

/// Renders the tiles of one band of rows; an abort is seen after at most one row of a tile.
template <typename T>
struct TileWorker
{
  const cr::RayCaster<T>& Caster;
  const cr::RenderTarget& Target;
  const std::function<bool()>& PollAbort;
  int TilesX = 1;
  int Y0 = 0;
  int Y1 = 0;
  vtkSMPThreadLocal<cr::RayScratch> Scratch;

  TileWorker(const cr::RayCaster<T>& caster, const cr::RenderTarget& target,
    const std::function<bool()>& pollAbort)
    : Caster(caster)
    , Target(target)
    , PollAbort(pollAbort)
  {
    this->TilesX = (target.Width + TileSize - 1) / TileSize;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    cr::RayScratch& scratch = this->Scratch.Local();
    for (vtkIdType tile = begin; tile < end; ++tile)
    {
      const int x0 = static_cast<int>(tile) * TileSize;
      const int x1 = std::min(x0 + TileSize, this->Target.Width);
      // Row by row, so that an abort is seen after at most 16 rays (slow scenes, such as the
      // exact Hanning filter, take milliseconds per ray).
      for (int y = this->Y0; y < this->Y1; ++y)
      {
        if (this->PollAbort && this->PollAbort())
        {
          return;
        }
        this->Caster.RenderTile(x0, x1, y, y + 1, this->Target, scratch);
      }
    }
  }
};

/// Builds layers of the block grid while not aborted.
template <typename T>
struct GridBuilder
{
  cr::BlockGrid& Grid;
  const T* Data;
  const std::ptrdiff_t* Inc;
  const std::function<bool()>& PollAbort;
  void operator()(vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType layer = begin; layer < end && !(this->PollAbort && this->PollAbort()); ++layer)
    {
      this->Grid.Build(this->Data, this->Inc, static_cast<int>(layer), static_cast<int>(layer + 1));
    }
  }
};

/// Makes the cache's filtered volume the one of this rendering: kept when its key is the same
/// and it stores every channel that can contribute, else started again (bricks are then
/// computed as the rays need them).
void UpdateFilteredVolume(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip, FilteredVolumeCache& cache)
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
  }
  const cr::BlockLayout layout = cr::FilteredVolume::LayoutOf(volume.Geometry);
  const std::uint8_t channels =
    cr::ContributingChannels(skip, layout.Dims[0] * layout.Dims[1] * layout.Dims[2], s);
  cr::FilteredVolume& store = cache.Store;
  if (keepDirections && cache.Valid && cache.Key.Directions.Parallel == d.Parallel)
  {
    key.Directions = cache.Key.Directions; // (a preview: the earlier directions will do)
  }
  const bool same = cache.Valid && cache.Key == key;
  if (!same || (channels & ~store.GetStoredMask()) != 0)
  {
    const std::uint8_t stored =
      static_cast<std::uint8_t>(channels | (same ? store.GetStoredMask() : 0));
    cache.Valid = true;
    cache.Key = key;
    store.Reset(cache.Key.Geometry, s.Channels, stored, cache.Key.Directions);
  }
}
} // namespace

//------------------------------------------------------------------------------
struct vtkConfocalRayCastEngine::Internals
{
  BlockGridCache Grid;
  FilteredVolumeCache Filtered;

  /// Renders with voxels of type T; false when aborted.
  template <typename T>
  bool Render(const T* data, const Volume& volume, const cr::RayCamera& camera,
    const cr::RenderSettings& settings, const cr::ValueScale* scales, double fastTolerance,
    bool keepDirections, const cr::RenderTarget& target, const RenderControl& control);
};

template <typename T>
bool vtkConfocalRayCastEngine::Internals::Render(const T* data, const Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& settings, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::RenderTarget& target,
  const RenderControl& control)
{
  cr::VolumeView<T> view;
  view.Data = data;
  const int nc = volume.Channels;
  view.Inc[0] = nc;
  view.Inc[1] = static_cast<std::ptrdiff_t>(nc) * volume.Geometry.Dims[0];
  view.Inc[2] = view.Inc[1] * volume.Geometry.Dims[1];
  std::copy(volume.Geometry.Dims, volume.Geometry.Dims + 3, view.Dims);
  view.Channels = nc;
  std::copy(scales, scales + MaxChannels, view.Scales);
  cr::NormalTable table; // 8-bit voxels: one table load per normalised read
  if constexpr (cr::HasNormalTable<T>)
  {
    table.Fill<T>(view.Scales, nc);
    view.Table = &table;
  }
  auto aborted = [&control] { return control.PollAbort && control.PollAbort(); };

  // Empty-space skipping over the cached block grid (with an apron of n voxels for the filter,
  // n + 1 when voxel samples interpolate: they read the filtered values of a cell around them).
  const cr::HanningSettings& hanning = settings.Hanning;
  const unsigned interpolated =
    hanning.Active() && hanning.Interpolate && settings.Traversal != cr::TraversalMethod::Trilinear
    ? cr::CoarseAxes(volume.Geometry)
    : 0u;
  const int apron = !hanning.Active() ? 0 : interpolated ? hanning.N + 1 : hanning.N;
  cr::SkipGrid skip;
  if (settings.SkipEmptySpace)
  {
    BlockGridCache& cache = this->Grid;
    const VolumeKey key = VolumeKey::Of(volume);
    if (!(cache.Valid && cache.Key == key && cache.Apron == apron))
    {
      cache.Grid.Allocate(view.Dims, nc, apron);
      GridBuilder<T> builder{ cache.Grid, data, view.Inc, control.PollAbort };
      vtkSMPTools::For(0, cache.Grid.GetLayout().Dims[2], builder);
      cache.Valid = !aborted(); // (an aborted grid misses layers)
      if (!cache.Valid)
      {
        return false;
      }
      cache.Key = key;
      cache.Apron = apron;
    }
    skip.Build(cache.Grid, view.Scales, settings);
  }
  const cr::SkipGrid* skipGrid = settings.SkipEmptySpace ? &skip : nullptr;

  // The neighbourhood filter: the window of the view direction in parallel projection (every
  // ray's), and for the fast path the filtered volume.
  cr::HanningContext context;
  std::vector<double> window;
  if (hanning.Active())
  {
    context.N = hanning.N;
    context.Radius = hanning.Radius;
    context.Metric = confocal::filters::HanningMetric::Make(
      hanning.Units, volume.Geometry.IndexToWorld, volume.Geometry.WorldToIndex);
    context.Axes = interpolated;
    if (camera.IsParallel())
    {
      const int side = 2 * hanning.N + 1;
      window.resize(static_cast<std::size_t>(side * side * side));
      confocal::filters::HanningWindow(
        hanning.N, hanning.Radius, context.Metric, camera.GetForward().V, window.data());
      context.SharedWindow = window.data();
    }
    if (hanning.Fast)
    {
      UpdateFilteredVolume(
        volume, camera, settings, scales, fastTolerance, keepDirections, skipGrid, this->Filtered);
      context.Fast = &this->Filtered.Store;
    }
  }

  const cr::RayCaster<T> caster(view, volume.Geometry, camera, settings, skipGrid, &context);
  TileWorker<T> worker(caster, target, control.PollAbort);
  const int bands = (target.Height + TileSize - 1) / TileSize;
  bool stopped = false;
  for (int band = 0; band < bands && !stopped; ++band)
  {
    worker.Y0 = band * TileSize;
    worker.Y1 = std::min(worker.Y0 + TileSize, target.Height);
    vtkSMPTools::For(0, worker.TilesX, 1, worker);
    stopped =
      (control.BandDone && control.BandDone(static_cast<double>(band + 1) / bands)) || aborted();
  }
  if (context.Fast)
  {
    for (const cr::RayScratch& scratch : worker.Scratch)
    {
      context.Fast->MergeErrorBound(scratch.Bricks.ErrorBound);
    }
  }
  return !stopped;
}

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

void vtkConfocalRayCastEngine::AutomaticRange(vtkDataArray* scalars, int c, double range[2])
{
  scalars->GetFiniteRange(range, c);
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

bool vtkConfocalRayCastEngine::EyeTooCloseForFastFilter(
  const cr::VolumeGeometry& geometry, const cr::RayCamera& camera)
{
  if (camera.IsParallel())
  {
    return false;
  }
  const confocal::Vec3 eye = geometry.PointToIndex(camera.GetEye());
  bool near = true;
  for (int a = 0; a < 3; ++a)
  {
    // (The whole volume's box: every piece of a distributed volume decides alike.)
    near = near && eye[a] > geometry.Whole[2 * a] + 0.5 - HanningBrickMargin &&
      eye[a] < geometry.Whole[2 * a + 1] - 0.5 + HanningBrickMargin;
  }
  return near;
}

bool vtkConfocalRayCastEngine::Render(const Volume& volume, const cr::RayCamera& camera,
  const cr::RenderSettings& settings, const cr::ValueScale scales[], double fastTolerance,
  const cr::RenderTarget& target, const RenderControl& control)
{
  const void* voxels = volume.Scalars->GetVoidPointer(0);
  switch (volume.Scalars->GetDataType())
  {
    vtkTemplateMacro(return this->Caches->Render(static_cast<const VTK_TT*>(voxels), volume, camera,
      settings, scales, fastTolerance, this->KeepFilterDirections, target, control));
  }
  return false; // (DescribeVolume refuses other types)
}

std::size_t vtkConfocalRayCastEngine::GetFilteredVolumeBytes() const
{
  const FilteredVolumeCache& cache = this->Caches->Filtered;
  return cache.Valid ? cache.Store.GetBytes() : 0;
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
  this->Caches->Filtered = FilteredVolumeCache();
}

void vtkConfocalRayCastEngine::ReleaseCaches()
{
  this->Caches = std::unique_ptr<Internals>(new Internals);
}

/**
 * @file vtkConfocalRayCastEngineRender.txx
 * @brief vtkConfocalRayCastEngine::Internals::Render<T>: the block grid, the skip grid, the
 * Hanning context and the image tiles on vtkSMPTools threads for voxels of type T. Included only
 * by the translation units CMake generates per group of scalar types
 * (vtkConfocalRayCastEngineRender.cxx.in), which compile in parallel: the kernels instantiated for
 * every type, traversal, evaluator and mode make one translation unit for all types the longest
 * step of the build.
 */
#ifndef vtkConfocalRayCastEngineRender_txx
#define vtkConfocalRayCastEngineRender_txx

#include "vtkConfocalRayCastEngineInternals.h"

#include "confocalRayCaster.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <functional>
#include <vector>

namespace confocal::rendering::engine
{
/// Rows of image tiles: one vtkSMPTools::For per band of TileSize rows, BandDone between bands.
constexpr int TileSize = 16;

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
  GridBuilder(cr::BlockGrid& grid, const T* data, const std::ptrdiff_t* inc,
    const std::function<bool()>& pollAbort)
    : Grid(grid)
    , Data(data)
    , Inc(inc)
    , PollAbort(pollAbort)
  {
  }
  cr::BlockGrid& Grid;
  const T* Data;
  const std::ptrdiff_t* Inc;
  const std::function<bool()>& PollAbort;
  vtkSMPThreadLocal<cr::BlockGrid::Workspace> Workspaces;
  void operator()(vtkIdType begin, vtkIdType end)
  {
    cr::BlockGrid::Workspace& ws = this->Workspaces.Local();
    for (vtkIdType layer = begin; layer < end && !(this->PollAbort && this->PollAbort()); ++layer)
    {
      this->Grid.Build(
        this->Data, this->Inc, static_cast<int>(layer), static_cast<int>(layer + 1), ws);
    }
  }
};
} // namespace confocal::rendering::engine

namespace cr = confocal::rendering;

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
  std::copy(scales, scales + cr::engine::MaxChannels, view.Scales);
  cr::NormalTable table; // 8-bit voxels: one table load per normalised read
  if constexpr (cr::HasNormalTable<T>)
  {
    table.Fill<T>(view.Scales, nc);
    view.Table = &table;
  }
  auto aborted = [&control] { return control.PollAbort && control.PollAbort(); };

  // Empty-space skipping over the cached block grid (with an apron of n voxels for the filter,
  // n + 1 along the axes voxel samples interpolate along: they read the filtered values of the
  // slices on either side of the ray's point).
  const cr::HanningSettings& hanning = settings.Hanning;
  const unsigned interpolated =
    hanning.Active() && hanning.Interpolate && settings.Traversal != cr::TraversalMethod::Trilinear
    ? cr::CoarseAxes(volume.Geometry)
    : 0u;
  std::array<int, 3> apron = { 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
  {
    apron[a] = !hanning.Active() ? 0 : hanning.N + static_cast<int>(interpolated >> a & 1u);
  }
  cr::SkipGrid& skip = this->Skip;
  if (settings.SkipEmptySpace)
  {
    cr::engine::BlockGridCache& cache = this->Grid;
    const cr::engine::VolumeKey key = cr::engine::VolumeKey::Of(volume);
    if (!(cache.Valid && cache.Key == key && cache.Apron == apron))
    {
      cache.Grid.Allocate(view.Dims, nc, apron);
      cr::engine::GridBuilder<T> builder(cache.Grid, data, view.Inc, control.PollAbort);
      vtkSMPTools::For(0, cache.Grid.GetLayout().Dims[2], builder);
      cache.Valid = !aborted(); // (an aborted grid misses layers)
      if (!cache.Valid)
      {
        return false;
      }
      cache.Key = key;
      cache.Apron = apron;
      ++cache.Builds;
    }
    skip.Build(cache.Grid, view.Scales, settings);
  }
  const cr::SkipGrid* skipGrid = settings.SkipEmptySpace ? &skip : nullptr;

  // The neighbourhood filter: the window of the view direction in parallel projection (every
  // ray's), and for the fast path the filtered volume.
  cr::HanningContext context;
  cr::HanningTaps taps;
  this->UsedFast = false;
  this->LastWork = cr::FilterWork();
  if (hanning.Active())
  {
    context.N = hanning.N;
    context.Radius = hanning.Radius;
    context.Metric = confocal::filters::HanningMetric::Make(
      hanning.Units, volume.Geometry.IndexToWorld, volume.Geometry.WorldToIndex);
    context.Axes = interpolated;
    std::copy(view.Inc, view.Inc + 3, context.Inc);
    if (camera.IsParallel())
    {
      const int side = 2 * hanning.N + 1;
      std::vector<double> window(static_cast<std::size_t>(side * side * side));
      confocal::filters::HanningWindow(
        hanning.N, hanning.Radius, context.Metric, camera.GetForward().V, window.data());
      taps.Build(hanning.N, window.data(), view.Inc);
      taps.Derivative(); // built before the threads share it
      context.SharedTaps = &taps;
    }
    // The automatic choice: the exact path where it costs less than filtering the blocks the
    // rays reach (a filtered volume kept from earlier renderings costs nothing more). Not for
    // pieces of a distributed volume: every rank takes the same path.
    this->UsedFast = hanning.Fast;
    if (hanning.Fast && hanning.Automatic && skipGrid && !volume.Geometry.IsPiece() &&
      !cr::engine::FilteredVolumeServes(
        volume, camera, settings, scales, fastTolerance, keepDirections, skipGrid, this->Filtered))
    {
      this->LastWork = cr::EstimateFilterWork(
        *skipGrid, volume.Geometry, camera, settings.Traversal, settings.SampleDistance);
      this->UsedFast = !cr::ExactCostsLess(this->LastWork);
    }
    if (this->UsedFast)
    {
      cr::engine::UpdateFilteredVolume(
        volume, camera, settings, scales, fastTolerance, keepDirections, skipGrid, this->Filtered);
      context.Fast = &this->Filtered.Store;
      // Central projection: what the bricks' direction errors would change most is taken from
      // the exact path (HanningContext): samples near the threshold, normals near the
      // silhouette or the eye.
      if (!camera.IsParallel())
      {
        if (settings.Mode == cr::ProjectionMode::FirstIntensity ||
          (settings.IsCompositing() && settings.Opacity == cr::OpacityModel::Transparency))
        {
          context.RefineShare = cr::HanningRefineShare;
          context.RefineThreshold = settings.Threshold;
        }
        if (settings.Shade && settings.TwoSidedLighting)
        {
          context.NormalShare = cr::HanningNormalShare;
          context.NormalMargin = cr::HanningNormalMargin;
        }
        if (settings.Shade)
        {
          context.NormalInfluence = cr::HanningNormalInfluence;
          context.NormalNearBound = cr::HanningNormalNearBound;
        }
      }
    }
  }

  const cr::RayCaster<T> caster(view, volume.Geometry, camera, settings, skipGrid, &context);
  cr::engine::TileWorker<T> worker(caster, target, control.PollAbort);
  const int bands = (target.Height + cr::engine::TileSize - 1) / cr::engine::TileSize;
  bool stopped = false;
  // The memory limit of the filtered volume, kept between bands (no thread reads it then): down
  // to the limit less the most a band has added, so that the next band stays within it too.
  cr::FilteredVolume* limited = context.Fast && this->FilteredMemoryLimit ? context.Fast : nullptr;
  std::size_t growth = 0;
  if (limited)
  {
    limited->Trim(this->FilteredMemoryLimit);
  }
  for (int band = 0; band < bands && !stopped; ++band)
  {
    worker.Y0 = band * cr::engine::TileSize;
    worker.Y1 = std::min(worker.Y0 + cr::engine::TileSize, target.Height);
    const std::size_t before = limited ? limited->GetBrickBytes() : 0;
    vtkSMPTools::For(0, worker.TilesX, 1, worker);
    if (limited)
    {
      growth = std::max(growth, limited->GetBrickBytes() - before);
      limited->Trim(this->FilteredMemoryLimit > growth ? this->FilteredMemoryLimit - growth : 0);
    }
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

/// Instantiates the rendering for voxels of type T (in the generated translation units).
#define CONFOCAL_RAYCAST_ENGINE_INSTANTIATE(T)                                                     \
  template bool vtkConfocalRayCastEngine::Internals::Render<T>(const T*, const Volume&,            \
    const confocal::rendering::RayCamera&, const confocal::rendering::RenderSettings&,             \
    const confocal::rendering::ValueScale*, double, bool,                                          \
    const confocal::rendering::RenderTarget&, const RenderControl&);

#endif

#include "vtkConfocalRayCastFilter.h"

#include "confocalBlockGrid.h"
#include "confocalFilteredVolume.h"
#include "confocalRayCaster.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkConfocalRayCastFilter);

namespace
{
constexpr int MaxChannels = confocal::rendering::MaxChannels;
static_assert(MaxChannels == vtkConfocalRayCastFilter::MaximumNumberOfChannels, "");

/// Rows of image tiles: one vtkSMPTools::For per band, progress and abort between bands.
constexpr int TileSize = 16;
/// Voxels around the volume within which an eye makes the fast Hanning path fall back to exact.
constexpr double HanningBrickMargin = 16.0;

/// The block grid of the last input, kept until the input (or the filter's apron) changes.
struct BlockGridCache
{
  confocal::rendering::BlockGrid Grid;
  bool Valid = false;
  int Apron = 0;
  const void* Data = nullptr;
  vtkMTimeType InputTime = 0;
  vtkMTimeType ArrayTime = 0;
  int Dims[3] = { 0, 0, 0 };
  int Channels = 0;
  int Type = -1;
};

/// What the fast path's bricks depend on: the input, the geometry, n, r, the value scales, the
/// directions (the view direction in parallel projection; the eye, the tolerance and the
/// traversal's reach in central projection).
struct FilteredVolumeKey
{
  const void* Data = nullptr;
  vtkMTimeType InputTime = 0;
  vtkMTimeType ArrayTime = 0;
  int Type = -1;
  int Channels = 0;
  confocal::rendering::VolumeGeometry Geometry;
  confocal::rendering::FilterDirections Directions;
  confocal::rendering::ValueScale Scales[MaxChannels];

  bool operator==(const FilteredVolumeKey& o) const
  {
    auto same = [](const confocal::Vec3& a, const confocal::Vec3& b)
    { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
    const confocal::rendering::FilterDirections &d = this->Directions, &e = o.Directions;
    bool equal = this->Data == o.Data && this->InputTime == o.InputTime &&
      this->ArrayTime == o.ArrayTime && this->Type == o.Type && this->Channels == o.Channels &&
      same(this->Geometry.Origin, o.Geometry.Origin) && d.N == e.N && d.Radius == e.Radius &&
      d.Parallel == e.Parallel &&
      (d.Parallel ? same(d.Direction, e.Direction)
                  : same(d.Eye, e.Eye) && d.Tolerance == e.Tolerance && d.Reach == e.Reach);
    for (int a = 0; a < 3 && equal; ++a)
    {
      equal = this->Geometry.Dims[a] == o.Geometry.Dims[a];
      for (int b = 0; b < 3 && equal; ++b)
      {
        equal = this->Geometry.IndexToWorld[a][b] == o.Geometry.IndexToWorld[a][b];
      }
    }
    for (int c = 0; c < this->Channels && equal; ++c)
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
  confocal::rendering::FilteredVolume Store;
};

/// Everything a rendering needs besides the typed voxels.
struct Job
{
  confocal::rendering::VolumeGeometry Geometry;
  confocal::rendering::RenderSettings Settings;
  confocal::rendering::ValueScale Scales[MaxChannels];
  const confocal::rendering::RayCamera* Camera = nullptr;
  confocal::rendering::RenderTarget Target;
  std::ptrdiff_t Inc[3] = { 0, 0, 0 };
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType InputTime = 0;
  double FastTolerance = 0.0; ///< radians
};

/// The automatic value range of one channel: its finite data range; [0, c] for a constant
/// c > 0; [0, 1] for a channel without finite values.
void AutomaticRange(vtkDataArray* scalars, int c, double range[2])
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

template <typename T>
struct TileWorker
{
  const confocal::rendering::RayCaster<T>& Caster;
  const confocal::rendering::RenderTarget& Target;
  vtkAlgorithm* Filter; ///< whose AbortExecute (set by any thread) stops the tiles
  int TilesX = 1;
  int Y0 = 0;
  int Y1 = 0;
  vtkSMPThreadLocal<confocal::rendering::RayScratch> Scratch;

  TileWorker(const confocal::rendering::RayCaster<T>& caster,
    const confocal::rendering::RenderTarget& target, vtkAlgorithm* filter)
    : Caster(caster)
    , Target(target)
    , Filter(filter)
  {
    this->TilesX = (target.Width + TileSize - 1) / TileSize;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    confocal::rendering::RayScratch& scratch = this->Scratch.Local();
    for (vtkIdType tile = begin; tile < end; ++tile)
    {
      const int x0 = static_cast<int>(tile) * TileSize;
      const int x1 = std::min(x0 + TileSize, this->Target.Width);
      // Row by row, so that an abort is seen after at most 16 rays (slow scenes, such as the
      // exact Hanning filter, take milliseconds per ray).
      for (int y = this->Y0; y < this->Y1; ++y)
      {
        if (this->Filter->GetAbortExecute())
        {
          return;
        }
        this->Caster.RenderTile(x0, x1, y, y + 1, this->Target, scratch);
      }
    }
  }
};

template <typename T>
struct GridBuilder
{
  confocal::rendering::BlockGrid& Grid;
  const T* Data;
  const std::ptrdiff_t* Inc;
  vtkAlgorithm* Filter; ///< a layer of blocks at a time while not aborted
  void operator()(vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType layer = begin; layer < end && !this->Filter->GetAbortExecute(); ++layer)
    {
      this->Grid.Build(this->Data, this->Inc, static_cast<int>(layer), static_cast<int>(layer + 1));
    }
  }
};

/// Makes the cache's filtered volume the one of this rendering: kept when its key is the same
/// and it stores every channel that can contribute, else started again (bricks are then
/// computed as the rays need them).
template <typename T>
void UpdateFilteredVolume(const T* data, const Job& job, const confocal::rendering::SkipGrid* skip,
  FilteredVolumeCache& cache)
{
  const confocal::rendering::RenderSettings& s = job.Settings;
  FilteredVolumeKey key;
  key.Data = data;
  key.InputTime = job.InputTime;
  key.ArrayTime = job.Scalars->GetMTime();
  key.Type = job.Scalars->GetDataType();
  key.Channels = s.Channels;
  key.Geometry = job.Geometry;
  std::copy(job.Scales, job.Scales + MaxChannels, key.Scales);
  confocal::rendering::FilterDirections& d = key.Directions;
  d.N = s.Hanning.N;
  d.Radius = s.Hanning.Radius;
  d.Parallel = job.Camera->IsParallel();
  if (d.Parallel)
  {
    d.Direction = job.Camera->GetForward();
  }
  else
  {
    d.Eye = job.Camera->GetEye();
    d.Tolerance = job.FastTolerance;
    // A voxel sample is within half a diagonal of its ray, a trilinear corner within one (and a
    // Bresenham voxel clamped at a face within one): one diagonal for all.
    d.Reach = confocal::rendering::VoxelDiagonal(job.Geometry);
  }
  const confocal::rendering::BlockLayout layout =
    confocal::rendering::FilteredVolume::LayoutOf(job.Geometry);
  const std::uint8_t channels = confocal::rendering::ContributingChannels(
    skip, layout.Dims[0] * layout.Dims[1] * layout.Dims[2], s);
  confocal::rendering::FilteredVolume& store = cache.Store;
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

/// Renders with voxels of type T; returns false when aborted.
template <typename T>
bool RenderVolume(const T* data, Job& job, BlockGridCache& cache, FilteredVolumeCache& filtered,
  vtkConfocalRayCastFilter* filter)
{
  confocal::rendering::VolumeView<T> view;
  view.Data = data;
  for (int a = 0; a < 3; ++a)
  {
    view.Dims[a] = job.Geometry.Dims[a];
    view.Inc[a] = job.Inc[a];
  }
  view.Channels = job.Settings.Channels;
  std::copy(job.Scales, job.Scales + MaxChannels, view.Scales);

  const confocal::rendering::HanningSettings& hanning = job.Settings.Hanning;
  const int apron = hanning.Active() ? hanning.N : 0;
  confocal::rendering::SkipGrid skip;
  if (job.Settings.SkipEmptySpace)
  {
    const int type = job.Scalars->GetDataType();
    const bool same = cache.Valid && cache.Data == data && cache.InputTime == job.InputTime &&
      cache.ArrayTime == job.Scalars->GetMTime() && cache.Channels == view.Channels &&
      cache.Type == type && std::equal(view.Dims, view.Dims + 3, cache.Dims) &&
      cache.Apron == apron;
    if (!same)
    {
      cache.Grid.Allocate(view.Dims, view.Channels, apron);
      GridBuilder<T> builder{ cache.Grid, data, view.Inc, filter };
      vtkSMPTools::For(0, cache.Grid.GetLayout().Dims[2], builder);
      if (filter->GetAbortExecute())
      {
        cache.Valid = false; // (a part of the grid is missing)
        return false;
      }
      cache.Valid = true;
      cache.Data = data;
      cache.InputTime = job.InputTime;
      cache.ArrayTime = job.Scalars->GetMTime();
      cache.Channels = view.Channels;
      cache.Type = type;
      cache.Apron = apron;
      std::copy(view.Dims, view.Dims + 3, cache.Dims);
    }
    skip.Build(cache.Grid, view.Scales, job.Settings);
  }
  const confocal::rendering::SkipGrid* skipGrid = job.Settings.SkipEmptySpace ? &skip : nullptr;

  // The neighbourhood filter: the window of the view direction in parallel projection (every
  // ray's), and for the fast path the filtered volume.
  confocal::rendering::HanningContext context;
  std::vector<double> window;
  if (hanning.Active())
  {
    context.N = hanning.N;
    context.Radius = hanning.Radius;
    std::copy(&job.Geometry.IndexToWorld[0][0], &job.Geometry.IndexToWorld[0][0] + 9,
      &context.IndexToWorld[0][0]);
    if (job.Camera->IsParallel())
    {
      const int side = 2 * hanning.N + 1;
      window.resize(static_cast<std::size_t>(side * side * side));
      confocal::filters::HanningWindow(hanning.N, hanning.Radius, job.Camera->GetForward().V,
        job.Geometry.IndexToWorld, window.data());
      context.SharedWindow = window.data();
    }
    if (hanning.Fast)
    {
      UpdateFilteredVolume(data, job, skipGrid, filtered);
      context.Fast = &filtered.Store;
    }
  }

  const confocal::rendering::RayCaster<T> caster(
    view, job.Geometry, *job.Camera, job.Settings, skipGrid, &context);
  TileWorker<T> worker(caster, job.Target, filter);
  const int bands = (job.Target.Height + TileSize - 1) / TileSize;
  for (int band = 0; band < bands; ++band)
  {
    worker.Y0 = band * TileSize;
    worker.Y1 = std::min(worker.Y0 + TileSize, job.Target.Height);
    vtkSMPTools::For(0, worker.TilesX, 1, worker);
    filter->UpdateProgress(static_cast<double>(band + 1) / bands);
    if (filter->GetAbortExecute())
    {
      break;
    }
  }
  if (context.Fast)
  {
    for (const confocal::rendering::RayScratch& scratch : worker.Scratch)
    {
      context.Fast->MergeErrorBound(scratch.Bricks.ErrorBound);
    }
  }
  return !filter->GetAbortExecute();
}
} // namespace

//------------------------------------------------------------------------------
class vtkConfocalRayCastFilter::vtkInternals
{
public:
  std::vector<confocal::rendering::PhongLight> Lights;
  bool ColorSet[MaxChannels] = {};
  confocal::rendering::Rgb Colors[MaxChannels];
  vtkSmartPointer<vtkPiecewiseFunction> Opacity[MaxChannels];
  vtkSmartPointer<vtkColorTransferFunction> Color[MaxChannels];
  confocal::rendering::TransferTable Tables[MaxChannels];
  BlockGridCache Cache;
  FilteredVolumeCache Filtered;
};

//------------------------------------------------------------------------------
vtkConfocalRayCastFilter::vtkConfocalRayCastFilter()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkConfocalRayCastFilter::~vtkConfocalRayCastFilter()
{
  this->SetCamera(nullptr);
}

vtkCxxSetObjectMacro(vtkConfocalRayCastFilter, Camera, vtkCamera);

//------------------------------------------------------------------------------
const char* vtkConfocalRayCastFilter::GetModeAsString() const
{
  static const char* const names[] = { "FIP", "MIP", "SIP", "AIP", "BtF", "FtB" };
  return names[this->Mode];
}

void vtkConfocalRayCastFilter::SetOpacityTransferFunction(int c, vtkPiecewiseFunction* function)
{
  if (c < 0 || c >= MaxChannels)
  {
    vtkErrorMacro("Channel " << c << " is not in [0, " << MaxChannels << ")");
    return;
  }
  if (this->Internals->Opacity[c] != function)
  {
    this->Internals->Opacity[c] = function;
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkConfocalRayCastFilter::GetOpacityTransferFunction(int c)
{
  return c >= 0 && c < MaxChannels ? this->Internals->Opacity[c].Get() : nullptr;
}

void vtkConfocalRayCastFilter::SetColorTransferFunction(int c, vtkColorTransferFunction* function)
{
  if (c < 0 || c >= MaxChannels)
  {
    vtkErrorMacro("Channel " << c << " is not in [0, " << MaxChannels << ")");
    return;
  }
  if (this->Internals->Color[c] != function)
  {
    this->Internals->Color[c] = function;
    this->Modified();
  }
}

vtkColorTransferFunction* vtkConfocalRayCastFilter::GetColorTransferFunction(int c)
{
  return c >= 0 && c < MaxChannels ? this->Internals->Color[c].Get() : nullptr;
}

void vtkConfocalRayCastFilter::SetOpacityTransferFunctionForAllChannels(
  vtkPiecewiseFunction* function)
{
  for (int c = 0; c < MaxChannels; ++c)
  {
    this->SetOpacityTransferFunction(c, function);
  }
}

void vtkConfocalRayCastFilter::SetColorTransferFunctionForAllChannels(
  vtkColorTransferFunction* function)
{
  for (int c = 0; c < MaxChannels; ++c)
  {
    this->SetColorTransferFunction(c, function);
  }
}

void vtkConfocalRayCastFilter::SetChannelColor(int c, double r, double g, double b)
{
  if (c < 0 || c >= MaxChannels)
  {
    vtkErrorMacro("Channel " << c << " is not in [0, " << MaxChannels << ")");
    return;
  }
  auto clamp = [](double x) { return static_cast<float>(std::min(std::max(x, 0.0), 1.0)); };
  const confocal::rendering::Rgb colour{ clamp(r), clamp(g), clamp(b) };
  if (!this->Internals->ColorSet[c] || this->Internals->Colors[c] != colour)
  {
    this->Internals->ColorSet[c] = true;
    this->Internals->Colors[c] = colour;
    this->Modified();
  }
}

bool vtkConfocalRayCastFilter::GetChannelColor(int c, double rgb[3])
{
  if (c < 0 || c >= MaxChannels || !this->Internals->ColorSet[c])
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = static_cast<double>(this->Internals->Colors[c][k]);
  }
  return true;
}

void vtkConfocalRayCastFilter::RemoveAllChannelColors()
{
  std::fill(this->Internals->ColorSet, this->Internals->ColorSet + MaxChannels, false);
  this->Modified();
}

void vtkConfocalRayCastFilter::AddLight(const double vector[3], double intensity, bool positional)
{
  confocal::rendering::PhongLight light;
  light.Vector = confocal::Vec3(vector);
  light.Intensity = std::max(intensity, 0.0);
  light.Positional = positional;
  if (!confocal::IsFinite(light.Vector) || !std::isfinite(light.Intensity) ||
    (!positional && !(confocal::Norm(light.Vector) > 0.0)))
  {
    vtkErrorMacro("A light needs a finite position or a non-zero direction and intensity");
    return;
  }
  this->Internals->Lights.push_back(light);
  this->Modified();
}

void vtkConfocalRayCastFilter::AddDirectionalLight(double x, double y, double z, double intensity)
{
  const double v[3] = { x, y, z };
  this->AddLight(v, intensity, false);
}

void vtkConfocalRayCastFilter::AddPositionalLight(double x, double y, double z, double intensity)
{
  const double v[3] = { x, y, z };
  this->AddLight(v, intensity, true);
}

void vtkConfocalRayCastFilter::AddLight(
  double x, double y, double z, double intensity, double positional)
{
  const double v[3] = { x, y, z };
  this->AddLight(v, intensity, positional != 0.0);
}

void vtkConfocalRayCastFilter::RemoveAllLights()
{
  if (!this->Internals->Lights.empty())
  {
    this->Internals->Lights.clear();
    this->Modified();
  }
}

int vtkConfocalRayCastFilter::GetNumberOfLights() const
{
  return static_cast<int>(this->Internals->Lights.size());
}

//------------------------------------------------------------------------------
namespace
{
/// The geometry of an image's point extent (see confocalVolumeGeometry.h).
std::string ImageGeometry(vtkImageData* image, confocal::rendering::VolumeGeometry& geometry)
{
  int dims[3], extent[6];
  image->GetDimensions(dims);
  image->GetExtent(extent);
  double first[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
  return confocal::rendering::VolumeGeometry::Make(
    dims, first, image->GetSpacing(), image->GetDirectionMatrix()->GetData(), geometry);
}
}

bool vtkConfocalRayCastFilter::ResetCamera(vtkImageData* volume)
{
  confocal::rendering::VolumeGeometry geometry;
  if (!volume || volume->GetNumberOfPoints() < 1 || !ImageGeometry(volume, geometry).empty())
  {
    return false;
  }
  double bounds[6];
  geometry.Bounds(bounds);
  this->ResetCamera(bounds);
  return true;
}

void vtkConfocalRayCastFilter::ResetCamera(const double bounds[6])
{
  confocal::rendering::ViewParameters view;
  view.ViewAngle = this->Camera ? this->Camera->GetViewAngle() : this->ViewAngle;
  view.HorizontalViewAngle = this->Camera && this->Camera->GetUseHorizontalViewAngle();
  const confocal::rendering::ViewParameters framed =
    confocal::rendering::FrameBox(bounds, view, this->OutputSize[0], this->OutputSize[1]);
  if (this->Camera)
  {
    this->Camera->SetFocalPoint(framed.FocalPoint.V);
    this->Camera->SetPosition(framed.Position.V);
    this->Camera->SetViewUp(framed.ViewUp.V);
    this->Camera->SetParallelScale(framed.ParallelScale);
    return;
  }
  this->SetFocalPoint(framed.FocalPoint.V);
  this->SetPosition(framed.Position.V);
  this->SetViewUp(framed.ViewUp.V);
  this->SetParallelScale(framed.ParallelScale);
}

//------------------------------------------------------------------------------
const char* vtkConfocalRayCastFilter::GetFilterMethodAsString() const
{
  return this->FilterMethod == EXACT_FILTER ? "Exact" : "Fast";
}

vtkIdType vtkConfocalRayCastFilter::GetFilteredVolumeBytes()
{
  const FilteredVolumeCache& cache = this->Internals->Filtered;
  return cache.Valid ? static_cast<vtkIdType>(cache.Store.GetBytes()) : 0;
}

int vtkConfocalRayCastFilter::GetNumberOfFilteredBricks()
{
  const FilteredVolumeCache& cache = this->Internals->Filtered;
  return cache.Valid ? cache.Store.GetNumberOfBricks() : 0;
}

double vtkConfocalRayCastFilter::GetFastErrorBound()
{
  const FilteredVolumeCache& cache = this->Internals->Filtered;
  return cache.Valid ? cache.Store.GetErrorBound() : 0.0;
}

void vtkConfocalRayCastFilter::ReleaseFilteredVolume()
{
  this->Internals->Filtered = FilteredVolumeCache();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkConfocalRayCastFilter::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Camera)
  {
    time = std::max(time, this->Camera->GetMTime());
  }
  for (int c = 0; c < MaxChannels; ++c)
  {
    if (this->Internals->Opacity[c])
    {
      time = std::max(time, this->Internals->Opacity[c]->GetMTime());
    }
    if (this->Internals->Color[c])
    {
      time = std::max(time, this->Internals->Color[c]->GetMTime());
    }
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkConfocalRayCastFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->OutputSize[0] - 1, 0, this->OutputSize[1] - 1, 0, 0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  int channels = 1;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
        inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    if (scalarInfo->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      channels = scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, channels);
  return 1;
}

int vtkConfocalRayCastFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Any ray may cross any voxel: the whole volume is needed.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkConfocalRayCastFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInternals& internals = *this->Internals;
  auto fail = [this, output](const std::string& message)
  {
    vtkErrorMacro("Cannot render: " << message);
    output->Initialize();
    return 0;
  };

  // Parameters that do not depend on the input.
  const int width = this->OutputSize[0], height = this->OutputSize[1];
  if (width < 1 || height < 1 || width > 32768 || height > 32768)
  {
    std::ostringstream message;
    message << "the output size " << width << " x " << height
            << " is outside [1, 32768] x [1, 32768]";
    return fail(message.str());
  }
  if (!(std::isfinite(this->SampleDistance) && this->SampleDistance >= 1e-3))
  {
    std::ostringstream message;
    message << "the sample distance " << this->SampleDistance
            << " is not a number >= 0.001 (voxel units)";
    return fail(message.str());
  }

  // The volume.
  if (!input || input->GetNumberOfPoints() < 1)
  {
    return fail("the input has no voxels");
  }
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars)
  {
    return fail("the input has no point scalars (array to process)");
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels < 1 || channels > MaxChannels)
  {
    std::ostringstream message;
    message << "the scalars \"" << (scalars->GetName() ? scalars->GetName() : "") << "\" have "
            << channels << " components (1 to " << MaxChannels << " channels are supported)";
    return fail(message.str());
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints() ||
    !scalars->HasStandardMemoryLayout())
  {
    return fail("the scalars are not one contiguous tuple per point");
  }
  Job job;
  const std::string geometryError = ImageGeometry(input, job.Geometry);
  if (!geometryError.empty())
  {
    return fail(geometryError);
  }
  job.Inc[0] = channels;
  job.Inc[1] = static_cast<std::ptrdiff_t>(channels) * job.Geometry.Dims[0];
  job.Inc[2] = job.Inc[1] * job.Geometry.Dims[1];
  job.Scalars = scalars;
  job.InputTime = input->GetMTime();

  // The camera.
  confocal::rendering::ViewParameters view;
  if (this->Camera)
  {
    view.Position = confocal::Vec3(this->Camera->GetPosition());
    view.FocalPoint = confocal::Vec3(this->Camera->GetFocalPoint());
    view.ViewUp = confocal::Vec3(this->Camera->GetViewUp());
    view.ViewAngle = this->Camera->GetViewAngle();
    view.HorizontalViewAngle = this->Camera->GetUseHorizontalViewAngle() != 0;
    view.ParallelScale = this->Camera->GetParallelScale();
    view.ParallelProjection = this->Camera->GetParallelProjection() != 0;
  }
  else
  {
    view.Position = confocal::Vec3(this->Position);
    view.FocalPoint = confocal::Vec3(this->FocalPoint);
    view.ViewUp = confocal::Vec3(this->ViewUp);
    view.ViewAngle = this->ViewAngle;
    view.ParallelScale = this->ParallelScale;
    view.ParallelProjection = this->ParallelProjection != 0;
    if (this->AutomaticCamera)
    {
      double bounds[6];
      job.Geometry.Bounds(bounds);
      view = confocal::rendering::FrameBox(bounds, view, width, height);
    }
  }
  const std::string cameraError = confocal::rendering::RayCamera::Validate(view, width, height);
  if (!cameraError.empty())
  {
    return fail(cameraError);
  }
  const confocal::rendering::RayCamera camera(view, width, height);
  job.Camera = &camera;

  // Settings, in normalised units.
  confocal::rendering::RenderSettings& s = job.Settings;
  s.Mode = static_cast<confocal::rendering::ProjectionMode>(this->Mode);
  s.Traversal = static_cast<confocal::rendering::TraversalMethod>(this->Traversal);
  s.Opacity = static_cast<confocal::rendering::OpacityModel>(this->OpacityModel);
  s.Emission = static_cast<confocal::rendering::EmissionModel>(this->EmissionModel);
  s.Threshold = static_cast<float>(this->Threshold);
  s.Transparency = static_cast<float>(this->Transparency);
  s.BackgroundIntensity = static_cast<float>(this->BackgroundIntensity);
  s.SampleDistance = this->SampleDistance * job.Geometry.VoxelUnit;
  const bool compositing = this->Mode == BACK_TO_FRONT || this->Mode == FRONT_TO_BACK;
  s.Shade = compositing && this->Shade;
  s.TwoSidedLighting = this->TwoSidedLighting != 0;
  s.Material.AmbientIntensity = this->AmbientLightIntensity;
  s.Material.Ambient = this->Ambient;
  s.Material.Diffuse = this->Diffuse;
  s.Material.Specular = this->Specular;
  s.Material.Shininess = this->SpecularPower;
  s.Lights = internals.Lights;
  if (s.Lights.empty())
  {
    confocal::rendering::PhongLight headlight;
    headlight.Vector = -camera.GetForward();
    headlight.Intensity = 1.0;
    s.Lights.push_back(headlight);
  }
  s.EarlyTermination = this->EarlyRayTermination != 0;
  s.TerminationTolerance = this->TerminationTolerance;
  s.SkipEmptySpace = this->EmptySpaceSkipping != 0;
  s.Hanning.N = this->NeighbourhoodSize;
  s.Hanning.Radius = this->ActivityRadius * job.Geometry.VoxelUnit;
  s.Hanning.Fast = this->FilterMethod == FAST_FILTER;
  if (s.Hanning.Fast && !camera.IsParallel())
  {
    // The fast path filters boxes of voxels with the direction from the eye to their centre.
    // With the eye in or next to the volume (Fig. 18) the boxes around it are too close for any
    // grouping, and the fast path would do the exact path's work and more (measured: twice
    // the time): the exact path then.
    const confocal::Vec3 eye = job.Geometry.PointToIndex(camera.GetEye());
    const double margin = HanningBrickMargin;
    bool near = true;
    for (int a = 0; a < 3; ++a)
    {
      near = near && eye[a] > -margin && eye[a] < job.Geometry.Dims[a] - 1 + margin;
    }
    s.Hanning.Fast = !near;
  }
  job.FastTolerance = vtkMath::RadiansFromDegrees(this->FastAngularTolerance);
  s.Channels = channels;
  const std::vector<confocal::rendering::Rgb> defaults =
    confocal::rendering::DefaultChannelColors(channels);
  for (int c = 0; c < channels; ++c)
  {
    s.ChannelColors[c] =
      internals.ColorSet[c] ? internals.Colors[c] : defaults[static_cast<std::size_t>(c)];
    double range[2] = { this->ValueRange[0], this->ValueRange[1] };
    if (!(range[1] > range[0]))
    {
      AutomaticRange(scalars, c, range);
    }
    job.Scales[c] = confocal::rendering::ValueScale::FromRange(range[0], range[1]);
  }
  if (compositing && this->OpacityModel == TRANSFER_FUNCTION_MODEL)
  {
    constexpr int n = confocal::rendering::TransferTable::Size;
    std::vector<float> table(3 * n);
    for (int c = 0; c < channels; ++c)
    {
      confocal::rendering::TransferTable& t = internals.Tables[c];
      if (vtkPiecewiseFunction* opacity = internals.Opacity[c])
      {
        opacity->GetTable(0.0, 1.0, n, table.data());
      }
      else
      {
        for (int i = 0; i < n; ++i)
        {
          table[static_cast<std::size_t>(i)] = static_cast<float>(i) / (n - 1);
        }
      }
      t.SetOpacity(table.data());
      if (vtkColorTransferFunction* colour = internals.Color[c])
      {
        colour->GetTable(0.0, 1.0, n, table.data());
        t.SetColor(table.data());
      }
      else
      {
        t.SetColor(nullptr);
      }
      if (s.Traversal == confocal::rendering::TraversalMethod::Trilinear)
      {
        t.SetFixedLength(s.SampleDistance);
      }
      s.Tables[c] = &t;
    }
  }

  // The output.
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName(vtkConfocalStackMetadata::IntensityArrayName);
  intensity->SetNumberOfComponents(channels);
  intensity->SetNumberOfTuples(pixels);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(pixels);
  vtkNew<vtkFloatArray> depth;
  depth->SetName("Depth");
  if (this->ComputeDepth)
  {
    depth->SetNumberOfTuples(pixels);
  }
  job.Target.Width = width;
  job.Target.Height = height;
  job.Target.Intensity = intensity->GetPointer(0);
  job.Target.Rgba = rgba->GetPointer(0);
  job.Target.Depth = this->ComputeDepth ? depth->GetPointer(0) : nullptr;

  bool completed = false;
  const void* voxels = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(completed = RenderVolume(static_cast<const VTK_TT*>(voxels), job,
                       internals.Cache, internals.Filtered, this));
    default:
      return fail(
        std::string("the scalar type ") + scalars->GetDataTypeAsString() + " is not supported");
  }
  if (!completed)
  {
    output->Initialize(); // aborted: no partial image
    return 0;
  }

  vtkPointData* pointData = output->GetPointData();
  pointData->Initialize();
  pointData->SetScalars(intensity);
  pointData->AddArray(rgba);
  if (this->ComputeDepth)
  {
    pointData->AddArray(depth);
  }
  vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(input, channels);
  metadata.SpacingUnit = "pixel";
  metadata.WriteTo(output, intensity);
  return 1;
}

//------------------------------------------------------------------------------
void vtkConfocalRayCastFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto vec = [&os](const double* v) { os << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")\n"; };
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "Position: ";
  vec(this->Position);
  os << indent << "FocalPoint: ";
  vec(this->FocalPoint);
  os << indent << "ViewUp: ";
  vec(this->ViewUp);
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "ParallelScale: " << this->ParallelScale << "\n";
  os << indent << "ParallelProjection: " << this->ParallelProjection << "\n";
  os << indent << "AutomaticCamera: " << this->AutomaticCamera << "\n";
  os << indent << "OutputSize: " << this->OutputSize[0] << " x " << this->OutputSize[1] << "\n";
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  static const char* const traversals[] = { "Bresenham", "Exact", "Trilinear" };
  os << indent << "Traversal: " << traversals[this->Traversal] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << ", " << this->ValueRange[1]
     << (this->ValueRange[1] > this->ValueRange[0] ? "\n" : " (per-channel data range)\n");
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Transparency: " << this->Transparency << "\n";
  os << indent << "BackgroundIntensity: " << this->BackgroundIntensity << "\n";
  os << indent << "OpacityModel: "
     << (this->OpacityModel == TRANSPARENCY_MODEL ? "Transparency" : "TransferFunction") << "\n";
  os << indent << "EmissionModel: " << (this->EmissionModel == VALUE_EMISSION ? "Value" : "Unit")
     << "\n";
  for (int c = 0; c < MaxChannels; ++c)
  {
    if (this->Internals->Opacity[c])
    {
      os << indent << "OpacityTransferFunction " << c << ": " << this->Internals->Opacity[c]
         << "\n";
    }
    if (this->Internals->Color[c])
    {
      os << indent << "ColorTransferFunction " << c << ": " << this->Internals->Color[c] << "\n";
    }
    if (this->Internals->ColorSet[c])
    {
      const confocal::rendering::Rgb& rgb = this->Internals->Colors[c];
      os << indent << "ChannelColor " << c << ": (" << rgb[0] << ", " << rgb[1] << ", " << rgb[2]
         << ")\n";
    }
  }
  os << indent << "Shade: " << this->Shade << "\n";
  os << indent << "AmbientLightIntensity: " << this->AmbientLightIntensity << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "SpecularPower: " << this->SpecularPower << "\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "Lights: " << this->Internals->Lights.size()
     << (this->Internals->Lights.empty() ? " (headlight)\n" : "\n");
  for (const confocal::rendering::PhongLight& light : this->Internals->Lights)
  {
    os << indent.GetNextIndent() << (light.Positional ? "positional " : "directional ");
    vec(light.Vector.V);
    os << indent.GetNextIndent() << "  intensity " << light.Intensity << "\n";
  }
  os << indent << "ComputeDepth: " << this->ComputeDepth << "\n";
  os << indent << "TerminationTolerance: " << this->TerminationTolerance << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "NeighbourhoodSize: " << this->NeighbourhoodSize
     << (this->NeighbourhoodSize > 0 ? "\n" : " (filter off)\n");
  os << indent << "ActivityRadius: " << this->ActivityRadius << " voxels\n";
  os << indent << "FilterMethod: " << this->GetFilterMethodAsString() << "\n";
  os << indent << "FastAngularTolerance: " << this->FastAngularTolerance << " degrees\n";
}

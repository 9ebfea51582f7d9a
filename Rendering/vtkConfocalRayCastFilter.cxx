#include "vtkConfocalRayCastFilter.h"

#include "confocalPieceCompositing.h"
#include "confocalRayCamera.h"
#include "confocalRenderSettings.h"
#include "vtkConfocalDistributedRendering.h"
#include "vtkConfocalPieces.h"
#include "vtkConfocalRayCastEngine.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkConfocalRayCastFilter);

namespace cr = confocal::rendering;

namespace
{
constexpr int MaxChannels = cr::MaxChannels;
static_assert(MaxChannels == vtkConfocalRayCastFilter::MaximumNumberOfChannels, "");

// The filter's enumerations are the kernel's, value for value (they are cast).
static_assert(static_cast<int>(cr::ProjectionMode::FirstIntensity) ==
      vtkConfocalRayCastFilter::FIRST_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::MaximumIntensity) ==
      vtkConfocalRayCastFilter::MAXIMUM_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::SumIntensity) == vtkConfocalRayCastFilter::SUM_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::AverageIntensity) ==
      vtkConfocalRayCastFilter::AVERAGE_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::BackToFront) == vtkConfocalRayCastFilter::BACK_TO_FRONT &&
    static_cast<int>(cr::ProjectionMode::FrontToBack) == vtkConfocalRayCastFilter::FRONT_TO_BACK,
  "ProjectionModes");
static_assert(
  static_cast<int>(cr::TraversalMethod::Bresenham) == vtkConfocalRayCastFilter::BRESENHAM &&
    static_cast<int>(cr::TraversalMethod::Exact) == vtkConfocalRayCastFilter::EXACT &&
    static_cast<int>(cr::TraversalMethod::Trilinear) == vtkConfocalRayCastFilter::TRILINEAR,
  "Traversals");
static_assert(static_cast<int>(cr::OpacityModel::Transparency) ==
      vtkConfocalRayCastFilter::TRANSPARENCY_MODEL &&
    static_cast<int>(cr::OpacityModel::TransferFunction) ==
      vtkConfocalRayCastFilter::TRANSFER_FUNCTION_MODEL,
  "OpacityModels");
static_assert(
  static_cast<int>(cr::EmissionModel::Value) == vtkConfocalRayCastFilter::VALUE_EMISSION &&
    static_cast<int>(cr::EmissionModel::Unit) == vtkConfocalRayCastFilter::UNIT_EMISSION,
  "EmissionModels");
static_assert(static_cast<int>(confocal::filters::HanningUnits::Physical) ==
      vtkConfocalRayCastFilter::PHYSICAL_UNITS &&
    static_cast<int>(confocal::filters::HanningUnits::Voxel) ==
      vtkConfocalRayCastFilter::VOXEL_UNITS,
  "FilterUnits");
} // namespace

//------------------------------------------------------------------------------
class vtkConfocalRayCastFilter::vtkInternals
{
public:
  std::vector<cr::PhongLight> Lights;
  bool ColorSet[MaxChannels] = {};
  cr::Rgb Colors[MaxChannels];
  vtkSmartPointer<vtkPiecewiseFunction> Opacity[MaxChannels];
  vtkSmartPointer<vtkColorTransferFunction> Color[MaxChannels];
  cr::TransferTable Tables[MaxChannels];
  vtkConfocalRayCastEngine Engine;
  /// Under MPI: this rank's picture and the pictures it receives, and its pixels' colours, kept
  /// from frame to frame (fresh buffers cost a 512^2 rendering 0.1 s of page faults on rank 0).
  vtkConfocalDistributedRendering::Partial Partial;
  std::vector<float> PieceRgba;
  /// The last output's arrays (intensity, RGBA, depth), written again by the next rendering
  /// when no one else holds them (see Output).
  vtkSmartPointer<vtkFloatArray> Kept[3];

  /// The transfer-function model's tables of the channels, into `settings`.
  void MakeTransferTables(cr::RenderSettings& settings);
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
  const cr::Rgb colour{ clamp(r), clamp(g), clamp(b) };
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
  cr::PhongLight light;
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
bool vtkConfocalRayCastFilter::ResetCamera(vtkImageData* volume)
{
  cr::VolumeGeometry geometry;
  if (!volume || volume->GetNumberOfPoints() < 1 ||
    !vtkConfocalRayCastEngine::ImageGeometry(volume, geometry).empty())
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
  cr::ViewParameters view;
  view.ViewAngle = this->Camera ? this->Camera->GetViewAngle() : this->ViewAngle;
  view.HorizontalViewAngle = this->Camera && this->Camera->GetUseHorizontalViewAngle();
  const cr::ViewParameters framed =
    cr::FrameBox(bounds, view, this->OutputSize[0], this->OutputSize[1]);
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
  static const char* const names[] = { "Exact", "Fast", "Automatic" };
  return names[this->FilterMethod];
}

const char* vtkConfocalRayCastFilter::GetFilterUnitsAsString() const
{
  return this->FilterUnits == VOXEL_UNITS ? "Voxel" : "Physical";
}

vtkIdType vtkConfocalRayCastFilter::GetFilteredVolumeBytes()
{
  return static_cast<vtkIdType>(this->Internals->Engine.GetFilteredVolumeBytes());
}

int vtkConfocalRayCastFilter::GetNumberOfFilteredBricks()
{
  return this->Internals->Engine.GetNumberOfFilteredBricks();
}

vtkIdType vtkConfocalRayCastFilter::GetNumberOfFreedFilteredBricks()
{
  return static_cast<vtkIdType>(this->Internals->Engine.GetNumberOfFreedFilteredBricks());
}

double vtkConfocalRayCastFilter::GetFastErrorBound()
{
  return this->Internals->Engine.GetFastErrorBound();
}

void vtkConfocalRayCastFilter::ReleaseFilteredVolume()
{
  this->Internals->Engine.ReleaseFilteredVolume();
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
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  // Any ray may cross any voxel: the whole volume is needed, in one piece, or under N MPI
  // ranks this rank's piece with the ghost voxels its neighbourhoods reach
  // (vtkConfocalDistributedRendering).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(SDDP::UPDATE_EXTENT(), inInfo->Get(SDDP::WHOLE_EXTENT()), 6);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (vtkMultiProcessController* controller =
        vtkConfocalDistributedRendering::ControllerFor(outInfo))
  {
    cr::RenderSettings s;
    s.Mode = static_cast<cr::ProjectionMode>(this->Mode);
    s.Traversal = static_cast<cr::TraversalMethod>(this->Traversal);
    s.Shade = this->Shade != 0;
    s.Hanning.N = this->NeighbourhoodSize;
    s.Hanning.Radius = this->ActivityRadius;
    s.Hanning.Interpolate = this->FilterInterpolation != 0;
    inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), controller->GetLocalProcessId());
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), controller->GetNumberOfProcesses());
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), vtkConfocalRayCastEngine::GhostLevels(s));
  }
  else
  {
    inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}
//------------------------------------------------------------------------------
// RequestData's steps: parameters, camera, settings, value scales and transfer tables, output.
namespace
{
/// The parameters that do not depend on the input; an empty string or what is wrong.
std::string CheckParameters(vtkConfocalRayCastFilter* f)
{
  std::ostringstream message;
  const int width = f->GetOutputSize()[0], height = f->GetOutputSize()[1];
  if (width < 1 || height < 1 || width > 32768 || height > 32768)
  {
    message << "the output size " << width << " x " << height
            << " is outside [1, 32768] x [1, 32768]";
  }
  else if (!(std::isfinite(f->GetSampleDistance()) && f->GetSampleDistance() >= 1e-3))
  {
    message << "the sample distance " << f->GetSampleDistance()
            << " is not a number >= 0.001 (voxel units)";
  }
  return message.str();
}

/// The view: the camera object's, or the plain properties (framed on the volume with
/// AutomaticCamera).
cr::ViewParameters MakeView(vtkConfocalRayCastFilter* f, const cr::VolumeGeometry& geometry)
{
  cr::ViewParameters view;
  if (vtkCamera* camera = f->GetCamera())
  {
    view.Position = confocal::Vec3(camera->GetPosition());
    view.FocalPoint = confocal::Vec3(camera->GetFocalPoint());
    view.ViewUp = confocal::Vec3(camera->GetViewUp());
    view.ViewAngle = camera->GetViewAngle();
    view.HorizontalViewAngle = camera->GetUseHorizontalViewAngle() != 0;
    view.ParallelScale = camera->GetParallelScale();
    view.ParallelProjection = camera->GetParallelProjection() != 0;
    return view;
  }
  view.Position = confocal::Vec3(f->GetPosition());
  view.FocalPoint = confocal::Vec3(f->GetFocalPoint());
  view.ViewUp = confocal::Vec3(f->GetViewUp());
  view.ViewAngle = f->GetViewAngle();
  view.ParallelScale = f->GetParallelScale();
  view.ParallelProjection = f->GetParallelProjection() != 0;
  if (f->GetAutomaticCamera())
  {
    double bounds[6];
    geometry.Bounds(bounds);
    view = cr::FrameBox(bounds, view, f->GetOutputSize()[0], f->GetOutputSize()[1]);
  }
  return view;
}

/// The settings of eq. 1-16 in the kernel's units (world lengths, normalised values). The
/// transfer tables are added by MakeTransferTables.
cr::RenderSettings MakeSettings(vtkConfocalRayCastFilter* f,
  const std::vector<cr::PhongLight>& lights, const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera)
{
  cr::RenderSettings s;
  const double unit = volume.Geometry.VoxelUnit;
  s.Mode = static_cast<cr::ProjectionMode>(f->GetMode());
  s.Traversal = static_cast<cr::TraversalMethod>(f->GetTraversal());
  s.Opacity = static_cast<cr::OpacityModel>(f->GetOpacityModel());
  s.Emission = static_cast<cr::EmissionModel>(f->GetEmissionModel());
  s.Threshold = static_cast<float>(f->GetThreshold());
  s.Transparency = static_cast<float>(f->GetTransparency());
  s.BackgroundIntensity = static_cast<float>(f->GetBackgroundIntensity());
  s.SampleDistance = f->GetSampleDistance() * unit;
  s.Shade = s.IsCompositing() && f->GetShade();
  s.TwoSidedLighting = f->GetTwoSidedLighting() != 0;
  s.Material.AmbientIntensity = f->GetAmbientLightIntensity();
  s.Material.Ambient = f->GetAmbient();
  s.Material.Diffuse = f->GetDiffuse();
  s.Material.Specular = f->GetSpecular();
  s.Material.Shininess = f->GetSpecularPower();
  s.Lights = lights;
  if (s.Lights.empty())
  {
    cr::PhongLight headlight;
    headlight.Vector = -camera.GetForward();
    headlight.Intensity = 1.0;
    s.Lights.push_back(headlight);
  }
  s.EarlyTermination = f->GetEarlyRayTermination() != 0;
  s.TerminationTolerance = f->GetTerminationTolerance();
  s.SkipEmptySpace = f->GetEmptySpaceSkipping() != 0;
  s.Hanning.N = f->GetNeighbourhoodSize();
  s.Hanning.Units = static_cast<confocal::filters::HanningUnits>(f->GetFilterUnits());
  s.Hanning.Interpolate = f->GetFilterInterpolation() != 0;
  s.Hanning.Radius = f->GetActivityRadius() *
    (s.Hanning.Units == confocal::filters::HanningUnits::Voxel ? 1.0 : unit);
  s.Hanning.Fast = f->GetFilterMethod() != vtkConfocalRayCastFilter::EXACT_FILTER;
  s.Hanning.Automatic = f->GetFilterMethod() == vtkConfocalRayCastFilter::AUTOMATIC_FILTER;
  s.Channels = volume.Channels;
  return s;
}

/// Per channel the raw values that [0, 1] stands for: ValueRange, or the channel's data range
/// (over every rank's piece when distributed).
void MakeValueScales(vtkConfocalRayCastFilter* f, vtkConfocalRayCastEngine& engine,
  const vtkConfocalRayCastEngine::Volume& volume, vtkMultiProcessController* controller,
  int& channels, cr::ValueScale scales[])
{
  double ranges[2 * MaxChannels];
  channels = volume.Channels;
  engine.AutomaticRanges(volume, ranges);
  if (controller)
  {
    vtkConfocalDistributedRendering::Unite(controller, channels, ranges);
  }
  for (int c = 0; c < channels; ++c)
  {
    double range[2] = { f->GetValueRange()[0], f->GetValueRange()[1] };
    if (!(range[1] > range[0]))
    {
      range[0] = ranges[2 * c];
      range[1] = ranges[2 * c + 1];
    }
    scales[c] = cr::ValueScale::FromRange(range[0], range[1]);
  }
}

/// The output image: its arrays and the target the engine writes into.
struct Output
{
  vtkSmartPointer<vtkFloatArray> Intensity;
  vtkSmartPointer<vtkFloatArray> Rgba;
  vtkSmartPointer<vtkFloatArray> Depth;
  cr::RenderTarget Target;

  /// The arrays of the last output (`kept`, which the filter holds) are written again when they
  /// have the size and no one else holds them any more (the pipeline released the old output
  /// before this execution; a consumer that kept a shallow copy keeps its picture): fresh
  /// pages for every picture cost their page faults.
  Output(int width, int height, int channels, bool depth, vtkSmartPointer<vtkFloatArray> kept[3])
  {
    const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
    this->Intensity =
      Array(kept[0], vtkConfocalStackMetadata::IntensityArrayName, channels, pixels);
    this->Rgba = Array(kept[1], "RGBA", 4, pixels);
    this->Depth = Array(kept[2], "Depth", 1, depth ? pixels : 0);
    this->Target.Width = width;
    this->Target.Height = height;
    this->Target.Intensity = this->Intensity->GetPointer(0);
    this->Target.Rgba = this->Rgba->GetPointer(0);
    this->Target.Depth = depth ? this->Depth->GetPointer(0) : nullptr;
  }

  static vtkSmartPointer<vtkFloatArray> Array(
    vtkSmartPointer<vtkFloatArray>& kept, const char* name, int components, vtkIdType tuples)
  {
    if (!(kept && kept->GetReferenceCount() == 1 && kept->GetNumberOfComponents() == components &&
          kept->GetNumberOfTuples() == tuples))
    {
      kept = vtkSmartPointer<vtkFloatArray>::New();
      kept->SetName(name);
      kept->SetNumberOfComponents(components);
      kept->SetNumberOfTuples(tuples);
    }
    return kept;
  }
};
} // namespace

void vtkConfocalRayCastFilter::vtkInternals::MakeTransferTables(cr::RenderSettings& settings)
{
  if (!(settings.IsCompositing() && settings.Opacity == cr::OpacityModel::TransferFunction))
  {
    return;
  }
  for (int c = 0; c < settings.Channels; ++c)
  {
    // The filter's functions are defined over normalised values.
    cr::TransferTable& table = this->Tables[c];
    vtkConfocalRayCastEngine::FillTransferTable(table, this->Opacity[c], this->Color[c], 0.0, 1.0);
    if (settings.Traversal == cr::TraversalMethod::Trilinear)
    {
      table.SetFixedLength(settings.SampleDistance);
    }
    settings.Tables[c] = &table;
  }
}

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
  // Under N MPI ranks: this rank's own voxels of the whole volume (none for an empty piece).
  vtkMultiProcessController* controller =
    vtkConfocalDistributedRendering::ControllerFor(outputVector->GetInformationObject(0));
  const bool root = !controller || controller->GetLocalProcessId() == 0;
  int whole[6], own[6];
  inputVector[0]->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const bool holdsVoxels = !controller || vtkConfocalPieces::OwnVoxels(input, whole, own);

  std::string error = CheckParameters(this);
  vtkConfocalRayCastEngine::Volume volume;
  if (error.empty() && holdsVoxels)
  {
    error = vtkConfocalRayCastEngine::DescribeVolume(
      input, this->GetInputArrayToProcess(0, inputVector), volume);
    if (error.empty() && controller)
    {
      error = vtkConfocalRayCastEngine::SetPiece(volume, own, whole);
    }
  }
  else if (error.empty() && root)
  {
    error = "MPI rank 0 holds none of the volume";
  }
  const int width = this->OutputSize[0], height = this->OutputSize[1];
  const cr::ViewParameters view = MakeView(this, volume.Geometry);
  if (error.empty() && holdsVoxels)
  {
    error = cr::RayCamera::Validate(view, width, height);
  }
  if (controller && !vtkConfocalDistributedRendering::AllOk(controller, error.empty()))
  {
    return fail(
      error.empty() ? "another MPI rank cannot render its piece (see its message)" : error);
  }
  if (!error.empty())
  {
    return fail(error);
  }
  const cr::RayCamera camera(view, width, height);

  cr::RenderSettings settings = MakeSettings(this, internals.Lights, volume, camera);
  // (The automatic choice, made by the engine, is read after the rendering; pieces of a
  // distributed volume keep the method asked for.)
  this->FilterMethodUsed = settings.Hanning.N > 0 && settings.Hanning.Radius > 0.0
    ? (settings.Hanning.Fast ? FAST_FILTER : EXACT_FILTER)
    : -1;
  cr::ValueScale scales[MaxChannels];
  MakeValueScales(this, internals.Engine, volume, controller, settings.Channels, scales);
  vtkConfocalRayCastEngine::ChooseChannelColors(
    input, settings.Channels, internals.ColorSet, internals.Colors, settings.ChannelColors);
  internals.MakeTransferTables(settings);

  vtkConfocalRayCastEngine::RenderControl control;
  control.PollAbort = [this] { return this->GetAbortExecute() != 0; };
  control.BandDone = [this](double done)
  {
    this->UpdateProgress(done);
    return false;
  };
  const double fastTolerance = vtkMath::RadiansFromDegrees(this->FastAngularTolerance);
  internals.Engine.SetFilteredVolumeMemoryLimit(
    static_cast<std::size_t>(this->FilteredVolumeMemoryLimit * 1048576.0));
  std::unique_ptr<Output> image;
  if (root)
  {
    image.reset(
      new Output(width, height, settings.Channels, this->ComputeDepth != 0, internals.Kept));
  }
  if (!controller)
  {
    if (!internals.Engine.Render(
          volume, camera, settings, scales, fastTolerance, image->Target, control))
    {
      output->Initialize(); // aborted: no partial image
      return 0;
    }
    if (this->FilterMethodUsed != -1)
    {
      this->FilterMethodUsed = internals.Engine.GetLastFilterWasFast() ? FAST_FILTER : EXACT_FILTER;
    }
  }
  else
  {
    // This rank's part of the rays (PieceSettings: no light from behind, AIP as SIP).
    const cr::RenderSettings piecewise = cr::PieceSettings(settings);
    vtkConfocalDistributedRendering::Partial& partial = internals.Partial;
    partial.Allocate(width, height, settings.Channels);
    bool rendered = true;
    if (holdsVoxels)
    {
      internals.PieceRgba.resize(static_cast<std::size_t>(width) * height * 4);
      cr::RenderTarget target = partial.Target();
      target.Rgba = internals.PieceRgba.data();
      rendered =
        internals.Engine.Render(volume, camera, piecewise, scales, fastTolerance, target, control);
      volume.Geometry.TraverseInWhole(partial.Box);
    }
    if (!vtkConfocalDistributedRendering::AllOk(controller, rendered))
    {
      output->Initialize(); // aborted on some rank: no partial image
      return 0;
    }
    // (Rank 0 composes, and holds voxels; so do the ranks that merge pictures on the way.)
    vtkConfocalDistributedRendering::Compose(controller,
      holdsVoxels ? volume.Geometry.WholeVolume() : volume.Geometry, camera, settings, partial,
      root ? image->Target : cr::RenderTarget());
  }

  if (!root)
  {
    output->Initialize(); // the picture is rank 0's
    return 1;
  }
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkPointData* pointData = output->GetPointData();
  pointData->Initialize();
  pointData->SetScalars(image->Intensity);
  pointData->AddArray(image->Rgba);
  if (this->ComputeDepth)
  {
    pointData->AddArray(image->Depth);
  }
  vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(input, settings.Channels);
  metadata.SpacingUnit = "pixel";
  metadata.WriteTo(output, image->Intensity);
  return 1;
}

void vtkConfocalRayCastFilter::GetLastFilterWork(double& samples, double& voxels) const
{
  const cr::FilterWork work = this->Internals->Engine.GetLastFilterWork();
  samples = work.Samples;
  voxels = work.Voxels;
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
      const cr::Rgb& rgb = this->Internals->Colors[c];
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
  for (const cr::PhongLight& light : this->Internals->Lights)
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
  os << indent << "ActivityRadius: " << this->ActivityRadius
     << (this->FilterUnits == VOXEL_UNITS ? " voxels\n" : " units of the smallest spacing\n");
  os << indent << "FilterUnits: " << this->GetFilterUnitsAsString() << "\n";
  os << indent << "FilterInterpolation: " << this->FilterInterpolation << "\n";
  os << indent << "FilterMethod: " << this->GetFilterMethodAsString() << "\n";
  os << indent << "FilterMethodUsed: " << this->FilterMethodUsed << "\n";
  os << indent << "FastAngularTolerance: " << this->FastAngularTolerance << " degrees\n";
  os << indent << "FilteredVolumeMemoryLimit: " << this->FilteredVolumeMemoryLimit << " MiB\n";
}

#include "vtkConfocalVolumeMapper.h"

#include "confocalPieceCompositing.h"
#include "confocalRayCamera.h"
#include "confocalRenderSettings.h"
#include "vtkConfocalDistributedRendering.h"
#include "vtkConfocalImageDisplay.h"
#include "vtkConfocalPieces.h"
#include "vtkConfocalRayCastEngine.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkConfocalVolumeMapper);

namespace cr = confocal::rendering;

namespace
{
constexpr int MaxChannels = cr::MaxChannels;
static_assert(MaxChannels == vtkConfocalVolumeMapper::MaximumNumberOfChannels, "");
// The mapper's enumerations are the kernel's, value for value (they are cast).
static_assert(static_cast<int>(cr::ProjectionMode::FirstIntensity) ==
      vtkConfocalVolumeMapper::FIRST_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::MaximumIntensity) ==
      vtkConfocalVolumeMapper::MAXIMUM_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::SumIntensity) == vtkConfocalVolumeMapper::SUM_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::AverageIntensity) ==
      vtkConfocalVolumeMapper::AVERAGE_INTENSITY &&
    static_cast<int>(cr::ProjectionMode::BackToFront) == vtkConfocalVolumeMapper::BACK_TO_FRONT &&
    static_cast<int>(cr::ProjectionMode::FrontToBack) == vtkConfocalVolumeMapper::FRONT_TO_BACK,
  "ProjectionModes");
static_assert(
  static_cast<int>(cr::TraversalMethod::Bresenham) == vtkConfocalVolumeMapper::BRESENHAM &&
    static_cast<int>(cr::TraversalMethod::Exact) == vtkConfocalVolumeMapper::EXACT &&
    static_cast<int>(cr::TraversalMethod::Trilinear) == vtkConfocalVolumeMapper::TRILINEAR,
  "Traversals");
static_assert(
  static_cast<int>(cr::OpacityModel::Transparency) == vtkConfocalVolumeMapper::TRANSPARENCY_MODEL &&
    static_cast<int>(cr::OpacityModel::TransferFunction) ==
      vtkConfocalVolumeMapper::TRANSFER_FUNCTION_MODEL,
  "OpacityModels");

/// The part of the viewport an image covers, in image pixels of the frame's sample distance.
struct ImageFootprint
{
  int ViewportSize[2] = { 1, 1 }; ///< the whole viewport in image pixels
  int Origin[2] = { 0, 0 };       ///< first image pixel covered
  int Size[2] = { 0, 0 };         ///< image pixels covered (0: nothing to cast)
};

/// The factor that makes the 99.9th percentile of the brightest component of the lit pixels
/// (RGBA floats) white; 1 for a black picture.
double AutomaticExposure(const float* rgba, std::size_t pixels)
{
  std::vector<float> lit;
  lit.reserve(pixels);
  for (std::size_t k = 0; k < pixels; ++k)
  {
    const float* p = rgba + 4 * k;
    const float brightest = std::max({ p[0], p[1], p[2] });
    if (brightest > 0.0f && std::isfinite(brightest))
    {
      lit.push_back(brightest);
    }
  }
  if (lit.empty())
  {
    return 1.0;
  }
  const std::size_t rank = std::min(lit.size() - 1, static_cast<std::size_t>(0.999 * lit.size()));
  std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(rank), lit.end());
  return 1.0 / static_cast<double>(lit[rank]);
}

/// Whether data of `extent` is a piece of the volume `whole` (WholeExtent; empty: not set).
bool IsPieceOf(const int whole[6], const int extent[6])
{
  return whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5] &&
    !std::equal(whole, whole + 6, extent);
}

/// The ranks drawing a distributed volume together: the global controller when there are
/// several (mpirun pvbatch, pvserver), else null.
vtkMultiProcessController* DistributedController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

/// The world box of the cells of the points `box` (extent) of `image`: half a spacing beyond
/// the points.
void CellBounds(vtkImageData* image, const int box[6], double bounds[6])
{
  for (int corner = 0; corner < 8; ++corner)
  {
    double xyz[3];
    image->TransformContinuousIndexToPhysicalPoint(
      box[(corner & 1) ? 1 : 0] + ((corner & 1) ? 0.5 : -0.5),
      box[(corner & 2) ? 3 : 2] + ((corner & 2) ? 0.5 : -0.5),
      box[(corner & 4) ? 5 : 4] + ((corner & 4) ? 0.5 : -0.5), xyz);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = corner ? std::min(bounds[2 * a], xyz[a]) : xyz[a];
      bounds[2 * a + 1] = corner ? std::max(bounds[2 * a + 1], xyz[a]) : xyz[a];
    }
  }
}

/// The rows of a 4 x 4 matrix times the column vector (x, y, z, 1).
void Transform(const double m[16], const double in[3], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3];
  }
}

/// The image pixels covered by the projection of the volume's box (its 8 corners, data
/// coordinates, through dataToNdc); the whole viewport when a corner is at or behind the eye.
ImageFootprint Footprint(const double dataToNdc[16], const double bounds[6], int width, int height)
{
  ImageFootprint f;
  f.ViewportSize[0] = width;
  f.ViewportSize[1] = height;
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  bool whole = false;
  for (int corner = 0; corner < 8 && !whole; ++corner)
  {
    const double p[3] = { bounds[corner & 1], bounds[2 + (corner >> 1 & 1)],
      bounds[4 + (corner >> 2 & 1)] };
    double h[4];
    Transform(dataToNdc, p, h);
    if (!(h[3] > 1e-12))
    {
      whole = true; // (behind the eye: the projection wraps)
      break;
    }
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], h[a] / h[3]);
      hi[a] = std::max(hi[a], h[a] / h[3]);
    }
  }
  const int size[2] = { width, height };
  for (int a = 0; a < 2; ++a)
  {
    int first = 0, last = size[a];
    if (!whole)
    {
      // NDC to image pixels, widened to whole pixels (a pixel whose centre is covered is cast).
      first = static_cast<int>(std::floor((lo[a] + 1.0) * 0.5 * size[a]));
      last = static_cast<int>(std::ceil((hi[a] + 1.0) * 0.5 * size[a]));
      first = std::max(first, 0);
      last = std::min(last, size[a]);
    }
    f.Origin[a] = first;
    f.Size[a] = std::max(last - first, 0);
  }
  return f;
}
} // namespace

//------------------------------------------------------------------------------
class vtkConfocalVolumeMapper::vtkInternals
{
public:
  vtkConfocalRayCastEngine Engine;
  vtkConfocalImageDisplay Display;
  vtkNew<vtkTimerLog> Timer;
  bool ColorSet[MaxChannels] = {};
  cr::Rgb Colors[MaxChannels];
  cr::TransferTable Tables[MaxChannels];
  /// Seconds per ray of the last frames (for the interactive image size); 0 before any.
  double SecondsPerRay = 0.0;
  /// SetWholeValueRange's ranges, per channel, if set.
  bool WholeRangeSet[MaxChannels] = {};
  double WholeRanges[MaxChannels][2] = {};
  /// The automatic exposure of the last still frame (0: none yet).
  double AutomaticExposure = 0.0;
  std::string LastError; ///< so that a broken input is reported once, not every frame

  // Per-frame buffers, reused.
  std::vector<float> Intensity, Rgba, MaxDistance, ZBuffer;
  std::vector<unsigned char> Image;
  vtkConfocalDistributedRendering::Partial Partial; ///< (composed under MPI)

  void Error(vtkConfocalVolumeMapper* self, const std::string& message)
  {
    if (message != this->LastError)
    {
      vtkErrorWithObjectMacro(self, "Cannot render: " << message);
      this->LastError = message;
    }
  }

  /// vtkConfocalPieces::OwnVoxels of a piece, kept while the piece and the whole extent are the
  /// same: it reads every point's ghost flag, which at every frame made 2-rank frames slower
  /// than 1-rank ones (docs/distributed.md).
  bool OwnVoxels(vtkImageData* piece, const int whole[6], int own[6])
  {
    if (piece != this->OwnPiece || piece->GetMTime() != this->OwnTime ||
      !std::equal(whole, whole + 6, this->OwnWhole))
    {
      this->OwnHeld = vtkConfocalPieces::OwnVoxels(piece, whole, this->Own);
      this->OwnPiece = piece;
      this->OwnTime = piece->GetMTime();
      std::copy(whole, whole + 6, this->OwnWhole);
    }
    std::copy(this->Own, this->Own + 6, own);
    return this->OwnHeld;
  }

private:
  vtkImageData* OwnPiece = nullptr;
  vtkMTimeType OwnTime = 0;
  int OwnWhole[6] = { 0, -1, 0, -1, 0, -1 };
  int Own[6] = { 0, -1, 0, -1, 0, -1 };
  bool OwnHeld = false;
};

//------------------------------------------------------------------------------
vtkConfocalVolumeMapper::vtkConfocalVolumeMapper()
  : Internals(new vtkInternals)
{
  this->BlendMode = COMPOSITE_BLEND;
}

vtkConfocalVolumeMapper::~vtkConfocalVolumeMapper() = default;

const char* vtkConfocalVolumeMapper::GetModeAsString() const
{
  static const char* const names[] = { "FIP", "MIP", "SIP", "AIP", "BtF", "FtB" };
  return names[this->Mode];
}

void vtkConfocalVolumeMapper::SetBlendMode(int mode)
{
  int ours;
  switch (mode)
  {
    case COMPOSITE_BLEND:
      ours = this->Mode == FRONT_TO_BACK ? FRONT_TO_BACK : BACK_TO_FRONT;
      break;
    case MAXIMUM_INTENSITY_BLEND:
      ours = MAXIMUM_INTENSITY;
      break;
    case AVERAGE_INTENSITY_BLEND:
      ours = AVERAGE_INTENSITY;
      break;
    case ADDITIVE_BLEND:
      ours = SUM_INTENSITY;
      break;
    default:
      vtkErrorMacro("Blend mode " << mode
                                  << " has no meaning in the paper's model (composite, maximum, "
                                     "average and additive do)");
      return;
  }
  this->Superclass::SetBlendMode(mode);
  this->SetMode(ours);
}

double vtkConfocalVolumeMapper::GetEffectiveExposure() const
{
  return this->Exposure > 0.0 ? this->Exposure : this->Internals->AutomaticExposure;
}

void vtkConfocalVolumeMapper::SetChannelColor(int c, double r, double g, double b)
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

void vtkConfocalVolumeMapper::RemoveAllChannelColors()
{
  std::fill(this->Internals->ColorSet, this->Internals->ColorSet + MaxChannels, false);
  this->Modified();
}

vtkIdType vtkConfocalVolumeMapper::GetFilteredVolumeBytes()
{
  return static_cast<vtkIdType>(this->Internals->Engine.GetFilteredVolumeBytes());
}

vtkIdType vtkConfocalVolumeMapper::GetNumberOfFreedFilteredBricks()
{
  return static_cast<vtkIdType>(this->Internals->Engine.GetNumberOfFreedFilteredBricks());
}

int vtkConfocalVolumeMapper::GetFilterMethodUsed()
{
  if (!(this->NeighbourhoodSize > 0 && this->ActivityRadius > 0.0) || this->LastCastTime <= 0.0)
  {
    return -1;
  }
  return this->Internals->Engine.GetLastFilterWasFast() ? FAST_FILTER : EXACT_FILTER;
}

int vtkConfocalVolumeMapper::GetNumberOfBlockGridBuilds()
{
  return this->Internals->Engine.GetNumberOfBlockGridBuilds();
}

int vtkConfocalVolumeMapper::GetNumberOfFilteredVolumeStarts()
{
  return this->Internals->Engine.GetNumberOfFilteredVolumeStarts();
}

void vtkConfocalVolumeMapper::ReleaseFilteredVolume()
{
  this->Internals->Engine.ReleaseFilteredVolume();
}

double* vtkConfocalVolumeMapper::GetBounds()
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (input && IsPieceOf(this->WholeExtent, input->GetExtent()) && DistributedController())
  {
    CellBounds(input, this->WholeExtent, this->Bounds); // (with voxels of its own or not)
    return this->Bounds;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return this->Superclass::GetBounds();
  }
  if (!this->GetPieceBounds(this->Bounds))
  {
    vtkMath::UninitializeBounds(this->Bounds); // (a piece without voxels of its own)
  }
  return this->Bounds;
}

bool vtkConfocalVolumeMapper::GetPieceBounds(double bounds[6])
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  int box[6];
  input->GetExtent(box);
  if (IsPieceOf(this->WholeExtent, box) &&
    !this->Internals->OwnVoxels(input, this->WholeExtent, box))
  {
    return false;
  }
  CellBounds(input, box, bounds);
  return true;
}

//------------------------------------------------------------------------------
void vtkConfocalVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Display.ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
namespace
{
/// The renderer's switched-on lights in data coordinates (dataFromWorld); a headlight along
/// the view when none is on.
std::vector<cr::PhongLight> SceneLights(
  vtkRenderer* ren, vtkMatrix4x4* dataFromWorld, const cr::RayCamera& camera)
{
  std::vector<cr::PhongLight> lights;
  vtkLightCollection* collection = ren->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    double position[4] = { 0, 0, 0, 1 }, focal[4] = { 0, 0, 0, 1 };
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    double p[4], f[4];
    dataFromWorld->MultiplyPoint(position, p);
    dataFromWorld->MultiplyPoint(focal, f);
    cr::PhongLight phong;
    phong.Intensity = light->GetIntensity();
    phong.Positional = light->GetPositional() != 0;
    phong.Vector = phong.Positional ? confocal::Vec3(p[0] / p[3], p[1] / p[3], p[2] / p[3])
                                    : confocal::Vec3(p[0] / p[3] - f[0] / f[3],
                                        p[1] / p[3] - f[1] / f[3], p[2] / p[3] - f[2] / f[3]);
    if (phong.Positional || confocal::Norm(phong.Vector) > 0.0)
    {
      lights.push_back(phong);
    }
  }
  if (lights.empty())
  {
    cr::PhongLight headlight;
    headlight.Vector = -camera.GetForward();
    headlight.Intensity = 1.0;
    lights.push_back(headlight);
  }
  return lights;
}
} // namespace

//------------------------------------------------------------------------------
void vtkConfocalVolumeMapper::SetWholeValueRange(int c, double low, double high)
{
  if (c < 0 || c >= MaxChannels)
  {
    vtkErrorMacro("SetWholeValueRange: channel " << c << " outside [0, " << MaxChannels - 1 << "]");
    return;
  }
  vtkInternals& internals = *this->Internals;
  if (!internals.WholeRangeSet[c] || internals.WholeRanges[c][0] != low ||
    internals.WholeRanges[c][1] != high)
  {
    internals.WholeRangeSet[c] = true;
    internals.WholeRanges[c][0] = low;
    internals.WholeRanges[c][1] = high;
    this->Modified();
  }
}

void vtkConfocalVolumeMapper::RemoveWholeValueRanges()
{
  std::fill(this->Internals->WholeRangeSet, this->Internals->WholeRangeSet + MaxChannels, false);
}

//------------------------------------------------------------------------------
int vtkConfocalVolumeMapper::GetRequiredGhostLevels(bool shade) const
{
  cr::RenderSettings s;
  s.Mode = static_cast<cr::ProjectionMode>(this->Mode);
  s.Traversal = static_cast<cr::TraversalMethod>(this->Traversal);
  s.Shade = shade;
  s.Hanning.N = this->NeighbourhoodSize;
  s.Hanning.Radius = this->ActivityRadius;
  s.Hanning.Interpolate = this->FilterInterpolation != 0;
  return vtkConfocalRayCastEngine::GhostLevels(s);
}

//------------------------------------------------------------------------------
void vtkConfocalVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& internals = *this->Internals;
  internals.Timer->StartTimer();
  this->TimeToDraw = 0.0;

  // The volume: the input, updated, and the array chosen by the scalar mode.
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input)
  {
    internals.Error(this, "the input is not image data");
    return;
  }
  if (vtkAlgorithm* producer = this->GetInputAlgorithm())
  {
    producer->UpdateWholeExtent();
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  vtkConfocalRayCastEngine::Volume volume;
  std::string error = cellFlag ? std::string("cell scalars are not supported (point data only)")
                               : vtkConfocalRayCastEngine::DescribeVolume(input, scalars, volume);
  // A piece of a distributed volume: only its own voxels. Under MPI every rank takes part in
  // the frame, with voxels of its own or none (ranks: the ranks drawing the volume together).
  const int* whole = this->WholeExtent;
  const bool piece = IsPieceOf(whole, input->GetExtent());
  vtkMultiProcessController* ranks = piece ? DistributedController() : nullptr;
  bool holds = true;
  if (piece)
  {
    int own[6];
    holds = internals.OwnVoxels(input, whole, own);
    if (!holds)
    {
      if (!ranks)
      {
        return;
      }
      error.clear(); // (an empty piece has nothing to describe)
    }
    else if (error.empty())
    {
      error = vtkConfocalRayCastEngine::SetPiece(volume, own, whole);
    }
  }
  vtkRenderWindow* window = ren->GetRenderWindow();
  vtkCamera* vtkcamera = ren->GetActiveCamera();
  if (error.empty() && (!window || !vtkcamera))
  {
    error = "the renderer has no window or camera";
  }

  // The image: the viewport at the frame's sample distance, the part the volume covers.
  int width = 0, height = 0, left = 0, bottom = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &left, &bottom);
  const bool interactive = vol->GetAllocatedRenderTime() < 1.0;
  double distance = this->ImageSampleDistance;
  if (interactive && this->AutoAdjustSampleDistances && internals.SecondsPerRay > 0.0)
  {
    // Rays the budget affords at the last frames' cost; the distance that gives that many.
    const double rays = vol->GetAllocatedRenderTime() / internals.SecondsPerRay;
    const double needed = std::sqrt(static_cast<double>(width) * height / std::max(rays, 1.0));
    distance = std::min(std::max(needed, this->ImageSampleDistance),
      std::max(this->MaximumImageSampleDistance, this->ImageSampleDistance));
  }

  // Under MPI the ranks agree on the frame (one reduction): whether every rank can draw, the
  // sample distance of the slowest, and the channels, which decide how the ranks' pictures are
  // composed. IceT's ordered "over" composes one channel of BtF or FtB; the other modes (maxima,
  // sums, first values) and several channels (each with its own transparency) are composed
  // here, from the ranks' float pictures, on rank 0, which draws the whole picture.
  bool composeRanks = false;
  int channels = volume.Channels;
  const bool root = !ranks || ranks->GetLocalProcessId() == 0;
  if (ranks)
  {
    if (error.empty() && root && !holds)
    {
      error = "MPI rank 0 holds none of the volume";
    }
    double mine[3] = { error.empty() ? 0.0 : 1.0, distance,
      holds ? static_cast<double>(volume.Channels) : 0.0 };
    double all[3] = { 0.0, 0.0, 0.0 };
    ranks->AllReduce(mine, all, 3, vtkCommunicator::MAX_OP);
    if (all[0] > 0.0 && error.empty())
    {
      error = "another MPI rank cannot draw its piece (see its message)";
    }
    distance = all[1];
    channels = static_cast<int>(all[2]);
    composeRanks = channels > 1 || (this->Mode != BACK_TO_FRONT && this->Mode != FRONT_TO_BACK);
  }
  if (!error.empty())
  {
    internals.Error(this, error);
    return;
  }
  if (width < 1 || height < 1 || (!holds && !composeRanks))
  {
    return;
  }
  const int imageWidth = std::max(1, static_cast<int>(width / distance));
  const int imageHeight = std::max(1, static_cast<int>(height / distance));

  // The camera in data coordinates: world-to-NDC of the view (as OpenGL draws the window) times
  // the volume's matrix.
  vtkNew<vtkMatrix4x4> dataToNdc, ndcToData, dataFromWorld;
  vtkMatrix4x4::Multiply4x4(vtkcamera->GetCompositeProjectionTransformMatrix(
                              static_cast<double>(width) / height, -1.0, 1.0),
    vol->GetMatrix(), dataToNdc);
  vtkMatrix4x4::Invert(dataToNdc, ndcToData);
  vtkMatrix4x4::Invert(vol->GetMatrix(), dataFromWorld);
  // The rays of the volume's footprint: a piece's own voxels', or, composed here, the whole
  // volume's, as rank 0 finds it (every rank casts the same rays).
  double bounds[6];
  if (composeRanks)
  {
    volume.Geometry.Bounds(bounds);
  }
  else
  {
    volume.Geometry.TraverseBounds(bounds);
  }
  ImageFootprint footprint;
  if (!composeRanks || root)
  {
    footprint = Footprint(dataToNdc->GetData(), bounds, imageWidth, imageHeight);
  }
  if (composeRanks)
  {
    int shared[4] = { footprint.Origin[0], footprint.Origin[1], footprint.Size[0],
      footprint.Size[1] };
    ranks->Broadcast(shared, 4, 0);
    footprint.Origin[0] = shared[0];
    footprint.Origin[1] = shared[1];
    footprint.Size[0] = shared[2];
    footprint.Size[1] = shared[3];
  }
  this->LastImageSize[0] = footprint.Size[0];
  this->LastImageSize[1] = footprint.Size[1];
  this->LastImageSampleDistance = distance;
  this->LastFrameInteractive = interactive;
  if (footprint.Size[0] < 1 || footprint.Size[1] < 1)
  {
    return; // (the volume is outside the view)
  }
  const double window4[4] = { 2.0 * footprint.Origin[0] / imageWidth - 1.0,
    2.0 * (footprint.Origin[0] + footprint.Size[0]) / imageWidth - 1.0,
    2.0 * footprint.Origin[1] / imageHeight - 1.0,
    2.0 * (footprint.Origin[1] + footprint.Size[1]) / imageHeight - 1.0 };
  double eyeWorld[4] = { 0, 0, 0, 1 }, eye[4];
  vtkcamera->GetPosition(eyeWorld);
  dataFromWorld->MultiplyPoint(eyeWorld, eye);
  cr::RayCamera camera;
  error = cr::RayCamera::FromProjection(ndcToData->GetData(),
    confocal::Vec3(eye[0] / eye[3], eye[1] / eye[3], eye[2] / eye[3]),
    vtkcamera->GetParallelProjection() != 0, window4, footprint.Size[0], footprint.Size[1], camera);
  if (!error.empty())
  {
    internals.Error(this, error);
    return;
  }
  internals.LastError.clear();
  if (!holds)
  {
    // (Composed here.) No voxels on this rank: an empty picture to the composition.
    vtkConfocalDistributedRendering::Partial& nothing = internals.Partial;
    nothing.Allocate(footprint.Size[0], footprint.Size[1], channels);
    if (vtkConfocalDistributedRendering::AllOk(ranks, true)) // (false: a frame abandoned)
    {
      vtkConfocalDistributedRendering::Compose(
        ranks, volume.Geometry, camera, cr::RenderSettings(), nothing, cr::RenderTarget());
    }
    return;
  }

  // Settings: the paper's model, the property's shading and transfer functions.
  vtkVolumeProperty* property = vol->GetProperty();
  cr::RenderSettings s;
  const int nc = volume.Channels;
  const double unit = volume.Geometry.VoxelUnit;
  s.Mode = static_cast<cr::ProjectionMode>(this->Mode);
  s.Traversal = static_cast<cr::TraversalMethod>(this->Traversal);
  s.Opacity = static_cast<cr::OpacityModel>(this->OpacityModel);
  s.Threshold = static_cast<float>(this->Threshold);
  s.Transparency = static_cast<float>(this->Transparency);
  s.BackgroundIntensity = static_cast<float>(this->BackgroundIntensity);
  s.BackgroundEverywhere = false;
  s.SampleDistance = this->SampleDistance * unit;
  s.Shade = s.IsCompositing() && property->GetShade(0) != 0;
  s.Material.AmbientIntensity = 1.0;
  s.Material.Ambient = property->GetAmbient(0);
  s.Material.Diffuse = property->GetDiffuse(0);
  s.Material.Specular = property->GetSpecular(0);
  s.Material.Shininess = property->GetSpecularPower(0);
  if (s.Shade)
  {
    s.Lights = SceneLights(ren, dataFromWorld, camera);
  }
  s.EarlyTermination = this->EarlyRayTermination != 0;
  s.TerminationTolerance = this->TerminationTolerance;
  s.SkipEmptySpace = this->EmptySpaceSkipping != 0;
  s.Hanning.N = this->NeighbourhoodSize;
  s.Hanning.Units = this->FilterUnits == VOXEL_UNITS ? confocal::filters::HanningUnits::Voxel
                                                     : confocal::filters::HanningUnits::Physical;
  s.Hanning.Interpolate = this->FilterInterpolation != 0;
  s.Hanning.Radius = this->ActivityRadius * (this->FilterUnits == VOXEL_UNITS ? 1.0 : unit);
  s.Hanning.Fast = this->FilterMethod != EXACT_FILTER;
  s.Hanning.Automatic = this->FilterMethod == AUTOMATIC_FILTER;
  s.Channels = nc;
  vtkConfocalRayCastEngine::ChooseChannelColors(
    input, nc, internals.ColorSet, internals.Colors, s.ChannelColors);
  cr::ValueScale scales[MaxChannels];
  double ranges[MaxChannels][2];
  double automatic[2 * MaxChannels];
  bool automaticFound = false;
  const bool independent = property->GetIndependentComponents() != 0;
  // RGB functions set with SetColor (GetRGBTransferFunction would make a default one). ParaView
  // sets component 0's only, so its multichannel stacks keep their channel colours.
  bool componentColours = property->GetColorChannels(0) == 3;
  for (int c = 1; c < nc; ++c)
  {
    componentColours = componentColours && independent && property->GetColorChannels(c) == 3;
  }
  for (int c = 0; c < nc; ++c)
  {
    double* range = ranges[c];
    range[0] = this->ValueRange[0];
    range[1] = this->ValueRange[1];
    if (!(range[1] > range[0]) && piece && internals.WholeRangeSet[c])
    {
      range[0] = internals.WholeRanges[c][0];
      range[1] = internals.WholeRanges[c][1];
    }
    if (!(range[1] > range[0]))
    {
      if (!automaticFound)
      {
        internals.Engine.AutomaticRanges(volume, automatic);
        automaticFound = true;
      }
      range[0] = automatic[2 * c];
      range[1] = automatic[2 * c + 1];
    }
    scales[c] = cr::ValueScale::FromRange(range[0], range[1]);
    // One channel: the property's colour map (and opacity); several: the channel colours, or
    // the property's colour maps per component when every shown component has one.
    const int component = independent ? c : 0;
    const bool transfer = s.IsCompositing() && s.Opacity == cr::OpacityModel::TransferFunction;
    vtkColorTransferFunction* colour = nullptr;
    if (this->UseColorTransferFunction && componentColours)
    {
      colour = property->GetRGBTransferFunction(c);
    }
    if (transfer || colour)
    {
      vtkConfocalRayCastEngine::FillTransferTable(internals.Tables[c],
        transfer ? property->GetScalarOpacity(component) : nullptr, colour, range[0], range[1],
        property->GetScalarOpacityUnitDistance(component));
      if (transfer && s.Traversal == cr::TraversalMethod::Trilinear)
      {
        internals.Tables[c].SetFixedLength(s.SampleDistance);
      }
      s.Tables[c] = &internals.Tables[c];
    }
  }

  // Opaque geometry drawn before the volume stops the rays: the depth buffer over the image's
  // footprint (window pixels), read at each ray's pixel centre and turned into a distance.
  const std::size_t rays = static_cast<std::size_t>(footprint.Size[0]) * footprint.Size[1];
  cr::RenderTarget target;
  target.Width = footprint.Size[0];
  target.Height = footprint.Size[1];
  internals.Intensity.resize(rays * static_cast<std::size_t>(nc));
  internals.Rgba.resize(rays * 4);
  target.Intensity = internals.Intensity.data();
  target.Rgba = internals.Rgba.data();
  if (this->IntermixIntersectingGeometry && ren->GetNumberOfPropsRendered() > 0)
  {
    const double scaleX = static_cast<double>(width) / imageWidth;
    const double scaleY = static_cast<double>(height) / imageHeight;
    const int x0 = static_cast<int>(footprint.Origin[0] * scaleX);
    const int y0 = static_cast<int>(footprint.Origin[1] * scaleY);
    const int x1 = std::min(
      width, static_cast<int>(std::ceil((footprint.Origin[0] + footprint.Size[0]) * scaleX)));
    const int y1 = std::min(
      height, static_cast<int>(std::ceil((footprint.Origin[1] + footprint.Size[1]) * scaleY)));
    const int zw = x1 - x0, zh = y1 - y0;
    internals.ZBuffer.resize(static_cast<std::size_t>(zw) * zh);
    window->GetZbufferData(
      left + x0, bottom + y0, left + x1 - 1, bottom + y1 - 1, internals.ZBuffer.data());
    internals.MaxDistance.resize(rays);
    const double* m = ndcToData->GetData();
    for (int j = 0; j < target.Height; ++j)
    {
      for (int i = 0; i < target.Width; ++i)
      {
        // The window pixel under the ray's centre, and its depth.
        const double px = (footprint.Origin[0] + i + 0.5) * scaleX;
        const double py = (footprint.Origin[1] + j + 0.5) * scaleY;
        const int zx = std::min(std::max(static_cast<int>(px) - x0, 0), zw - 1);
        const int zy = std::min(std::max(static_cast<int>(py) - y0, 0), zh - 1);
        const double depth = internals.ZBuffer[static_cast<std::size_t>(zy) * zw + zx];
        float stop = std::numeric_limits<float>::infinity();
        if (depth < 1.0)
        {
          confocal::Vec3 origin, direction;
          camera.PixelRay(i, j, origin, direction);
          const double ndc[4] = { 2.0 * px / width - 1.0, 2.0 * py / height - 1.0,
            2.0 * depth - 1.0, 1.0 };
          double h[4];
          for (int r = 0; r < 4; ++r)
          {
            h[r] = m[4 * r] * ndc[0] + m[4 * r + 1] * ndc[1] + m[4 * r + 2] * ndc[2] + m[4 * r + 3];
          }
          const confocal::Vec3 point(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
          stop = static_cast<float>(std::max(confocal::Dot(point - origin, direction), 0.0));
        }
        internals.MaxDistance[static_cast<std::size_t>(j) * target.Width + i] = stop;
      }
    }
    target.MaxDistance = internals.MaxDistance.data();
  }

  // Cast, then draw; an abandoned frame draws nothing.
  vtkConfocalRayCastEngine::RenderControl control;
  control.BandDone = [window](double) { return window->CheckAbortStatus() != 0; };
  // While the camera moves, the Hanning fast path keeps the volume it filtered for the last
  // direction (filtering it again for every frame's direction costs seconds).
  internals.Engine.SetKeepFilterDirections(interactive && this->AutoAdjustSampleDistances);
  internals.Engine.SetFilteredVolumeMemoryLimit(
    static_cast<std::size_t>(this->FilteredVolumeMemoryLimit * 1048576.0));
  const double tolerance = vtkMath::RadiansFromDegrees(this->FastAngularTolerance);
  vtkNew<vtkTimerLog> cast;
  cast->StartTimer();
  bool completed = true;
  if (!composeRanks)
  {
    completed = internals.Engine.Render(volume, camera, s, scales, tolerance, target, control);
  }
  else
  {
    // This rank's part of the rays, then the ranks' parts composed on the way to rank 0.
    const cr::RenderSettings piecewise = cr::PieceSettings(s);
    vtkConfocalDistributedRendering::Partial& partial = internals.Partial;
    partial.Allocate(target.Width, target.Height, nc);
    cr::RenderTarget part = partial.Target();
    part.Rgba = target.Rgba;
    part.MaxDistance = target.MaxDistance;
    completed =
      internals.Engine.Render(volume, camera, piecewise, scales, tolerance, part, control);
    volume.Geometry.TraverseInWhole(partial.Box);
    completed = vtkConfocalDistributedRendering::AllOk(ranks, completed);
    if (completed)
    {
      vtkConfocalDistributedRendering::Compose(ranks, volume.Geometry.WholeVolume(), camera, s,
        partial, root ? target : cr::RenderTarget());
    }
  }
  cast->StopTimer();
  this->LastCastTime = cast->GetElapsedTime();
  if (!completed)
  {
    return;
  }
  internals.SecondsPerRay = this->LastCastTime / static_cast<double>(rays);
  if (composeRanks && !root)
  {
    return; // (rank 0 draws the composed picture)
  }

  // Premultiplied 8-bit RGBA: compositing as cast; projections as light of opacity equal to
  // their brightest component (SIP per length of the volume's diagonal); times the exposure.
  const bool compositing = s.IsCompositing();
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const float projectionScale = s.Mode == cr::ProjectionMode::SumIntensity && diagonal > 0.0
    ? static_cast<float>(1.0 / diagonal)
    : 1.0f;
  const cr::TransferTable* colourTable = nc == 1 ? s.Tables[0] : nullptr;
  float* light = internals.Rgba.data();
  for (std::size_t k = 0; k < rays && !compositing; ++k)
  {
    float* rgba = light + 4 * k;
    if (colourTable && colourTable->HasColor())
    {
      const float v = std::min(std::max(internals.Intensity[k] * projectionScale, 0.0f), 1.0f);
      colourTable->GetColor(v, rgba);
      for (int q = 0; q < 3; ++q)
      {
        rgba[q] *= v;
      }
    }
    else
    {
      for (int q = 0; q < 3; ++q)
      {
        rgba[q] *= projectionScale;
      }
    }
  }
  if (!(this->Exposure > 0.0) && (!interactive || !(internals.AutomaticExposure > 0.0)))
  {
    // (A piece drawn for IceT's "over" sees only its part of the picture, whose exposure would
    // differ between ranks; rank 0 holds the whole of a composed one.)
    internals.AutomaticExposure = piece && !composeRanks ? 1.0 : AutomaticExposure(light, rays);
  }
  const float exposure = static_cast<float>(this->GetEffectiveExposure());
  internals.Image.resize(rays * 4);
  auto byte = [](float x)
  {
    x = x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; // (NaN to 0)
    return static_cast<unsigned char>(x * 255.0f + 0.5f);
  };
  for (std::size_t k = 0; k < rays; ++k)
  {
    const float* rgba = light + 4 * k;
    unsigned char* out = &internals.Image[4 * k];
    float drawn[3];
    for (int q = 0; q < 3; ++q)
    {
      drawn[q] = rgba[q] * exposure;
      out[q] = byte(drawn[q]);
    }
    out[3] = byte(compositing ? rgba[3] : std::max({ drawn[0], drawn[1], drawn[2] }));
    if (piece && out[3] == 0 && (out[0] | out[1] | out[2]))
    {
      // Light without opacity (I0 through clear voxels): IceT skips pixels of alpha 0 as empty;
      // 1/255 keeps them at a cost of at most 1/255 to what lies behind.
      out[3] = 1;
    }
  }

  // The image quad at the depth of the volume's nearest corner (in front of the eye), so that
  // geometry nearer than the whole volume hides it.
  double nearest = 1.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { bounds[corner & 1], bounds[2 + (corner >> 1 & 1)],
      bounds[4 + (corner >> 2 & 1)] };
    double h[4];
    Transform(dataToNdc->GetData(), p, h);
    nearest = h[3] > 1e-12 ? std::min(nearest, 0.5 * (h[2] / h[3] + 1.0)) : 0.0;
  }
  const float depth = static_cast<float>(std::min(std::max(nearest, 1e-6), 1.0));
  int viewportSize[2] = { imageWidth, imageHeight };
  int inUse[2] = { footprint.Size[0], footprint.Size[1] };
  int origin[2] = { footprint.Origin[0], footprint.Origin[1] };
  internals.Display.Draw(
    ren, viewportSize, origin, inUse, depth, distance != 1.0, internals.Image.data());

  internals.Timer->StopTimer();
  this->TimeToDraw = internals.Timer->GetElapsedTime();
}

//------------------------------------------------------------------------------
void vtkConfocalVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  static const char* const traversals[] = { "Bresenham", "Exact", "Trilinear" };
  os << indent << "Traversal: " << traversals[this->Traversal] << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << ", " << this->ValueRange[1]
     << (this->ValueRange[1] > this->ValueRange[0] ? "\n" : " (per-channel data range)\n");
  os << indent << "OpacityModel: "
     << (this->OpacityModel == TRANSPARENCY_MODEL ? "Transparency" : "TransferFunction") << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Transparency: " << this->Transparency << "\n";
  os << indent << "BackgroundIntensity: " << this->BackgroundIntensity << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
  os << indent << "Exposure: " << this->Exposure << (this->Exposure > 0.0 ? "\n" : " (automatic: ")
     << this->GetEffectiveExposure() << (this->Exposure > 0.0 ? "" : ")\n");
  for (int c = 0; c < MaxChannels; ++c)
  {
    if (this->Internals->ColorSet[c])
    {
      const cr::Rgb& rgb = this->Internals->Colors[c];
      os << indent << "ChannelColor " << c << ": (" << rgb[0] << ", " << rgb[1] << ", " << rgb[2]
         << ")\n";
    }
  }
  os << indent << "NeighbourhoodSize: " << this->NeighbourhoodSize
     << (this->NeighbourhoodSize > 0 ? "\n" : " (filter off)\n");
  os << indent << "ActivityRadius: " << this->ActivityRadius
     << (this->FilterUnits == VOXEL_UNITS ? " voxels\n" : " units of the smallest spacing\n");
  os << indent << "FilterUnits: " << (this->FilterUnits == VOXEL_UNITS ? "Voxel" : "Physical")
     << "\n";
  os << indent << "FilterInterpolation: " << (this->FilterInterpolation ? "On" : "Off") << "\n";
  static const char* const methods[] = { "Exact", "Fast", "Automatic" };
  os << indent << "FilterMethod: " << methods[this->FilterMethod] << "\n";
  os << indent << "FastAngularTolerance: " << this->FastAngularTolerance << " degrees\n";
  os << indent << "FilteredVolumeMemoryLimit: " << this->FilteredVolumeMemoryLimit << " MiB\n";
  os << indent
     << "FreedFilteredBricks: " << this->Internals->Engine.GetNumberOfFreedFilteredBricks() << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "TerminationTolerance: " << this->TerminationTolerance << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "IntermixIntersectingGeometry: " << this->IntermixIntersectingGeometry << "\n";
  os << indent << "UseColorTransferFunction: " << this->UseColorTransferFunction << "\n";
  os << indent << "LastImageSize: " << this->LastImageSize[0] << " x " << this->LastImageSize[1]
     << "\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "LastFrameInteractive: " << this->LastFrameInteractive << "\n";
  os << indent << "LastCastTime: " << this->LastCastTime << " s\n";
}

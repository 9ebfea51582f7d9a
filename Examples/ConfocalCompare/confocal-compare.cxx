// confocal-compare: surface fitting (Marching Cubes, the paper's Fig. 9) against direct volume
// rendering (Fig. 15) of the same stack, side by side, with times, sizes and, on the phantom,
// errors against the ground truth. See `confocal-compare --help` and docs/compare.md.
#include "confocalCompareOptions.h"
#include "confocalComparePicture.h"
#include "confocalOtsu.h"
#include "confocalPhantomModel.h"
#include "confocalProgramSupport.h"
#include "confocalStackInput.h"

#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalPseudocolorFilter.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"
#include "vtkIntensityProjectionFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkLight.h"
#include "vtkMarchingCubes.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <type_traits>

namespace
{
using confocal::Json;
using confocal::RunError;
using Member = std::pair<std::string, std::string>;

class Stopwatch
{
public:
  double Lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - this->Start).count();
    this->Start = now;
    return seconds;
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

std::string Vector(const double* v)
{
  return Json::Array({ Json::Number(v[0]), Json::Number(v[1]), Json::Number(v[2]) });
}

std::string Fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

/// Otsu's threshold t of a channel (class 0: values <= t) and the smallest value above it.
struct OtsuClasses
{
  double Threshold = 0.0;
  double NextValue = 0.0;
};

// One bin per integer for integer data (skimage's rule), 256 bins over the range otherwise (and
// for integer ranges wider than 2^24).
template <typename T>
OtsuClasses ChannelOtsu(const T* values, std::size_t count, std::size_t stride)
{
  OtsuClasses classes;
  bool done = false;
  if constexpr (std::is_integral<T>::value)
  {
    try
    {
      classes.Threshold =
        confocal::OtsuThreshold(confocal::IntegerHistogram(values, count, stride));
      done = true;
    }
    catch (const std::invalid_argument&)
    {
      // a range too wide for one bin per value: binned below
    }
  }
  if (!done)
  {
    classes.Threshold =
      confocal::OtsuThreshold(confocal::BinnedHistogram(values, count, stride, 256));
  }
  classes.NextValue = confocal::SmallestAbove(values, count, stride, classes.Threshold);
  return classes;
}

OtsuClasses OtsuOfChannel(vtkDataArray* scalars, int channel)
{
  const std::size_t count = static_cast<std::size_t>(scalars->GetNumberOfTuples());
  const std::size_t stride = static_cast<std::size_t>(scalars->GetNumberOfComponents());
  const void* data = scalars->GetVoidPointer(0);
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(
        return ChannelOtsu(static_cast<const VTK_TT*>(data) + channel, count, stride));
      default:
        break;
    }
  }
  catch (const std::invalid_argument& e)
  {
    throw RunError(std::string("cannot compute Otsu's threshold: ") + e.what());
  }
  throw RunError(
    std::string("Otsu's threshold: unsupported type ") + scalars->GetDataTypeAsString());
}

// The renderer's settings, the same for the input and for the phantom's clean volume.
void Configure(vtkConfocalRayCastFilter* caster, const confocal::CompareOptions& o,
  const double range[2], double threshold, vtkCamera* camera, const double light[4])
{
  caster->SetMode(
    confocal::ParseChoice(o.Mode, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode"));
  caster->SetTraversal(
    confocal::ParseChoice(o.Traversal, { "bresenham", "exact", "trilinear" }, "--traversal"));
  caster->SetOutputSize(o.Size[0], o.Size[1]);
  caster->SetValueRange(range[0], range[1]);
  caster->SetThreshold(std::clamp((threshold - range[0]) / (range[1] - range[0]), 0.0, 1.0));
  caster->SetTransparency(o.Transparency);
  caster->SetBackgroundIntensity(o.Background);
  caster->SetShade(o.Shade);
  caster->SetAmbientLightIntensity(o.Phong[0]);
  caster->SetAmbient(o.Phong[1]);
  caster->SetDiffuse(o.Phong[2]);
  caster->SetSpecular(o.Phong[3]);
  caster->SetSpecularPower(o.Phong[4]);
  caster->RemoveAllLights();
  caster->AddDirectionalLight(light[0], light[1], light[2], light[3]);
  caster->SetCamera(camera);
  caster->SetNeighbourhoodSize(o.Neighbourhood);
  caster->SetActivityRadius(o.ActivityRadius);
}

// One pseudocolour picture of an image's channels (automatic windows, default colours).
vtkSmartPointer<vtkImageData> Colour(vtkImageData* image, confocal::ErrorCollector* errors)
{
  vtkNew<vtkConfocalPseudocolorFilter> colour;
  errors->Watch(colour);
  colour->SetInputData(image);
  colour->Update();
  errors->Check();
  return colour->GetOutput();
}

struct DistanceStatistics
{
  double Mean = 0.0, Rms = 0.0, Max = 0.0;
};

// |signed distance| of every surface point to the phantom's true boundary; the distances are
// kept on the surface as the point array "SignedDistance".
DistanceStatistics SurfaceDistance(
  vtkPolyData* surface, const confocal::filters::PhantomModel& model)
{
  const vtkIdType n = surface->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("SignedDistance");
  distance->SetNumberOfTuples(n);
  vtkPoints* points = surface->GetPoints();
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        double p[3];
        points->GetPoint(i, p);
        distance->SetValue(i, model.SignedDistance({ p[0], p[1], p[2] }));
      }
    });
  DistanceStatistics s;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = std::abs(distance->GetValue(i));
    s.Mean += d;
    s.Rms += d * d;
    s.Max = std::max(s.Max, d);
  }
  if (n > 0)
  {
    s.Mean /= static_cast<double>(n);
    s.Rms = std::sqrt(s.Rms / static_cast<double>(n));
  }
  surface->GetPointData()->AddArray(distance);
  return s;
}

// PSNR of an image against a reference, peak = the reference's maximum (normalised units).
double Psnr(vtkImageData* image, vtkImageData* reference)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkDataArray* b = reference->GetPointData()->GetScalars();
  double sum = 0.0, peak = 0.0;
  const vtkIdType n = a->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = a->GetComponent(i, 0) - b->GetComponent(i, 0);
    sum += d * d;
    peak = std::max(peak, b->GetComponent(i, 0));
  }
  const double mse = sum / static_cast<double>(n);
  return mse > 0.0 && peak > 0.0 ? 10.0 * std::log10(peak * peak / mse) : HUGE_VAL;
}

std::size_t Bytes(vtkDataObject* data)
{
  return static_cast<std::size_t>(data->GetActualMemorySize()) * 1024;
}

std::size_t PeakResidentBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

void WriteText(const std::string& fileName, const std::string& text)
{
  if (fileName == "-")
  {
    std::cout << text;
    return;
  }
  const std::string temporary = fileName + ".partial";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out)
    {
      std::remove(temporary.c_str());
      throw RunError(fileName + ": cannot write");
    }
  }
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw RunError(fileName + ": cannot write (rename failed)");
  }
}

std::string Megabytes(std::size_t bytes)
{
  return Fixed(static_cast<double>(bytes) / 1e6, 1) + " MB";
}

// One comparison, step by step: each step reads what the ones before it made and adds its own
// results (and times) for the picture and the report at the end.
class Comparison
{
public:
  explicit Comparison(const confocal::CompareOptions& options)
    : Options(options)
  {
    this->Progress->SetEnabled(options.Progress);
  }

  void ReadStack();
  void FitSurface();
  void PlaceCameraAndLight();
  void RenderSurface();
  void RenderVolume();
  void ProjectAlongZ();
  void CompareWithGroundTruth();
  void WriteOutputs();
  void Report();

private:
  std::string ModeName() const;
  std::string MarkdownReport() const;
  std::string JsonReport() const;

  const confocal::CompareOptions& Options;
  vtkNew<confocal::ErrorCollector> Errors;
  vtkNew<confocal::ProgressBar> Progress;
  Stopwatch Total, Clock;
  std::vector<Member> Times;

  // The stack and the channel both reconstructions show.
  vtkSmartPointer<vtkAlgorithm> Source;
  vtkConfocalPhantomSource* Phantom = nullptr; // the source, when it is the phantom
  std::string Input;
  vtkImageData* Volume = nullptr;
  vtkSmartPointer<vtkImageData> Channel;
  double Range[2] = { 0.0, 1.0 };
  int Dims[3] = { 0, 0, 0 };

  // Surface fitting.
  double Otsu = 0.0, Iso = 0.0;
  vtkSmartPointer<vtkPolyData> Surface;
  double CubesTime = 0.0, SmoothTime = 0.0, FirstFrame = 0.0, Frame = 0.0;
  vtkSmartPointer<vtkImageData> SurfacePicture;

  // The scene both share: one vtkCamera object and one light (direction towards it, intensity).
  vtkNew<vtkCamera> Camera;
  double Light[4] = { 0.0, 0.0, 1.0, 1.0 };

  // Direct volume rendering.
  double Threshold = 0.0;
  vtkNew<vtkConfocalRayCastFilter> Caster;
  double DvrTime = 0.0;
  vtkSmartPointer<vtkImageData> DvrPicture;

  // Fig. 9's 2D views: the AIP and MIP along z of every channel.
  std::vector<vtkSmartPointer<vtkImageData>> Projections;
  std::vector<double> ProjectionSeconds;

  // Agreement with the phantom's ground truth.
  std::vector<Member> Truth;
  std::string DistanceText = "n/a (not the phantom)", PsnrText = "n/a (not the phantom)";
};

void Comparison::ReadStack()
{
  this->Source = confocal::MakeStackSource(this->Options.Input);
  this->Phantom = vtkConfocalPhantomSource::SafeDownCast(this->Source);
  this->Input = confocal::StackInputName(this->Options.Input);
  this->Errors->Watch(this->Source);
  this->Progress->Watch(this->Source, this->Phantom ? "phantom" : "reading");
  this->Source->Update();
  this->Progress->Finish();
  this->Errors->Check();
  this->Volume = vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(0));
  if (!this->Volume || !this->Volume->GetPointData()->GetScalars() ||
    this->Volume->GetNumberOfPoints() == 0)
  {
    throw RunError(this->Input + ": no voxels were read");
  }
  this->Times.emplace_back("read", Json::Number(this->Clock.Lap()));
  vtkDataArray* scalars = this->Volume->GetPointData()->GetScalars();
  const int channels = scalars->GetNumberOfComponents();
  if (this->Options.Channel >= channels)
  {
    throw confocal::UsageError("--channel: " + std::to_string(this->Options.Channel) +
      " is not a channel of " + this->Input + ", which has " + std::to_string(channels));
  }
  vtkNew<vtkImageExtractComponents> extract;
  extract->SetInputData(this->Volume);
  extract->SetComponents(this->Options.Channel);
  extract->Update();
  this->Channel = extract->GetOutput();
  scalars->GetFiniteRange(this->Range, this->Options.Channel);
  if (!(this->Range[1] > this->Range[0]))
  {
    throw RunError(this->Input + ": channel " + std::to_string(this->Options.Channel) +
      " is constant (" + Fixed(this->Range[0], 3) + "): there is no surface to fit");
  }
  this->Volume->GetDimensions(this->Dims);
}

void Comparison::FitSurface()
{
  // The iso-value: the user's, or halfway between Otsu's threshold t and the next data value,
  // so that the surface separates Otsu's classes (values <= t, values > t) even when t is a
  // data value (a binary volume's t is its background value).
  const OtsuClasses classes =
    OtsuOfChannel(this->Volume->GetPointData()->GetScalars(), this->Options.Channel);
  this->Otsu = classes.Threshold;
  this->Times.emplace_back("otsu", Json::Number(this->Clock.Lap()));
  this->Iso =
    this->Options.Iso ? *this->Options.Iso : 0.5 * (classes.Threshold + classes.NextValue);
  this->Threshold = this->Options.Threshold ? *this->Options.Threshold : this->Iso;

  // Marching Cubes, then optional windowed-sinc smoothing.
  vtkNew<vtkMarchingCubes> cubes;
  this->Errors->Watch(cubes);
  this->Progress->Watch(cubes, "surface");
  cubes->SetInputData(this->Channel);
  cubes->SetValue(0, this->Iso);
  cubes->ComputeNormalsOn();
  cubes->ComputeScalarsOff();
  cubes->Update();
  this->Progress->Finish();
  this->Errors->Check();
  this->CubesTime = this->Clock.Lap();
  this->Surface = cubes->GetOutput();
  if (this->Options.Smooth > 0 && this->Surface->GetNumberOfPolys() > 0)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputData(this->Surface);
    smooth->SetNumberOfIterations(this->Options.Smooth);
    smooth->SetPassBand(this->Options.PassBand);
    smooth->BoundarySmoothingOff();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOn();
    smooth->NormalizeCoordinatesOn();
    vtkNew<vtkPolyDataNormals> normals; // the smoothed points need new normals
    normals->SetInputConnection(smooth->GetOutputPort());
    normals->SplittingOff();
    normals->ConsistencyOff();
    this->Errors->Watch(smooth);
    this->Errors->Watch(normals);
    normals->Update();
    this->Errors->Check();
    this->Surface = normals->GetOutput();
    this->SmoothTime = this->Clock.Lap();
  }
}

void Comparison::PlaceCameraAndLight()
{
  confocal::SetProjection(this->Camera, this->Options.Camera);
  this->Caster->SetCamera(this->Camera);
  this->Caster->SetOutputSize(this->Options.Size[0], this->Options.Size[1]);
  this->Caster->ResetCamera(this->Channel);
  confocal::TurnDefaultView(this->Camera, this->Options.Camera, this->Options.Camera.Azimuth);
  confocal::SetExplicitCamera(this->Camera, this->Options.Camera);
  if (this->Options.Light)
  {
    std::copy(this->Options.Light->begin(), this->Options.Light->end(), this->Light);
  }
  else
  {
    for (int a = 0; a < 3; ++a) // a headlight
    {
      this->Light[a] = this->Camera->GetPosition()[a] - this->Camera->GetFocalPoint()[a];
    }
  }
  this->Clock.Lap();
}

// The surface, rendered by VTK's OpenGL with the shared camera and light; the first frame and
// a second one timed.
void Comparison::RenderSurface()
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->Surface);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetInterpolationToPhong();
  property->SetColor(1.0, 1.0, 1.0);
  property->SetAmbientColor(this->Options.Phong[0], this->Options.Phong[0],
    this->Options.Phong[0]); // VTK's ambient: a * colour
  property->SetAmbient(this->Options.Phong[1]);
  property->SetDiffuse(this->Options.Phong[2]);
  property->SetSpecular(this->Options.Phong[3]);
  property->SetSpecularPower(this->Options.Phong[4]);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOff();
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(this->Light[0], this->Light[1], this->Light[2]); // shines from +L to 0
  light->SetIntensity(this->Light[3]);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AutomaticLightCreationOff();
  renderer->AddLight(light);
  renderer->TwoSidedLightingOn();
  renderer->AddActor(actor);
  renderer->SetActiveCamera(this->Camera);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(this->Options.Size[0], this->Options.Size[1]);
  window->AddRenderer(renderer);
  window->Render();
  this->FirstFrame = this->Clock.Lap();
  window->Render();
  this->Frame = this->Clock.Lap();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  this->SurfacePicture = vtkSmartPointer<vtkImageData>::New();
  this->SurfacePicture->DeepCopy(grab->GetOutput());
  this->Clock.Lap();
}

void Comparison::RenderVolume()
{
  Configure(this->Caster, this->Options, this->Range, this->Threshold, this->Camera, this->Light);
  this->Caster->SetInputData(this->Channel);
  this->Errors->Watch(this->Caster);
  this->Progress->Watch(this->Caster, "rendering");
  this->Caster->Update();
  this->Progress->Finish();
  this->Errors->Check();
  this->DvrTime = this->Clock.Lap();
  this->DvrPicture = Colour(this->Caster->GetOutput(), this->Errors);
}

void Comparison::ProjectAlongZ()
{
  for (int mode : { vtkIntensityProjectionFilter::AVERAGE, vtkIntensityProjectionFilter::MAXIMUM })
  {
    vtkNew<vtkIntensityProjectionFilter> projection;
    this->Errors->Watch(projection);
    projection->SetInputData(this->Volume);
    projection->SetAxis(2);
    projection->SetMode(mode);
    projection->Update();
    this->Errors->Check();
    this->ProjectionSeconds.push_back(this->Clock.Lap());
    this->Projections.push_back(Colour(projection->GetOutput(), this->Errors));
  }
}

// On the phantom: the surface's distance to the true boundary; the DVR's PSNR against the same
// rendering of the phantom's clean volume, and what the Hanning filter gained.
void Comparison::CompareWithGroundTruth()
{
  if (!this->Phantom)
  {
    return;
  }
  const confocal::filters::PhantomModel* model = this->Phantom->GetModel();
  if (!model)
  {
    throw RunError("the phantom has no model");
  }
  const DistanceStatistics d = SurfaceDistance(this->Surface, *model);
  this->Times.emplace_back("surface_distance", Json::Number(this->Clock.Lap()));
  this->Truth.emplace_back("surface_distance_um",
    Json::Object(
      { { "mean", Json::Number(d.Mean) }, { "rms", Json::Number(d.Rms) },
        { "max", Json::Number(d.Max) },
        { "points", Json::Number(static_cast<double>(this->Surface->GetNumberOfPoints())) } },
      4));
  // No "|" in the text: it goes into a Markdown table cell.
  this->DistanceText = "distance to the true boundary: mean " + Fixed(d.Mean, 3) + " µm, RMS " +
    Fixed(d.Rms, 3) + " µm, max " + Fixed(d.Max, 3) + " µm";
  if (!this->Phantom->GetNoise())
  {
    this->Truth.emplace_back("dvr_psnr_db", "null");
    this->PsnrText = "n/a (a noise-free preset)";
    return;
  }
  vtkNew<vtkConfocalPhantomSource> clean;
  clean->SetParameters(this->Phantom->GetParameters());
  clean->NoiseOff();
  vtkNew<vtkImageExtractComponents> cleanChannel;
  cleanChannel->SetInputConnection(clean->GetOutputPort());
  cleanChannel->SetComponents(this->Options.Channel);
  // The truth: the clean volume rendered without the Hanning filter.
  vtkNew<vtkConfocalRayCastFilter> reference;
  Configure(reference, this->Options, this->Range, this->Threshold, this->Camera, this->Light);
  reference->SetNeighbourhoodSize(0);
  reference->SetInputConnection(cleanChannel->GetOutputPort());
  this->Errors->Watch(clean);
  this->Errors->Watch(reference);
  reference->Update();
  this->Errors->Check();
  const double psnr = Psnr(this->Caster->GetOutput(), reference->GetOutput());
  this->Times.emplace_back("dvr_clean_reference", Json::Number(this->Clock.Lap()));
  this->Truth.emplace_back("dvr_psnr_db", Json::Number(psnr));
  this->PsnrText = "PSNR " + Fixed(psnr, 2) + " dB vs the clean volume's rendering";
  if (this->Options.Neighbourhood > 0)
  {
    // What the filter gained: the same noisy volume rendered without it.
    vtkNew<vtkConfocalRayCastFilter> unfiltered;
    Configure(unfiltered, this->Options, this->Range, this->Threshold, this->Camera, this->Light);
    unfiltered->SetNeighbourhoodSize(0);
    unfiltered->SetInputData(this->Channel);
    this->Errors->Watch(unfiltered);
    unfiltered->Update();
    this->Errors->Check();
    const double before = Psnr(unfiltered->GetOutput(), reference->GetOutput());
    this->Times.emplace_back("dvr_unfiltered", Json::Number(this->Clock.Lap()));
    this->Truth.emplace_back("dvr_psnr_unfiltered_db", Json::Number(before));
    this->PsnrText = "PSNR " + Fixed(psnr, 2) + " dB with the Hanning filter, " + Fixed(before, 2) +
      " dB without, vs the clean volume's rendering";
  }
}

std::string Comparison::ModeName() const
{
  if (this->Options.Mode == "btf" || this->Options.Mode == "ftb")
  {
    return this->Options.Mode == "btf" ? "BtF" : "FtB";
  }
  std::string name = this->Options.Mode;
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return name;
}

// The picture (surface | DVR over AIP | MIP, each labelled), the single panels, the surface.
void Comparison::WriteOutputs()
{
  const int w = this->Options.Size[0], h = this->Options.Size[1];
  const double* spacing = this->Volume->GetSpacing();
  const double aspect = (this->Dims[0] * spacing[0]) / (this->Dims[1] * spacing[1]);
  confocal::Canvas canvas(2 * w, 2 * h);
  canvas.Paste(this->SurfacePicture, 0, h);
  canvas.Paste(this->DvrPicture, w, h);
  canvas.PasteFitted(this->Projections[0], aspect, 0, 0, w, h);
  canvas.PasteFitted(this->Projections[1], aspect, w, 0, w, h);
  // Labels wrapped to their panel (w - 8 pixels), so that none runs into the next panel.
  const int font = std::max(10, std::min(w, h) / 24);
  const int labelWidth = w - 8;
  int top = canvas.DrawWrappedLabel("Surface: Marching Cubes, iso " + Fixed(this->Iso, 1) +
      (this->Options.Iso ? "" : " (Otsu)") +
      (this->Options.Smooth ? ", smoothed " + std::to_string(this->Options.Smooth) : ""),
    4, 2 * h - 2, font, labelWidth);
  canvas.DrawWrappedLabel(std::to_string(this->Surface->GetNumberOfPolys()) + " triangles, " +
      Fixed(this->CubesTime + this->SmoothTime, 2) + " s + " + Fixed(this->Frame, 3) + " s/frame",
    4, top - 2, font, labelWidth);
  top = canvas.DrawWrappedLabel("Volume: " + this->ModeName() + ", t " +
      Fixed(this->Options.Transparency, 2) + ", I0 " + Fixed(this->Options.Background, 2) +
      (this->Options.Shade ? ", Phong" : ""),
    w + 4, 2 * h - 2, font, labelWidth);
  canvas.DrawWrappedLabel("threshold " + Fixed(this->Threshold, 1) +
      (this->Options.Neighbourhood > 0
          ? ", Hanning n " + std::to_string(this->Options.Neighbourhood) + ", r " +
            Fixed(this->Options.ActivityRadius, 1)
          : std::string()) +
      ", " + Fixed(this->DvrTime, 2) + " s",
    w + 4, top - 2, font, labelWidth);
  canvas.DrawLabel("AIP along z", 4, h - 2, font);
  canvas.DrawLabel("MIP along z", w + 4, h - 2, font);
  confocal::WritePicture(canvas.ToImage(), this->Options.Output);
  if (!this->Options.Panels.empty())
  {
    const std::pair<const char*, vtkImageData*> panels[] = { { "surface", this->SurfacePicture },
      { "dvr", this->DvrPicture }, { "aip", this->Projections[0] },
      { "mip", this->Projections[1] } };
    for (const auto& panel : panels)
    {
      confocal::Canvas single(w, h);
      if (panel.second == this->SurfacePicture.Get() || panel.second == this->DvrPicture.Get())
      {
        single.Paste(panel.second, 0, 0);
      }
      else
      {
        single.PasteFitted(panel.second, aspect, 0, 0, w, h);
      }
      confocal::WritePicture(single.ToImage(), this->Options.Panels + "-" + panel.first + ".png");
    }
  }
  if (!this->Options.Surface.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    this->Errors->Watch(writer);
    writer->SetInputData(this->Surface);
    writer->SetFileName(this->Options.Surface.c_str());
    if (!writer->Write())
    {
      this->Errors->Check(this->Options.Surface);
      throw RunError(this->Options.Surface + ": cannot write the surface");
    }
  }
  this->Times.emplace_back("write", Json::Number(this->Clock.Lap()));
  this->Times.emplace_back("total", Json::Number(this->Total.Lap()));
}

std::string Comparison::JsonReport() const
{
  const double triangles = static_cast<double>(this->Surface->GetNumberOfPolys());
  const std::vector<Member> surface = { { "iso", Json::Number(this->Iso) },
    { "iso_source", Json::String(this->Options.Iso ? "user" : "otsu") },
    { "otsu", Json::Number(this->Otsu) },
    { "smoothing_iterations", Json::Number(this->Options.Smooth) },
    { "triangles", Json::Number(triangles) },
    { "points", Json::Number(static_cast<double>(this->Surface->GetNumberOfPoints())) },
    { "memory_bytes", Json::Number(static_cast<double>(Bytes(this->Surface))) },
    { "time_s",
      Json::Object({ { "marching_cubes", Json::Number(this->CubesTime) },
                     { "smoothing", Json::Number(this->SmoothTime) },
                     { "first_frame", Json::Number(this->FirstFrame) },
                     { "frame", Json::Number(this->Frame) } },
        4) } };
  const std::vector<Member> dvr = { { "mode", Json::String(this->Options.Mode) },
    { "traversal", Json::String(this->Options.Traversal) },
    { "threshold", Json::Number(this->Threshold) },
    { "value_range", Json::Array({ Json::Number(this->Range[0]), Json::Number(this->Range[1]) }) },
    { "transparency", Json::Number(this->Options.Transparency) },
    { "background_intensity", Json::Number(this->Options.Background) },
    { "shade", this->Options.Shade ? "true" : "false" },
    { "hanning",
      this->Options.Neighbourhood > 0
        ? Json::Object({ { "neighbourhood", Json::Number(this->Options.Neighbourhood) },
                         { "activity_radius", Json::Number(this->Options.ActivityRadius) } },
            4)
        : "null" },
    { "memory_bytes", Json::Number(static_cast<double>(Bytes(this->Caster->GetOutput()))) },
    { "time_s", Json::Object({ { "render", Json::Number(this->DvrTime) } }, 4) } };
  vtkCamera* camera = this->Camera;
  const std::vector<Member> report = { { "input", Json::String(this->Input) },
    { "channel", Json::Number(this->Options.Channel) },
    { "dimensions",
      Json::Array({ Json::Number(this->Dims[0]), Json::Number(this->Dims[1]),
        Json::Number(this->Dims[2]) }) },
    { "spacing_um", Vector(this->Volume->GetSpacing()) },
    { "volume_memory_bytes", Json::Number(static_cast<double>(Bytes(this->Volume))) },
    { "surface", Json::Object(surface, 2) }, { "dvr", Json::Object(dvr, 2) },
    { "projections_time_s",
      Json::Object({ { "aip", Json::Number(this->ProjectionSeconds[0]) },
                     { "mip", Json::Number(this->ProjectionSeconds[1]) } },
        2) },
    { "ground_truth", this->Truth.empty() ? "null" : Json::Object(this->Truth, 2) },
    { "camera",
      Json::Object(
        { { "position", Vector(camera->GetPosition()) },
          { "focal_point", Vector(camera->GetFocalPoint()) },
          { "view_up", Vector(camera->GetViewUp()) },
          { "projection", Json::String(this->Options.Camera.Parallel ? "parallel" : "central") },
          { "view_angle", Json::Number(camera->GetViewAngle()) },
          { "parallel_scale", Json::Number(camera->GetParallelScale()) } },
        2) },
    { "light",
      Json::Object(
        { { "direction", Vector(this->Light) }, { "intensity", Json::Number(this->Light[3]) } },
        2) },
    { "panel_size",
      Json::Array({ Json::Number(this->Options.Size[0]), Json::Number(this->Options.Size[1]) }) },
    { "output", Json::String(this->Options.Output) },
    { "threads", Json::Number(vtkSMPTools::GetEstimatedNumberOfThreads()) },
    { "peak_rss_bytes", Json::Number(static_cast<double>(PeakResidentBytes())) },
    { "timings_s", Json::Object(this->Times, 2) } };
  return Json::Object(report) + "\n";
}

std::string Comparison::MarkdownReport() const
{
  const std::string hanning = this->Options.Neighbourhood > 0
    ? ", Hanning n = " + std::to_string(this->Options.Neighbourhood) +
      ", r = " + Fixed(this->Options.ActivityRadius, 1)
    : std::string();
  std::ostringstream md;
  md << "| " << this->Input << ", channel " << this->Options.Channel << " (" << this->Dims[0]
     << " × " << this->Dims[1] << " × " << this->Dims[2] << ", " << Megabytes(Bytes(this->Volume))
     << ") | surface fitting (Marching Cubes) | direct volume rendering (" << this->ModeName()
     << ") |\n"
     << "| --- | --- | --- |\n"
     << "| parameters | iso " << Fixed(this->Iso, 2)
     << (this->Options.Iso ? "" : " (Otsu's threshold " + Fixed(this->Otsu, 2) + ")") << ", "
     << (this->Options.Smooth ? std::to_string(this->Options.Smooth) + " smoothing iterations"
                              : "no smoothing")
     << " | threshold " << Fixed(this->Threshold, 2) << ", t "
     << Fixed(this->Options.Transparency, 2) << ", I0 " << Fixed(this->Options.Background, 2)
     << ", " << this->Options.Traversal << (this->Options.Shade ? ", Phong" : "") << hanning
     << " |\n"
     << "| time | " << Fixed(this->CubesTime, 3) << " s Marching Cubes"
     << (this->Options.Smooth ? " + " + Fixed(this->SmoothTime, 3) + " s smoothing" : "") << "; "
     << Fixed(this->Frame, 4) << " s per frame (first " << Fixed(this->FirstFrame, 3) << " s) | "
     << Fixed(this->DvrTime, 3) << " s per " << this->Options.Size[0] << " × "
     << this->Options.Size[1] << " image |\n"
     << "| size | " << this->Surface->GetNumberOfPolys() << " triangles, "
     << Megabytes(Bytes(this->Surface)) << " | " << Megabytes(Bytes(this->Caster->GetOutput()))
     << " image, voxels read in place |\n"
     << "| agreement with the ground truth | " << this->DistanceText << " | " << this->PsnrText
     << " |\n"
     << "\nAxis projections along z (AIP, MIP, every channel): "
     << Fixed(this->ProjectionSeconds[0], 3) << " s, " << Fixed(this->ProjectionSeconds[1], 3)
     << " s. Peak memory " << Megabytes(PeakResidentBytes()) << ", "
     << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads.\n";
  return md.str();
}

void Comparison::Report()
{
  if (!this->Options.Json.empty())
  {
    WriteText(this->Options.Json, this->JsonReport());
  }
  if (!this->Options.Markdown.empty())
  {
    WriteText(this->Options.Markdown, this->MarkdownReport());
  }
}

int Run(const confocal::CompareOptions& o)
{
  if (!std::getenv("DISPLAY"))
  {
    throw RunError("no X display for VTK's OpenGL surface rendering: run under xvfb-run -a");
  }
  vtkConfocalThreads::UseParallelBackend(o.Threads);
  Comparison comparison(o);
  comparison.ReadStack();
  comparison.FitSurface();
  comparison.PlaceCameraAndLight();
  comparison.RenderSurface();
  comparison.RenderVolume();
  comparison.ProjectAlongZ();
  comparison.CompareWithGroundTruth();
  comparison.WriteOutputs();
  comparison.Report();
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  confocal::CompareOptions options;
  std::string help;
  try
  {
    confocal::ParseCompareOptions(argc, argv, options, help);
    if (options.Help)
    {
      std::cout << help;
      return 0;
    }
    if (options.Version)
    {
      std::cout << "confocal-compare " << CONFOCALDVR_VERSION << "\n";
      return 0;
    }
    return Run(options);
  }
  catch (const confocal::UsageError& e)
  {
    std::cerr << "confocal-compare: " << e.what() << "\n"
              << "Try 'confocal-compare --help'.\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "confocal-compare: " << e.what() << "\n";
    return 1;
  }
}

// confocal-compare: surface fitting (Marching Cubes, the paper's Fig. 9) against direct volume
// rendering (Fig. 15) of the same stack, side by side, with times, sizes and, on the phantom,
// errors against the ground truth. See `confocal-compare --help` and docs/compare.md.
#include "confocalCompareOptions.h"
#include "confocalComparePicture.h"
#include "confocalOtsu.h"
#include "confocalPhantomModel.h"
#include "confocalProgramSupport.h"

#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalPseudocolorFilter.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalStackReader.h"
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
#include "vtkStringArray.h"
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

// The phantom (no INPUT) or the stack reader.
vtkSmartPointer<vtkAlgorithm> MakeSource(
  const confocal::CompareOptions& o, vtkSmartPointer<vtkConfocalPhantomSource>& phantom)
{
  if (o.Inputs.empty())
  {
    std::string known;
    bool found = false;
    for (int i = 0; i < vtkConfocalPhantomSource::GetNumberOfPresets(); ++i)
    {
      const std::string name = vtkConfocalPhantomSource::GetPresetName(i);
      known += (i ? ", " : "") + name;
      found = found || name == o.Phantom;
    }
    if (!found)
    {
      throw confocal::UsageError("--phantom: unknown preset '" + o.Phantom + "' (" + known + ")");
    }
    phantom = vtkSmartPointer<vtkConfocalPhantomSource>::New();
    phantom->SetPreset(o.Phantom.c_str());
    phantom->SetSeed(o.Seed);
    if (o.Spacing)
    {
      phantom->SetSpacing(o.Spacing->data());
    }
    return phantom;
  }
  auto reader = vtkSmartPointer<vtkConfocalStackReader>::New();
  if (o.FileRange)
  {
    reader->SetFilePattern(o.Inputs.front().c_str());
    reader->SetFileRange((*o.FileRange)[0], (*o.FileRange)[1]);
  }
  else if (o.Inputs.size() == 1)
  {
    reader->SetFileName(o.Inputs.front().c_str());
  }
  else
  {
    vtkNew<vtkStringArray> names;
    for (const std::string& name : o.Inputs)
    {
      names->InsertNextValue(name);
    }
    reader->SetFileNames(names);
  }
  if (o.Spacing)
  {
    reader->SetDataSpacing(o.Spacing->data());
    reader->OverrideSpacingOn();
  }
  reader->SetTimePoint(o.Frame);
  return reader;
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

int Run(const confocal::CompareOptions& o)
{
  if (!std::getenv("DISPLAY"))
  {
    throw RunError("no X display for VTK's OpenGL surface rendering: run under xvfb-run -a");
  }
  vtkConfocalThreads::UseParallelBackend(o.Threads);
  vtkNew<confocal::ErrorCollector> errors;
  vtkNew<confocal::ProgressBar> progress;
  progress->SetEnabled(o.Progress);
  Stopwatch total, clock;
  std::vector<Member> times;

  // The stack and the channel both reconstructions show.
  vtkSmartPointer<vtkConfocalPhantomSource> phantom;
  vtkSmartPointer<vtkAlgorithm> source = MakeSource(o, phantom);
  const std::string input = o.Inputs.empty() ? "phantom:" + o.Phantom
                                             : o.Inputs.front() +
      (o.Inputs.size() > 1 ? " (+" + std::to_string(o.Inputs.size() - 1) + " files)" : "");
  errors->Watch(source);
  progress->Watch(source, o.Inputs.empty() ? "phantom" : "reading");
  source->Update();
  progress->Finish();
  errors->Check();
  vtkImageData* volume = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  if (!volume || !volume->GetPointData()->GetScalars() || volume->GetNumberOfPoints() == 0)
  {
    throw RunError(input + ": no voxels were read");
  }
  times.emplace_back("read", Json::Number(clock.Lap()));
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  const int channels = scalars->GetNumberOfComponents();
  if (o.Channel >= channels)
  {
    throw confocal::UsageError("--channel: " + std::to_string(o.Channel) + " is not a channel of " +
      input + ", which has " + std::to_string(channels));
  }
  vtkNew<vtkImageExtractComponents> extract;
  extract->SetInputData(volume);
  extract->SetComponents(o.Channel);
  extract->Update();
  vtkImageData* channel = extract->GetOutput();
  double range[2];
  scalars->GetFiniteRange(range, o.Channel);
  if (!(range[1] > range[0]))
  {
    throw RunError(input + ": channel " + std::to_string(o.Channel) + " is constant (" +
      Fixed(range[0], 3) + "): there is no surface to fit");
  }
  int dims[3];
  volume->GetDimensions(dims);

  // The iso-value: the user's, or halfway between Otsu's threshold t and the next data value,
  // so that the surface separates Otsu's classes (values <= t, values > t) even when t is a
  // data value (a binary volume's t is its background value).
  const OtsuClasses classes = OtsuOfChannel(scalars, o.Channel);
  const double otsu = classes.Threshold;
  times.emplace_back("otsu", Json::Number(clock.Lap()));
  const double iso = o.Iso ? *o.Iso : 0.5 * (classes.Threshold + classes.NextValue);
  const double threshold = o.Threshold ? *o.Threshold : iso;

  // Surface fitting: Marching Cubes, optional windowed-sinc smoothing.
  vtkNew<vtkMarchingCubes> cubes;
  errors->Watch(cubes);
  progress->Watch(cubes, "surface");
  cubes->SetInputData(channel);
  cubes->SetValue(0, iso);
  cubes->ComputeNormalsOn();
  cubes->ComputeScalarsOff();
  cubes->Update();
  progress->Finish();
  errors->Check();
  const double cubesTime = clock.Lap();
  vtkSmartPointer<vtkPolyData> surface = cubes->GetOutput();
  double smoothTime = 0.0;
  if (o.Smooth > 0 && surface->GetNumberOfPolys() > 0)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputData(surface);
    smooth->SetNumberOfIterations(o.Smooth);
    smooth->SetPassBand(o.PassBand);
    smooth->BoundarySmoothingOff();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOn();
    smooth->NormalizeCoordinatesOn();
    vtkNew<vtkPolyDataNormals> normals; // the smoothed points need new normals
    normals->SetInputConnection(smooth->GetOutputPort());
    normals->SplittingOff();
    normals->ConsistencyOff();
    errors->Watch(smooth);
    errors->Watch(normals);
    normals->Update();
    errors->Check();
    surface = normals->GetOutput();
    smoothTime = clock.Lap();
  }
  const vtkIdType triangles = surface->GetNumberOfPolys();

  // The camera both use (one vtkCamera object) and the one light.
  vtkNew<vtkCamera> camera;
  camera->SetParallelProjection(o.Parallel);
  camera->SetViewAngle(o.ViewAngle);
  vtkNew<vtkConfocalRayCastFilter> caster;
  caster->SetCamera(camera);
  caster->SetOutputSize(o.Size[0], o.Size[1]);
  caster->ResetCamera(channel);
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  if (o.Zoom != 1.0)
  {
    o.Parallel ? camera->Zoom(o.Zoom) : camera->Dolly(o.Zoom);
  }
  if (o.FocalPoint)
  {
    camera->SetFocalPoint(o.FocalPoint->data());
  }
  if (o.CameraPosition)
  {
    camera->SetPosition(o.CameraPosition->data());
  }
  if (o.ViewUp)
  {
    camera->SetViewUp(o.ViewUp->data());
  }
  double light[4] = { 0.0, 0.0, 1.0, 1.0 };
  if (o.Light)
  {
    std::copy(o.Light->begin(), o.Light->end(), light);
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      light[a] = camera->GetPosition()[a] - camera->GetFocalPoint()[a]; // a headlight
    }
  }
  clock.Lap();

  // The surface, rendered by VTK's OpenGL with that camera and light.
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetInterpolationToPhong();
  property->SetColor(1.0, 1.0, 1.0);
  property->SetAmbientColor(o.Phong[0], o.Phong[0], o.Phong[0]); // VTK's ambient: a * colour
  property->SetAmbient(o.Phong[1]);
  property->SetDiffuse(o.Phong[2]);
  property->SetSpecular(o.Phong[3]);
  property->SetSpecularPower(o.Phong[4]);
  vtkNew<vtkLight> vtklight;
  vtklight->SetLightTypeToSceneLight();
  vtklight->PositionalOff();
  vtklight->SetFocalPoint(0.0, 0.0, 0.0);
  vtklight->SetPosition(light[0], light[1], light[2]); // shines from +L towards the origin
  vtklight->SetIntensity(light[3]);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AutomaticLightCreationOff();
  renderer->AddLight(vtklight);
  renderer->TwoSidedLightingOn();
  renderer->AddActor(actor);
  renderer->SetActiveCamera(camera);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.Size[0], o.Size[1]);
  window->AddRenderer(renderer);
  window->Render();
  const double firstFrame = clock.Lap();
  window->Render();
  const double frame = clock.Lap();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkImageData> surfacePicture;
  surfacePicture->DeepCopy(grab->GetOutput());
  clock.Lap();

  // Direct volume rendering with the same camera and light.
  Configure(caster, o, range, threshold, camera, light);
  caster->SetInputData(channel);
  errors->Watch(caster);
  progress->Watch(caster, "rendering");
  caster->Update();
  progress->Finish();
  errors->Check();
  const double dvrTime = clock.Lap();
  vtkSmartPointer<vtkImageData> dvrPicture = Colour(caster->GetOutput(), errors);

  // The axis projections in pseudocolour (Fig. 9's AIP and MIP), every channel.
  std::vector<vtkSmartPointer<vtkImageData>> projections;
  std::vector<double> projectionSeconds;
  for (int mode : { vtkIntensityProjectionFilter::AVERAGE, vtkIntensityProjectionFilter::MAXIMUM })
  {
    vtkNew<vtkIntensityProjectionFilter> projection;
    errors->Watch(projection);
    projection->SetInputData(volume);
    projection->SetAxis(2);
    projection->SetMode(mode);
    projection->Update();
    errors->Check();
    projectionSeconds.push_back(clock.Lap());
    projections.push_back(Colour(projection->GetOutput(), errors));
  }

  // Ground truth (the phantom): the surface's distance to the true boundary; the DVR's PSNR
  // against the same rendering of the phantom's clean volume.
  std::vector<Member> truth;
  std::string distanceText = "n/a (not the phantom)", psnrText = "n/a (not the phantom)";
  if (phantom)
  {
    const confocal::filters::PhantomModel* model = phantom->GetModel();
    if (!model)
    {
      throw RunError("the phantom has no model");
    }
    const DistanceStatistics d = SurfaceDistance(surface, *model);
    times.emplace_back("surface_distance", Json::Number(clock.Lap()));
    truth.emplace_back("surface_distance_um",
      Json::Object(
        { { "mean", Json::Number(d.Mean) }, { "rms", Json::Number(d.Rms) },
          { "max", Json::Number(d.Max) },
          { "points", Json::Number(static_cast<double>(surface->GetNumberOfPoints())) } },
        4));
    // No "|" in the text: it goes into a Markdown table cell.
    distanceText = "distance to the true boundary: mean " + Fixed(d.Mean, 3) + " µm, RMS " +
      Fixed(d.Rms, 3) + " µm, max " + Fixed(d.Max, 3) + " µm";
    if (phantom->GetNoise())
    {
      vtkNew<vtkConfocalPhantomSource> clean;
      clean->SetParameters(phantom->GetParameters());
      clean->NoiseOff();
      vtkNew<vtkImageExtractComponents> cleanChannel;
      cleanChannel->SetInputConnection(clean->GetOutputPort());
      cleanChannel->SetComponents(o.Channel);
      // The truth: the clean volume rendered without the Hanning filter.
      vtkNew<vtkConfocalRayCastFilter> reference;
      Configure(reference, o, range, threshold, camera, light);
      reference->SetNeighbourhoodSize(0);
      reference->SetInputConnection(cleanChannel->GetOutputPort());
      errors->Watch(clean);
      errors->Watch(reference);
      reference->Update();
      errors->Check();
      const double psnr = Psnr(caster->GetOutput(), reference->GetOutput());
      times.emplace_back("dvr_clean_reference", Json::Number(clock.Lap()));
      truth.emplace_back("dvr_psnr_db", Json::Number(psnr));
      psnrText = "PSNR " + Fixed(psnr, 2) + " dB vs the clean volume's rendering";
      if (o.Neighbourhood > 0)
      {
        // What the filter gained: the same noisy volume rendered without it.
        vtkNew<vtkConfocalRayCastFilter> unfiltered;
        Configure(unfiltered, o, range, threshold, camera, light);
        unfiltered->SetNeighbourhoodSize(0);
        unfiltered->SetInputData(channel);
        errors->Watch(unfiltered);
        unfiltered->Update();
        errors->Check();
        const double before = Psnr(unfiltered->GetOutput(), reference->GetOutput());
        times.emplace_back("dvr_unfiltered", Json::Number(clock.Lap()));
        truth.emplace_back("dvr_psnr_unfiltered_db", Json::Number(before));
        psnrText = "PSNR " + Fixed(psnr, 2) + " dB with the Hanning filter, " + Fixed(before, 2) +
          " dB without, vs the clean volume's rendering";
      }
    }
    else
    {
      truth.emplace_back("dvr_psnr_db", "null");
      psnrText = "n/a (a noise-free preset)";
    }
  }

  // The picture: surface | DVR over AIP | MIP, each labelled.
  const int w = o.Size[0], h = o.Size[1];
  const double* spacing = volume->GetSpacing();
  const double aspect = (dims[0] * spacing[0]) / (dims[1] * spacing[1]);
  confocal::Canvas canvas(2 * w, 2 * h);
  canvas.Paste(surfacePicture, 0, h);
  canvas.Paste(dvrPicture, w, h);
  canvas.PasteFitted(projections[0], aspect, 0, 0, w, h);
  canvas.PasteFitted(projections[1], aspect, w, 0, w, h);
  // Labels wrapped to their panel (w - 8 pixels), so that none runs into the next panel.
  const int font = std::max(10, std::min(w, h) / 24);
  const int labelWidth = w - 8;
  int top = canvas.DrawWrappedLabel("Surface: Marching Cubes, iso " + Fixed(iso, 1) +
      (o.Iso ? "" : " (Otsu)") + (o.Smooth ? ", smoothed " + std::to_string(o.Smooth) : ""),
    4, 2 * h - 2, font, labelWidth);
  canvas.DrawWrappedLabel(std::to_string(triangles) + " triangles, " +
      Fixed(cubesTime + smoothTime, 2) + " s + " + Fixed(frame, 3) + " s/frame",
    4, top - 2, font, labelWidth);
  const std::string mode = o.Mode == "btf" ? "BtF"
    : o.Mode == "ftb"                      ? "FtB"
                      : std::string(1, static_cast<char>(std::toupper(o.Mode[0]))) +
      static_cast<char>(std::toupper(o.Mode[1])) + static_cast<char>(std::toupper(o.Mode[2]));
  top = canvas.DrawWrappedLabel("Volume: " + mode + ", t " + Fixed(o.Transparency, 2) + ", I0 " +
      Fixed(o.Background, 2) + (o.Shade ? ", Phong" : ""),
    w + 4, 2 * h - 2, font, labelWidth);
  canvas.DrawWrappedLabel("threshold " + Fixed(threshold, 1) +
      (o.Neighbourhood > 0
          ? ", Hanning n " + std::to_string(o.Neighbourhood) + ", r " + Fixed(o.ActivityRadius, 1)
          : std::string()) +
      ", " + Fixed(dvrTime, 2) + " s",
    w + 4, top - 2, font, labelWidth);
  canvas.DrawLabel("AIP along z", 4, h - 2, font);
  canvas.DrawLabel("MIP along z", w + 4, h - 2, font);
  confocal::WritePicture(canvas.ToImage(), o.Output);
  if (!o.Panels.empty())
  {
    const std::pair<const char*, vtkImageData*> panels[] = { { "surface", surfacePicture },
      { "dvr", dvrPicture }, { "aip", projections[0] }, { "mip", projections[1] } };
    for (const auto& panel : panels)
    {
      confocal::Canvas single(w, h);
      if (panel.second == surfacePicture.Get() || panel.second == dvrPicture.Get())
      {
        single.Paste(panel.second, 0, 0);
      }
      else
      {
        single.PasteFitted(panel.second, aspect, 0, 0, w, h);
      }
      confocal::WritePicture(single.ToImage(), o.Panels + "-" + panel.first + ".png");
    }
  }
  if (!o.Surface.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    errors->Watch(writer);
    writer->SetInputData(surface);
    writer->SetFileName(o.Surface.c_str());
    if (!writer->Write())
    {
      errors->Check(o.Surface);
      throw RunError(o.Surface + ": cannot write the surface");
    }
  }
  times.emplace_back("write", Json::Number(clock.Lap()));
  times.emplace_back("total", Json::Number(total.Lap()));

  // The table.
  const std::size_t surfaceBytes = Bytes(surface), imageBytes = Bytes(caster->GetOutput());
  const std::vector<Member> surfaceReport = { { "iso", Json::Number(iso) },
    { "iso_source", Json::String(o.Iso ? "user" : "otsu") }, { "otsu", Json::Number(otsu) },
    { "smoothing_iterations", Json::Number(o.Smooth) },
    { "triangles", Json::Number(static_cast<double>(triangles)) },
    { "points", Json::Number(static_cast<double>(surface->GetNumberOfPoints())) },
    { "memory_bytes", Json::Number(static_cast<double>(surfaceBytes)) },
    { "time_s",
      Json::Object(
        { { "marching_cubes", Json::Number(cubesTime) }, { "smoothing", Json::Number(smoothTime) },
          { "first_frame", Json::Number(firstFrame) }, { "frame", Json::Number(frame) } },
        4) } };
  const std::vector<Member> dvrReport = { { "mode", Json::String(o.Mode) },
    { "traversal", Json::String(o.Traversal) }, { "threshold", Json::Number(threshold) },
    { "value_range", Json::Array({ Json::Number(range[0]), Json::Number(range[1]) }) },
    { "transparency", Json::Number(o.Transparency) },
    { "background_intensity", Json::Number(o.Background) }, { "shade", o.Shade ? "true" : "false" },
    { "hanning",
      o.Neighbourhood > 0 ? Json::Object({ { "neighbourhood", Json::Number(o.Neighbourhood) },
                                           { "activity_radius", Json::Number(o.ActivityRadius) } },
                              4)
                          : "null" },
    { "memory_bytes", Json::Number(static_cast<double>(imageBytes)) },
    { "time_s", Json::Object({ { "render", Json::Number(dvrTime) } }, 4) } };
  const std::vector<Member> report = { { "input", Json::String(input) },
    { "channel", Json::Number(o.Channel) },
    { "dimensions",
      Json::Array({ Json::Number(dims[0]), Json::Number(dims[1]), Json::Number(dims[2]) }) },
    { "spacing_um", Vector(spacing) },
    { "volume_memory_bytes", Json::Number(static_cast<double>(Bytes(volume))) },
    { "surface", Json::Object(surfaceReport, 2) }, { "dvr", Json::Object(dvrReport, 2) },
    { "projections_time_s",
      Json::Object({ { "aip", Json::Number(projectionSeconds[0]) },
                     { "mip", Json::Number(projectionSeconds[1]) } },
        2) },
    { "ground_truth", truth.empty() ? "null" : Json::Object(truth, 2) },
    { "camera",
      Json::Object({ { "position", Vector(camera->GetPosition()) },
                     { "focal_point", Vector(camera->GetFocalPoint()) },
                     { "view_up", Vector(camera->GetViewUp()) },
                     { "projection", Json::String(o.Parallel ? "parallel" : "central") },
                     { "view_angle", Json::Number(camera->GetViewAngle()) },
                     { "parallel_scale", Json::Number(camera->GetParallelScale()) } },
        2) },
    { "light",
      Json::Object(
        { { "direction", Vector(light) }, { "intensity", Json::Number(light[3]) } }, 2) },
    { "panel_size", Json::Array({ Json::Number(w), Json::Number(h) }) },
    { "output", Json::String(o.Output) },
    { "threads", Json::Number(vtkSMPTools::GetEstimatedNumberOfThreads()) },
    { "peak_rss_bytes", Json::Number(static_cast<double>(PeakResidentBytes())) },
    { "timings_s", Json::Object(times, 2) } };
  if (!o.Json.empty())
  {
    WriteText(o.Json, Json::Object(report) + "\n");
  }
  if (!o.Markdown.empty())
  {
    std::ostringstream md;
    md << "| " << input << ", channel " << o.Channel << " (" << dims[0] << " × " << dims[1] << " × "
       << dims[2] << ", " << Megabytes(Bytes(volume))
       << ") | surface fitting (Marching Cubes) | direct volume rendering (" << mode << ") |\n"
       << "| --- | --- | --- |\n"
       << "| parameters | iso " << Fixed(iso, 2)
       << (o.Iso ? "" : " (Otsu's threshold " + Fixed(otsu, 2) + ")") << ", "
       << (o.Smooth ? std::to_string(o.Smooth) + " smoothing iterations" : "no smoothing")
       << " | threshold " << Fixed(threshold, 2) << ", t " << Fixed(o.Transparency, 2) << ", I0 "
       << Fixed(o.Background, 2) << ", " << o.Traversal << (o.Shade ? ", Phong" : "")
       << (o.Neighbourhood > 0 ? ", Hanning n = " + std::to_string(o.Neighbourhood) +
                ", r = " + Fixed(o.ActivityRadius, 1)
                               : std::string())
       << " |\n"
       << "| time | " << Fixed(cubesTime, 3) << " s Marching Cubes"
       << (o.Smooth ? " + " + Fixed(smoothTime, 3) + " s smoothing" : "") << "; " << Fixed(frame, 4)
       << " s per frame (first " << Fixed(firstFrame, 3) << " s) | " << Fixed(dvrTime, 3)
       << " s per " << w << " × " << h << " image |\n"
       << "| size | " << triangles << " triangles, " << Megabytes(surfaceBytes) << " | "
       << Megabytes(imageBytes) << " image, voxels read in place |\n"
       << "| agreement with the ground truth | " << distanceText << " | " << psnrText << " |\n"
       << "\nAxis projections along z (AIP, MIP, every channel): " << Fixed(projectionSeconds[0], 3)
       << " s, " << Fixed(projectionSeconds[1], 3) << " s. Peak memory "
       << Megabytes(PeakResidentBytes()) << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
       << " threads.\n";
    WriteText(o.Markdown, md.str());
  }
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

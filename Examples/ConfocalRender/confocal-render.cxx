// confocal-render: renders a confocal z-stack or the built-in phantom to a picture.
// See `confocal-render --help` and README.md.
#include "confocalFileSeries.h"
#include "confocalMemory.h"
#include "confocalPictureAspect.h"
#include "confocalProgramSupport.h"
#include "confocalPseudocolor.h"
#include "confocalRenderOptions.h"

#include "vtkConfocalPseudocolorFilter.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackReader.h"
#include "vtkConfocalStackWriter.h"
#include "vtkConfocalThreads.h"
#include "vtkIntensityProjectionFilter.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <limits>
#include <unistd.h>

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

std::string ScalarTypeName(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      return "uint8";
    case VTK_UNSIGNED_SHORT:
      return "uint16";
    case VTK_SHORT:
      return "int16";
    case VTK_FLOAT:
      return "float32";
    case VTK_DOUBLE:
      return "float64";
    default:
      return vtkImageScalarTypeNameMacro(type);
  }
}

// The input's metadata. `source` gives the time points (a reader; the phantom has one).
std::string InfoJson(vtkImageData* volume, vtkAlgorithm* source, const std::string& input)
{
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  const int channels = scalars->GetNumberOfComponents();
  const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(volume, channels);
  int dims[3];
  volume->GetDimensions(dims);
  const double* spacing = volume->GetSpacing();
  std::vector<std::string> names, colors, ranges;
  for (int c = 0; c < channels; ++c)
  {
    names.push_back(Json::String(metadata.ChannelNames[static_cast<size_t>(c)]));
    const auto& rgb = metadata.ChannelColors[static_cast<size_t>(c)];
    colors.push_back(metadata.HasChannelColor(c)
        ? Json::Array({ Json::Number(rgb[0]), Json::Number(rgb[1]), Json::Number(rgb[2]) })
        : "null");
    // The finite values' range; none (null) for a channel of NaN and infinities only.
    double range[2];
    scalars->GetFiniteRange(range, c);
    ranges.push_back(range[0] <= range[1]
        ? Json::Array({ Json::Number(range[0]), Json::Number(range[1]) })
        : "null");
  }
  auto* reader = vtkConfocalStackReader::SafeDownCast(source);
  std::vector<Member> members = { { "input", Json::String(input) },
    { "dimensions",
      Json::Array({ Json::Number(dims[0]), Json::Number(dims[1]), Json::Number(dims[2]) }) },
    { "spacing",
      Json::Array(
        { Json::Number(spacing[0]), Json::Number(spacing[1]), Json::Number(spacing[2]) }) },
    { "unit", Json::String(metadata.SpacingUnit) }, { "channels", Json::Array(names) },
    { "colors", Json::Array(colors) },
    { "scalar_type", Json::String(ScalarTypeName(scalars->GetDataType())) },
    { "significant_bits", Json::Number(metadata.SignificantBits) },
    { "time_points", Json::Number(reader ? reader->GetNumberOfTimePoints() : 1) } };
  if (reader && reader->GetTimeInterval() > 0.0)
  {
    members.emplace_back("time_interval_s", Json::Number(reader->GetTimeInterval()));
  }
  members.emplace_back("range", Json::Array(ranges));
  return Json::Object(members);
}

// The component indices of the channels the user asked for (by index or name), in order.
std::vector<int> SelectChannels(const std::vector<std::string>& requested, vtkImageData* volume)
{
  const int channels = volume->GetPointData()->GetScalars()->GetNumberOfComponents();
  std::vector<int> selected;
  if (requested.empty())
  {
    for (int c = 0; c < channels; ++c)
    {
      selected.push_back(c);
    }
    return selected;
  }
  const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(volume, channels);
  for (const std::string& item : requested)
  {
    int index = -1;
    for (int c = 0; c < channels; ++c)
    {
      if (metadata.ChannelNames[static_cast<size_t>(c)] == item || std::to_string(c) == item)
      {
        index = c;
      }
    }
    if (index < 0)
    {
      std::string known;
      for (int c = 0; c < channels; ++c)
      {
        known += (c ? ", " : "") + std::to_string(c) + " (" +
          metadata.ChannelNames[static_cast<size_t>(c)] + ")";
      }
      throw confocal::UsageError("--channel: no channel '" + item + "'; the input has " + known);
    }
    selected.push_back(index);
  }
  return selected;
}

// A copy of a (2D) image's scalars restricted to the given components.
vtkSmartPointer<vtkImageData> KeepComponents(
  vtkImageData* image, const std::vector<int>& components)
{
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->CopyStructure(image);
  vtkDataArray* in = image->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDataArray> out = vtk::TakeSmartPointer(in->NewInstance());
  out->SetNumberOfComponents(static_cast<int>(components.size()));
  out->SetNumberOfTuples(in->GetNumberOfTuples());
  out->SetName(in->GetName());
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
  {
    for (size_t k = 0; k < components.size(); ++k)
    {
      out->SetComponent(i, static_cast<int>(k), in->GetComponent(i, components[k]));
    }
  }
  result->GetPointData()->SetScalars(out);
  return result;
}

// The data's finite range over all channels (the default --range).
std::array<double, 2> DataRange(vtkImageData* volume)
{
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
  {
    double channel[2];
    scalars->GetFiniteRange(channel, c);
    range[0] = std::min(range[0], channel[0]);
    range[1] = std::max(range[1], channel[1]);
  }
  if (!(range[1] > range[0]))
  {
    // A constant (or empty) volume: map its value to 1, as the ray caster does.
    return { std::min(0.0, range[0]), range[0] > 0 ? range[0] : 1.0 };
  }
  return { range[0], range[1] };
}

// The 2D projection of Fig. 6 along an axis.
vtkSmartPointer<vtkImageData> Project(const confocal::RenderOptions& o, vtkImageData* volume,
  confocal::ErrorCollector* errors, confocal::ProgressBar* progress, std::vector<Member>& report)
{
  vtkNew<vtkIntensityProjectionFilter> projection;
  const confocal::AbortOnInterrupt abortable(projection);
  errors->Watch(projection);
  progress->Watch(projection, "projecting");
  projection->SetInputData(volume);
  projection->SetMode(confocal::ParseChoice(o.Mode, { "fip", "mip", "sip", "aip" }, "--mode"));
  projection->SetAxis(*o.Axis);
  if (o.Slab)
  {
    projection->SetSlabRange((*o.Slab)[0], (*o.Slab)[1]);
  }
  projection->SetThreshold(o.Threshold);
  projection->SetFromHighEnd(o.FromHighEnd);
  projection->Update();
  progress->Finish();
  errors->Check();
  report.emplace_back("axis", Json::String(std::string(1, "xyz"[*o.Axis])));
  return projection->GetOutput();
}

// A projection as a picture with the specimen's proportions: its rows resampled so that they
// are as far apart as its columns (confocalPictureAspect.h), e.g. the 5 slices of 0.125 um of a
// stack with 0.0225 um pixels become 28 rows. The projection itself (its VTK output) keeps the
// voxels and the spacing; with --raw-voxels (or no difference in pitch) it is the picture.
vtkSmartPointer<vtkImageData> PhysicalAspect(
  const confocal::RenderOptions& o, vtkImageData* projection, std::vector<Member>& report)
{
  int dims[3];
  projection->GetDimensions(dims);
  // The picture's axes, as WritePicture takes them: (x, y), (x, z) or (y, z).
  const int u = dims[2] == 1 ? 0 : (dims[1] == 1 ? 0 : 1);
  const int v = dims[2] == 1 ? 1 : 2;
  const double* spacing = projection->GetSpacing();
  const int rows =
    o.RawVoxels ? dims[v] : confocal::PhysicalRowCount(dims[v], spacing[v], spacing[u]);
  report.emplace_back("picture_size", Json::Array({ Json::Number(dims[u]), Json::Number(rows) }));
  if (rows == dims[v])
  {
    return projection;
  }
  vtkDataArray* in = projection->GetPointData()->GetScalars();
  const int components = in->GetNumberOfComponents();
  std::vector<float> values(static_cast<std::size_t>(in->GetNumberOfValues()));
  for (vtkIdType i = 0; i < in->GetNumberOfValues(); ++i)
  {
    values[static_cast<std::size_t>(i)] =
      static_cast<float>(in->GetComponent(i / components, static_cast<int>(i % components)));
  }
  std::vector<float> resampled;
  confocal::ResampleRows(values, dims[u], dims[v], components, rows, resampled);
  auto picture = vtkSmartPointer<vtkImageData>::New();
  int extent[6];
  projection->GetExtent(extent);
  extent[2 * v + 1] = extent[2 * v] + rows - 1;
  picture->SetExtent(extent);
  double pitch[3] = { spacing[0], spacing[1], spacing[2] };
  pitch[v] = spacing[v] * dims[v] / rows;
  picture->SetSpacing(pitch);
  picture->SetOrigin(projection->GetOrigin());
  vtkNew<vtkFloatArray> out;
  out->SetName(in->GetName());
  out->SetNumberOfComponents(components);
  out->SetNumberOfTuples(static_cast<vtkIdType>(resampled.size() / components));
  std::copy(resampled.begin(), resampled.end(), out->GetPointer(0));
  picture->GetPointData()->SetScalars(out);
  picture->GetFieldData()->ShallowCopy(projection->GetFieldData());
  return picture;
}

// The ray caster set up from the options: values, compositing, shading, and its camera in the
// default view that frames the volume, changed as the user asked.
struct VolumeRenderer
{
  vtkNew<vtkConfocalRayCastFilter> Caster;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkPiecewiseFunction> Opacity;
  std::array<double, 2> Range{ { 0, 1 } };
};

// The default view that frames the volume, turned by `azimuth` about its view-up, then the
// user's elevation, zoom and explicit position, focal point and view-up.
void PlaceCamera(
  const confocal::RenderOptions& o, vtkImageData* volume, double azimuth, VolumeRenderer& r)
{
  vtkCamera* camera = r.Camera;
  confocal::SetProjection(camera, o.Camera);
  if (!r.Caster->ResetCamera(volume))
  {
    throw RunError("the volume is empty");
  }
  confocal::TurnDefaultView(camera, o.Camera, azimuth);
  if (o.CameraInside)
  {
    // The paper's Fig. 18: the eye inside the cell, a quarter of the stack's width left of its
    // centre, looking at the centre (+x) with +z up.
    double bounds[6];
    volume->GetBounds(bounds);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] - 0.25 * (bounds[1] - bounds[0]), centre[1], centre[2]);
    camera->SetViewUp(0, 0, 1);
  }
  confocal::SetExplicitCamera(camera, o.Camera);
}

void SetUpRenderer(const confocal::RenderOptions& o, vtkImageData* volume, VolumeRenderer& r)
{
  vtkConfocalRayCastFilter* caster = r.Caster;
  caster->SetInputData(volume);
  caster->SetMode(
    confocal::ParseChoice(o.Mode, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode"));
  caster->SetTraversal(
    confocal::ParseChoice(o.Traversal, { "bresenham", "exact", "trilinear" }, "--traversal"));
  caster->SetSampleDistance(o.Step);
  caster->SetOutputSize(o.Size[0], o.Size[1]);

  // Data values map to [0, 1] through one range for all channels, so that --threshold and
  // --opacity, given in data units, mean the same for every channel.
  r.Range = o.Range ? *o.Range : DataRange(volume);
  confocal::Interruption::Check(); // (a pass over the whole volume)
  const std::array<double, 2> range = r.Range;
  const auto normalised = [&range](double value)
  { return std::clamp((value - range[0]) / (range[1] - range[0]), 0.0, 1.0); };
  caster->SetValueRange(range[0], range[1]);
  caster->SetThreshold(o.ThresholdFraction ? *o.ThresholdFraction : normalised(o.Threshold));
  caster->SetBackgroundIntensity(o.Ambient);
  if (o.Transparency)
  {
    caster->SetTransparency(*o.Transparency);
  }
  if (!o.Opacity.empty())
  {
    for (const auto& point : o.Opacity)
    {
      r.Opacity->AddPoint(normalised(point[0]), point[1]);
    }
    caster->SetOpacityModelToTransferFunction();
    const int channels = volume->GetPointData()->GetScalars()->GetNumberOfComponents();
    for (int c = 0; c < channels; ++c)
    {
      caster->SetOpacityTransferFunction(c, r.Opacity);
    }
  }
  caster->SetShade(o.Shade);
  if (o.Phong)
  {
    caster->SetAmbientLightIntensity((*o.Phong)[0]);
    caster->SetAmbient((*o.Phong)[1]);
    caster->SetDiffuse((*o.Phong)[2]);
    caster->SetSpecular((*o.Phong)[3]);
    caster->SetSpecularPower((*o.Phong)[4]);
  }
  for (const auto& light : o.Lights)
  {
    caster->AddDirectionalLight(light[0], light[1], light[2], light[3]);
  }
  caster->SetNeighbourhoodSize(o.Hanning);
  caster->SetActivityRadius(o.ActivityRadius.value_or(static_cast<double>(o.Hanning)));
  caster->SetFilterMethod(o.FilterMethod == "exact" ? vtkConfocalRayCastFilter::EXACT_FILTER
      : o.FilterMethod == "fast"                    ? vtkConfocalRayCastFilter::FAST_FILTER
                                                    : vtkConfocalRayCastFilter::AUTOMATIC_FILTER);
  caster->SetFilteredVolumeMemoryLimit(o.FilterMemory);
  if (!o.HanningUnits.empty())
  {
    caster->SetFilterUnits(o.HanningUnits == "voxel" ? vtkConfocalRayCastFilter::VOXEL_UNITS
                                                     : vtkConfocalRayCastFilter::PHYSICAL_UNITS);
  }

  r.Caster->SetCamera(r.Camera);
  PlaceCamera(o, volume, o.Camera.Azimuth, r);
}

void DescribeRenderer(
  const confocal::RenderOptions& o, VolumeRenderer& r, std::vector<Member>& report)
{
  const auto vector = [](const double* v) {
    return Json::Array({ Json::Number(v[0]), Json::Number(v[1]), Json::Number(v[2]) });
  };
  report.emplace_back("traversal", Json::String(o.Traversal));
  if (!o.Preset.empty())
  {
    report.emplace_back("preset", Json::String(o.Preset));
  }
  if (o.Hanning > 0)
  {
    double samples = 0.0, voxels = 0.0;
    r.Caster->GetLastFilterWork(samples, voxels);
    report.emplace_back("hanning",
      Json::Object(
        { { "n", Json::Number(o.Hanning) },
          { "r_max", Json::Number(r.Caster->GetActivityRadius()) },
          { "filter", Json::String(o.FilterMethod) },
          // What was used (auto: fast, or exact where it costs less), and what auto weighed: the
          // samples in occupied blocks (exact) against the voxels of the blocks reached (fast).
          { "filter_work",
            Json::Object(
              { { "samples", Json::Number(samples) }, { "voxels", Json::Number(voxels) } }) },
          { "filter_used",
            Json::String(r.Caster->GetFilterMethodUsed() == vtkConfocalRayCastFilter::FAST_FILTER
                ? "fast"
                : r.Caster->GetFilterMethodUsed() == vtkConfocalRayCastFilter::EXACT_FILTER
                ? "exact"
                : "none") },
          { "fast_error_bound", Json::Number(r.Caster->GetFastErrorBound()) },
          // The filtered volume kept after the rendering, its limit, and the bricks it freed.
          { "filtered_volume_bytes",
            Json::Number(static_cast<double>(r.Caster->GetFilteredVolumeBytes())) },
          { "filter_memory_limit_mib", Json::Number(o.FilterMemory) },
          { "filtered_bricks_freed",
            Json::Number(static_cast<double>(r.Caster->GetNumberOfFreedFilteredBricks())) },
          { "units",
            Json::String(r.Caster->GetFilterUnits() == vtkConfocalRayCastFilter::VOXEL_UNITS
                ? "voxel"
                : "physical") } },
        2));
  }
  report.emplace_back("range", Json::Array({ Json::Number(r.Range[0]), Json::Number(r.Range[1]) }));
  report.emplace_back("camera",
    Json::Object({ { "position", vector(r.Camera->GetPosition()) },
                   { "focal_point", vector(r.Camera->GetFocalPoint()) },
                   { "view_up", vector(r.Camera->GetViewUp()) },
                   { "projection", Json::String(o.Camera.Parallel ? "parallel" : "central") },
                   { "view_angle", Json::Number(r.Camera->GetViewAngle()) },
                   { "parallel_scale", Json::Number(r.Camera->GetParallelScale()) } },
      2));
}

// Direct volume rendering along the camera's rays.
vtkSmartPointer<vtkImageData> Render(const confocal::RenderOptions& o, vtkImageData* volume,
  confocal::ErrorCollector* errors, confocal::ProgressBar* progress, std::vector<Member>& report)
{
  VolumeRenderer r;
  const confocal::AbortOnInterrupt abortable(r.Caster);
  errors->Watch(r.Caster);
  progress->Watch(r.Caster, "rendering");
  SetUpRenderer(o, volume, r);
  r.Caster->Update();
  progress->Finish();
  errors->Check();
  DescribeRenderer(o, r, report);
  return r.Caster->GetOutput();
}

// N views orbiting the volume, 360/N degrees of azimuth apart (the paper's video).
std::vector<vtkSmartPointer<vtkImageData>> RenderTurntable(const confocal::RenderOptions& o,
  vtkImageData* volume, confocal::ErrorCollector* errors, confocal::ProgressBar* progress,
  std::vector<Member>& report)
{
  VolumeRenderer r;
  const confocal::AbortOnInterrupt abortable(r.Caster);
  errors->Watch(r.Caster);
  SetUpRenderer(o, volume, r);
  DescribeRenderer(o, r, report);
  std::vector<vtkSmartPointer<vtkImageData>> frames;
  for (int k = 0; k < o.Turntable; ++k)
  {
    progress->Show("turntable", static_cast<double>(k) / o.Turntable);
    // Each view from the default one, so that the orbit is about the stack's vertical even
    // with --elevation, and frame k is the view at azimuth + 360 k / N.
    PlaceCamera(o, volume, o.Camera.Azimuth + 360.0 * k / o.Turntable, r);
    r.Caster->Update();
    errors->Check("frame " + std::to_string(k));
    auto frame = vtkSmartPointer<vtkImageData>::New();
    frame->DeepCopy(r.Caster->GetOutput());
    frames.push_back(frame);
  }
  progress->Show("turntable", 1.0);
  progress->Finish();
  return frames;
}

// The colours of the shown channels: --colors, where an item (or the whole list) "auto" is the
// channel's colour in the stack's metadata (a palette, ImageJ LUT, LSM or OME colour), else the
// default colour of its place among the shown channels.
std::vector<confocal::rendering::Rgb> ShownColors(const confocal::RenderOptions& o,
  const std::vector<int>& channels, const vtkConfocalStackMetadata& stack)
{
  const std::vector<confocal::rendering::Rgb> defaults =
    confocal::rendering::DefaultChannelColors(static_cast<int>(channels.size()));
  std::vector<std::string> items = o.Colors;
  if (items.empty() || (items.size() == 1 && items[0] == "auto"))
  {
    items.assign(channels.size(), "auto");
  }
  if (items.size() != channels.size())
  {
    throw confocal::UsageError("--colors: " + std::to_string(items.size()) + " colours for " +
      std::to_string(channels.size()) + " shown channels");
  }
  std::vector<confocal::rendering::Rgb> colours;
  for (std::size_t k = 0; k < channels.size(); ++k)
  {
    confocal::rendering::Rgb rgb = defaults[k];
    if (items[k] == "auto")
    {
      if (stack.HasChannelColor(channels[k]))
      {
        const auto& c = stack.ChannelColors[static_cast<std::size_t>(channels[k])];
        rgb = { static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]) };
      }
    }
    else if (!confocal::rendering::ParseColor(items[k], rgb))
    {
      throw confocal::UsageError("--colors: unknown colour '" + items[k] + "'");
    }
    colours.push_back(rgb);
  }
  return colours;
}

// Windows the selected channels and mixes them in their colours: an "RGB" picture. `windows`
// (data units of the image, one per selected channel) replace the automatic windows if given.
vtkSmartPointer<vtkImageData> Colour(const confocal::RenderOptions& o, vtkImageData* image,
  const std::vector<int>& channels, const std::vector<confocal::rendering::Rgb>& colours,
  const std::vector<std::array<double, 2>>& windows, confocal::ErrorCollector* errors,
  std::vector<std::string>* usedWindows)
{
  vtkNew<vtkConfocalPseudocolorFilter> colour;
  const confocal::AbortOnInterrupt abortable(colour);
  errors->Watch(colour);
  colour->SetInputData(image);
  const int components = image->GetPointData()->GetScalars()->GetNumberOfComponents();
  for (int c = 0; c < components; ++c)
  {
    colour->SetChannelVisibility(c, false);
  }
  for (size_t k = 0; k < channels.size(); ++k)
  {
    const confocal::rendering::Rgb& rgb = colours[k];
    colour->SetChannelVisibility(channels[k], true);
    colour->SetChannelColor(channels[k], rgb[0], rgb[1], rgb[2]);
    if (!windows.empty())
    {
      colour->SetChannelWindow(channels[k], windows[k][0], windows[k][1]);
    }
  }
  colour->SetAutoWindow(windows.empty());
  colour->SetLowPercentile(o.Percentiles[0]);
  colour->SetHighPercentile(o.Percentiles[1]);
  colour->Update();
  errors->Check();
  if (usedWindows)
  {
    usedWindows->clear();
    for (int c : channels)
    {
      const auto w = colour->GetUsedWindow(c);
      usedWindows->push_back(Json::Array({ Json::Number(w[0]), Json::Number(w[1]) }));
    }
  }
  vtkSmartPointer<vtkImageData> picture = colour->GetOutput();
  return picture;
}

// The windows of a turntable: --window, or percentiles of each channel over all frames (one
// window for the whole film, so that it does not flicker).
std::vector<std::array<double, 2>> FilmWindows(const confocal::RenderOptions& o,
  const std::vector<vtkSmartPointer<vtkImageData>>& frames, const std::vector<int>& channels)
{
  std::vector<std::array<double, 2>> windows;
  for (int c : channels)
  {
    if (o.Window)
    {
      windows.push_back(*o.Window);
      continue;
    }
    std::vector<float> values;
    for (const auto& frame : frames)
    {
      vtkDataArray* scalars = frame->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      {
        values.push_back(static_cast<float>(scalars->GetComponent(i, c)));
      }
    }
    const confocal::rendering::Window w =
      confocal::rendering::PercentileWindow(std::move(values), o.Percentiles[0], o.Percentiles[1]);
    windows.push_back({ w.Low, w.High });
  }
  return windows;
}

// What a rendering will hold at once, from the input's information (before any voxel is read):
// the volume, the ray caster's output (float "Intensity" per channel, "RGBA") with the picture
// made of it (float RGB, then 8 or 16-bit), and the Hanning fast path's filtered copy (a float
// per voxel and channel, at most). Throws RunError naming what does not fit, before anything
// large is allocated.
void CheckMemory(const confocal::RenderOptions& o, vtkAlgorithm* source, const std::string& input)
{
  vtkInformation* info = source->GetOutputInformation(0);
  int extent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
    info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  if (!scalars)
  {
    return; // the source says nothing: it checks for itself
  }
  const auto channels =
    static_cast<std::uint64_t>(scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()));
  const auto size = static_cast<std::uint64_t>(
    vtkDataArray::GetDataTypeSize(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE())));
  std::uint64_t dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<std::uint64_t>(std::max(0, extent[2 * a + 1] - extent[2 * a] + 1));
  }
  constexpr std::uint64_t huge = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t volume = 0, picture = 0, filtered = 0;
  const auto pixels = static_cast<std::uint64_t>(o.Size[0]) * static_cast<std::uint64_t>(o.Size[1]);
  if (!confocal::io::CheckedProduct({ dims[0], dims[1], dims[2], channels, size }, volume))
  {
    volume = huge;
  }
  std::vector<std::pair<std::string, std::uint64_t>> parts = { { "the volume", volume } };
  if (!o.Axis)
  {
    // The caster's arrays, the RGB picture in float, the quantised pixels.
    picture = pixels * (4 * (channels + 4) + 3 * 4 + 3 * 2) * std::max(1, o.Turntable);
    parts.emplace_back("the output image", picture);
    if (o.Hanning > 0 && o.FilterMethod == "fast")
    {
      std::uint64_t blocks[3], bricks = 1;
      for (int a = 0; a < 3; ++a)
      {
        blocks[a] = (dims[a] + 7) / 8;
        bricks *= blocks[a];
      }
      // Shading stores, per axis, the normal component of the bricks within n + 1 voxels of
      // the axis' faces (the shells) too.
      std::uint64_t stored = bricks;
      if (o.Shade)
      {
        const auto layers = static_cast<std::uint64_t>(2 * ((o.Hanning + 1 + 7) / 8));
        for (int a = 0; a < 3; ++a)
        {
          stored += bricks / std::max<std::uint64_t>(blocks[a], 1) * std::min(blocks[a], layers);
        }
      }
      if (!confocal::io::CheckedProduct({ stored, 512, channels, 4 }, filtered))
      {
        filtered = huge;
      }
      // (--filter-memory bounds it between bands of rows)
      const auto limit = static_cast<std::uint64_t>(o.FilterMemory * 1048576.0);
      if (limit > 0)
      {
        filtered = std::min(filtered, limit);
      }
      parts.emplace_back("the Hanning filter's filtered volume", filtered);
    }
  }
  std::uint64_t total = 0;
  for (const auto& part : parts)
  {
    total = part.second > huge - total ? huge : total + part.second;
  }
  std::string limitedBy;
  const std::uint64_t available = confocal::io::AvailableMemoryBytes(&limitedBy);
  if (total <= available)
  {
    return;
  }
  // Name the largest part; the others in brackets.
  std::sort(
    parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string detail;
  for (std::size_t k = 1; k < parts.size(); ++k)
  {
    if (parts[k].second > 0)
    {
      detail += (detail.empty() ? "" : ", ") + parts[k].first + " " +
        confocal::io::FormatBytes(parts[k].second);
    }
  }
  const std::string what = parts[0].first == "the Hanning filter's filtered volume"
    ? parts[0].first + " needs up to "
    : parts[0].first + " needs ";
  throw RunError(input + ": " + what + confocal::io::FormatBytes(parts[0].second) +
    (detail.empty() ? "" : " (with " + detail + ")") + " but only " +
    confocal::io::FormatBytes(available) + " of memory is available (" + limitedBy + ")" +
    (parts[0].first == "the output image" ? ": ask for a smaller --size" : ""));
}

// Non-finite voxels are legal float data, shown as the ray caster maps them: a warning says
// how many there are, so that the picture is not taken for the whole truth.
void WarnAboutNonFiniteVoxels(vtkImageData* volume, const std::string& input)
{
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  if (scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE)
  {
    return;
  }
  vtkIdType nan = 0, infinite = 0;
  const auto count = [&](const auto* v)
  {
    for (vtkIdType i = 0, n = scalars->GetNumberOfValues(); i < n; ++i)
    {
      nan += std::isnan(v[i]) ? 1 : 0;
      infinite += std::isinf(v[i]) ? 1 : 0;
    }
  };
  if (scalars->GetDataType() == VTK_FLOAT)
  {
    count(static_cast<const float*>(scalars->GetVoidPointer(0)));
  }
  else
  {
    count(static_cast<const double*>(scalars->GetVoidPointer(0)));
  }
  if (nan + infinite > 0)
  {
    std::cerr << "confocal-render: warning: " << input << ": " << nan + infinite
              << " non-finite voxel value(s) (" << nan << " NaN, " << infinite
              << " infinite); volume rendering counts NaN as 0 and clamps infinities to the "
                 "value range, --range and the automatic window ignore them\n";
  }
}

int Run(const confocal::RenderOptions& o)
{
  vtkConfocalThreads::UseParallelBackend(o.Threads);
  vtkNew<confocal::ErrorCollector> errors;
  errors->SetWarningPrefix("confocal-render: warning: ");
  vtkNew<confocal::ProgressBar> progress;
  progress->SetEnabled(o.Progress);
  Stopwatch stopwatch;
  std::vector<Member> timings;
  std::vector<Member> report;

  vtkSmartPointer<vtkAlgorithm> source = confocal::MakeStackSource(o.Input);
  const confocal::AbortOnInterrupt abortable(source);
  const std::string input = confocal::StackInputName(o.Input);
  errors->Watch(source);
  progress->Watch(source, o.Input.Inputs.empty() ? "phantom" : "reading");
  source->UpdateInformation();
  errors->Check();
  if (!o.Info)
  {
    CheckMemory(o, source, input);
  }
  source->Update();
  progress->Finish();
  errors->Check();
  vtkImageData* volume = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  if (!volume || !volume->GetPointData()->GetScalars() || volume->GetNumberOfPoints() == 0)
  {
    throw RunError(input + ": no voxels were read");
  }
  WarnAboutNonFiniteVoxels(volume, input);
  timings.emplace_back("read", Json::Number(stopwatch.Lap()));

  if (o.Info)
  {
    std::cout << InfoJson(volume, source, input) << "\n";
    return 0;
  }
  if (!o.WriteVolume.empty())
  {
    vtkNew<vtkConfocalStackWriter> writer;
    const confocal::AbortOnInterrupt abortableWriter(writer);
    errors->Watch(writer);
    writer->SetInputData(volume);
    writer->SetFileName(o.WriteVolume.c_str());
    writer->Write();
    errors->Check();
    timings.emplace_back("write_volume", Json::Number(stopwatch.Lap()));
  }
  if (o.Output.empty())
  {
    return 0;
  }
  const std::vector<int> channels = SelectChannels(o.Channels, volume);
  const std::vector<confocal::rendering::Rgb> colours = ShownColors(o, channels,
    vtkConfocalStackMetadata::ReadFrom(
      volume, volume->GetPointData()->GetScalars()->GetNumberOfComponents()));

  std::vector<std::string> windows;
  if (o.Turntable > 0)
  {
    const auto frames = RenderTurntable(o, volume, errors, progress, report);
    timings.emplace_back("render", Json::Number(stopwatch.Lap()));
    const std::vector<std::array<double, 2>> film = FilmWindows(o, frames, channels);
    std::vector<vtkSmartPointer<vtkImageData>> pictures;
    for (const auto& frame : frames)
    {
      pictures.push_back(Colour(o, frame, channels, colours, film, errors, &windows));
    }
    if (confocal::LowerCaseExtension(o.Output) == "gif")
    {
      confocal::WriteAnimatedGif(pictures, o.Output, o.FramesPerSecond);
    }
    else
    {
      std::vector<std::string> names;
      confocal::io::ExpandFilePattern(o.Output, 0, o.Turntable - 1, names); // checked by the parser
      for (std::size_t k = 0; k < pictures.size(); ++k)
      {
        confocal::WritePicture(pictures[k], names[k]);
      }
    }
    report.emplace_back("frames", Json::Number(o.Turntable));
  }
  else
  {
    vtkSmartPointer<vtkImageData> image = o.Axis ? Project(o, volume, errors, progress, report)
                                                 : Render(o, volume, errors, progress, report);
    timings.emplace_back(o.Axis ? "project" : "render", Json::Number(stopwatch.Lap()));
    if (o.Float)
    {
      confocal::WriteFloatTiff(KeepComponents(image, channels), o.Output);
    }
    else
    {
      const std::vector<std::array<double, 2>> fixed = o.Window
        ? std::vector<std::array<double, 2>>(channels.size(), *o.Window)
        : std::vector<std::array<double, 2>>();
      if (o.Axis)
      {
        image = PhysicalAspect(o, image, report);
      }
      confocal::WritePicture(
        Colour(o, image, channels, colours, fixed, errors, &windows), o.Output);
    }
  }
  timings.emplace_back("colour_and_write", Json::Number(stopwatch.Lap()));

  if (o.Json)
  {
    std::vector<std::string> channelList;
    for (int c : channels)
    {
      channelList.push_back(Json::Number(c));
    }
    std::vector<Member> members = { { "input", Json::String(input) },
      { "mode", Json::String(o.Mode) }, { "threshold", Json::Number(o.Threshold) } };
    members.insert(members.end(), report.begin(), report.end());
    members.insert(members.end(),
      { { "channels", Json::Array(channelList) }, { "windows", Json::Array(windows) },
        { "output", Json::String(o.Output) },
        { "threads", Json::Number(vtkSMPTools::GetEstimatedNumberOfThreads()) },
        { "timings_s", Json::Object(timings, 2) } });
    std::cout << Json::Object(members) << "\n";
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  confocal::RenderOptions options;
  std::string help;
  confocal::Interruption::Install(); // Ctrl-C stops the work and leaves no partial output
  struct Cleanup
  {
    ~Cleanup() { confocal::Interruption::ForgetAll(); }
  } cleanup;
  try
  {
    confocal::ParseRenderOptions(argc, argv, options, help);
    if (options.Help)
    {
      std::cout << help;
      return 0;
    }
    if (options.Version)
    {
      std::cout << "confocal-render " << CONFOCALDVR_VERSION << "\n";
      return 0;
    }
    return Run(options);
  }
  catch (const confocal::Interrupted& e)
  {
    std::cerr << (isatty(STDERR_FILENO) ? "\n" : "") << "confocal-render: " << e.what()
              << "; no output file was left unfinished\n";
    return 128 + e.Signal;
  }
  catch (const confocal::UsageError& e)
  {
    std::cerr << "confocal-render: " << e.what() << "\n"
              << "Try 'confocal-render --help'.\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "confocal-render: " << e.what() << "\n";
    return 1;
  }
}

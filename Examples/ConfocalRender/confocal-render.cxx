// confocal-render: renders a confocal z-stack or the built-in phantom to a picture.
// See `confocal-render --help` and README.md.
#include "confocalProgramSupport.h"
#include "confocalPseudocolor.h"
#include "confocalRenderOptions.h"

#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalPseudocolorFilter.h"
#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackReader.h"
#include "vtkConfocalStackWriter.h"
#include "vtkConfocalThreads.h"
#include "vtkIntensityProjectionFilter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <chrono>
#include <iostream>

namespace
{
using confocal::Json;
using confocal::RunError;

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

// The stack reader for the INPUT arguments, or the phantom when there are none.
vtkSmartPointer<vtkAlgorithm> MakeSource(const confocal::RenderOptions& o)
{
  if (o.Inputs.empty())
  {
    auto phantom = vtkSmartPointer<vtkConfocalPhantomSource>::New();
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
    phantom->SetPreset(o.Phantom.c_str());
    phantom->SetSeed(o.Seed);
    phantom->SetNoise(!o.Clean);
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

std::string InputName(const confocal::RenderOptions& o)
{
  if (o.Inputs.empty())
  {
    return "phantom:" + o.Phantom + (o.Clean ? ":clean" : "");
  }
  return o.Inputs.size() == 1
    ? o.Inputs.front()
    : o.Inputs.front() + " (+" + std::to_string(o.Inputs.size() - 1) + " files)";
}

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

std::string InfoJson(vtkImageData* volume, const std::string& input)
{
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  const int channels = scalars->GetNumberOfComponents();
  const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(volume, channels);
  int dims[3];
  volume->GetDimensions(dims);
  const double* spacing = volume->GetSpacing();
  std::vector<std::string> names, ranges;
  for (int c = 0; c < channels; ++c)
  {
    names.push_back(Json::String(metadata.ChannelNames[static_cast<size_t>(c)]));
    double range[2];
    scalars->GetRange(range, c);
    ranges.push_back(Json::Array({ Json::Number(range[0]), Json::Number(range[1]) }));
  }
  return Json::Object({ { "input", Json::String(input) },
    { "dimensions",
      Json::Array({ Json::Number(dims[0]), Json::Number(dims[1]), Json::Number(dims[2]) }) },
    { "spacing",
      Json::Array(
        { Json::Number(spacing[0]), Json::Number(spacing[1]), Json::Number(spacing[2]) }) },
    { "unit", Json::String(metadata.SpacingUnit) }, { "channels", Json::Array(names) },
    { "scalar_type", Json::String(ScalarTypeName(scalars->GetDataType())) },
    { "significant_bits", Json::Number(metadata.SignificantBits) },
    { "range", Json::Array(ranges) } });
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

int Run(const confocal::RenderOptions& o)
{
  vtkConfocalThreads::UseParallelBackend(o.Threads);
  vtkNew<confocal::ErrorCollector> errors;
  vtkNew<confocal::ProgressBar> progress;
  progress->SetEnabled(o.Progress);
  Stopwatch stopwatch;
  std::vector<std::pair<std::string, std::string>> timings;

  vtkSmartPointer<vtkAlgorithm> source = MakeSource(o);
  const std::string input = InputName(o);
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
  timings.emplace_back("read", Json::Number(stopwatch.Lap()));

  if (o.Info)
  {
    std::cout << InfoJson(volume, input) << "\n";
    return 0;
  }
  if (!o.WriteVolume.empty())
  {
    vtkNew<vtkConfocalStackWriter> writer;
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

  vtkNew<vtkIntensityProjectionFilter> projection;
  errors->Watch(projection);
  progress->Watch(projection, "projecting");
  projection->SetInputData(volume);
  projection->SetMode(confocal::ParseChoice(o.Mode, { "fip", "mip", "sip", "aip" }, "--mode"));
  projection->SetAxis(o.Axis);
  if (o.Slab)
  {
    projection->SetSlabRange((*o.Slab)[0], (*o.Slab)[1]);
  }
  projection->SetThreshold(o.Threshold);
  projection->SetFromHighEnd(o.FromHighEnd);
  projection->Update();
  progress->Finish();
  errors->Check();
  timings.emplace_back("project", Json::Number(stopwatch.Lap()));

  std::vector<std::string> windows;
  if (o.Float)
  {
    confocal::WriteFloatTiff(KeepComponents(projection->GetOutput(), channels), o.Output);
  }
  else
  {
    vtkNew<vtkConfocalPseudocolorFilter> colour;
    errors->Watch(colour);
    colour->SetInputConnection(projection->GetOutputPort());
    const int components =
      projection->GetOutput()->GetPointData()->GetScalars()->GetNumberOfComponents();
    const std::vector<confocal::Rgb> defaults =
      confocal::DefaultChannelColors(static_cast<int>(channels.size()));
    if (!o.Colors.empty() && o.Colors.size() != channels.size())
    {
      throw confocal::UsageError("--colors: " + std::to_string(o.Colors.size()) + " colours for " +
        std::to_string(channels.size()) + " shown channels");
    }
    for (int c = 0; c < components; ++c)
    {
      colour->SetChannelVisibility(c, false);
    }
    for (size_t k = 0; k < channels.size(); ++k)
    {
      confocal::Rgb rgb = defaults[k];
      if (!o.Colors.empty() && !confocal::ParseColor(o.Colors[k], rgb))
      {
        throw confocal::UsageError("--colors: unknown colour '" + o.Colors[k] + "'");
      }
      colour->SetChannelVisibility(channels[k], true);
      colour->SetChannelColor(channels[k], rgb[0], rgb[1], rgb[2]);
      if (o.Window)
      {
        colour->SetChannelWindow(channels[k], (*o.Window)[0], (*o.Window)[1]);
      }
    }
    colour->SetAutoWindow(!o.Window);
    colour->SetLowPercentile(o.Percentiles[0]);
    colour->SetHighPercentile(o.Percentiles[1]);
    colour->Update();
    errors->Check();
    for (int c : channels)
    {
      const auto w = colour->GetUsedWindow(c);
      windows.push_back(Json::Array({ Json::Number(w[0]), Json::Number(w[1]) }));
    }
    confocal::WritePicture(colour->GetOutput(), o.Output);
  }
  timings.emplace_back("colour_and_write", Json::Number(stopwatch.Lap()));

  if (o.Json)
  {
    int dims[3];
    projection->GetOutput()->GetDimensions(dims);
    std::vector<std::string> channelList;
    for (int c : channels)
    {
      channelList.push_back(Json::Number(c));
    }
    std::cout << Json::Object({ { "input", Json::String(input) }, { "mode", Json::String(o.Mode) },
                   { "axis", Json::String(std::string(1, "xyz"[o.Axis])) },
                   { "threshold", Json::Number(o.Threshold) },
                   { "channels", Json::Array(channelList) }, { "windows", Json::Array(windows) },
                   { "output", Json::String(o.Output) },
                   { "threads", Json::Number(vtkSMPTools::GetEstimatedNumberOfThreads()) },
                   { "timings_s", Json::Object(timings, 2) } })
              << "\n";
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  confocal::RenderOptions options;
  std::string help;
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

#include "confocalStackInput.h"

#include "confocalCommandLine.h"
#include "confocalFileSeries.h"

#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalStackReader.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace confocal
{

void AddStackInputOptions(CommandLine& cli, StackInputOptions& o)
{
  std::string presets;
  for (int i = 0; i < vtkConfocalPhantomSource::GetNumberOfPresets(); ++i)
  {
    presets += std::string(i ? ", " : "") + vtkConfocalPhantomSource::GetPresetName(i);
  }
  cli.AddOption("--phantom", "", "NAME",
    "phantom preset used when no INPUT is given (default " + o.Phantom + "):\n" + presets,
    [&o](const std::string& v) { o.Phantom = v; });
  cli.AddOption("--seed", "", "N", "phantom noise seed (default " + std::to_string(o.Seed) + ")",
    [&o](const std::string& v) { o.Seed = ParseInteger(v, "--seed"); });
  cli.AddFlag("--clean", "", "the phantom's noise-free volume", [&o] { o.Clean = true; });
  cli.AddOption("--files", "", "FIRST,LAST",
    "with INPUT a printf pattern such as slice_%03d.tif: the file numbers",
    [&o](const std::string& v) { o.FileRange = ParseIntegerPair(v, "--files"); });
  cli.AddOption("--spacing", "", "X,Y,Z", "voxel size in micrometres, overriding the file's",
    [&o](const std::string& v)
    {
      const std::array<double, 3> s = ParseVector3(v, "--spacing");
      if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
      {
        throw UsageError("--spacing: values must be positive, got '" + v + "'");
      }
      o.Spacing = s;
    });
  cli.AddOption("--frame", "", "T", "time point to read from a time series (default 0)",
    [&o](const std::string& v)
    {
      o.Frame = ParseInteger(v, "--frame");
      if (o.Frame < 0)
      {
        throw UsageError("--frame: need T >= 0, got '" + v + "'");
      }
    });
}

void CheckStackInputOptions(const StackInputOptions& o)
{
  if (!o.FileRange)
  {
    return;
  }
  if (o.Inputs.size() != 1)
  {
    throw UsageError("--files needs exactly one INPUT pattern");
  }
  // The pattern's syntax and the range are the command line's; missing files are the input's.
  std::vector<std::string> names;
  const std::string problem =
    io::ExpandFilePattern(o.Inputs.front(), (*o.FileRange)[0], (*o.FileRange)[1], names);
  if (!problem.empty())
  {
    throw UsageError("--files: " + problem);
  }
}

vtkSmartPointer<vtkAlgorithm> MakeStackSource(const StackInputOptions& o)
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
      throw UsageError("--phantom: unknown preset '" + o.Phantom + "' (" + known + ")");
    }
    auto phantom = vtkSmartPointer<vtkConfocalPhantomSource>::New();
    phantom->SetPreset(o.Phantom.c_str());
    phantom->SetSeed(o.Seed);
    if (o.Clean)
    {
      phantom->NoiseOff(); // else the preset's: noisy cells, the analytic sphere and cube clean
    }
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

std::string StackInputName(const StackInputOptions& o)
{
  if (o.Inputs.empty())
  {
    return "phantom:" + o.Phantom + (o.Clean ? ":clean" : "");
  }
  return o.Inputs.size() == 1
    ? o.Inputs.front()
    : o.Inputs.front() + " (+" + std::to_string(o.Inputs.size() - 1) + " files)";
}

} // namespace confocal

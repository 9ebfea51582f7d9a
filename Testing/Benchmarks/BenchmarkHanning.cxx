// Benchmark of the Hanning neighbourhood filter in direct volume rendering (the paper's §3.2,
// eq. 14-16): speed against error of its two paths, in one process.
//
// For each phantom preset, projection (parallel, central) and neighbourhood size n (r_max = n,
// as the paper's n = r_max = 3), the same scene is rendered unfiltered (the baseline), with
// FilterMethod Exact (eq. 14-16 summed at every sample) and with FilterMethod Fast: "cold" (the
// filtered volume released before every rendering, so the time includes filtering the volume)
// and "cached" (a re-rendering reusing it, e.g. after a change of threshold or lights). The
// table gives the median times, their ratios to the unfiltered rendering, the error of Fast
// against Exact (RMS over the image relative to the RMS of the Exact image, and the largest
// difference relative to the largest Exact value), the filtered volume's memory and, in central
// projection, the filter's worst-case error bound. The scene is the paper's Fig. 15: front to
// back compositing, transparency 0.85, I0 0.2, Phong (a = 0.2, d = s = 0.4), threshold 0.1,
// Bresenham traversal, view angle 15 degrees, an oblique view (azimuth 30, elevation 35).
// The fast variants keep the filter's memory limit (FilteredVolumeMemoryLimit, or
// --memory-limit); "no limit" is the cold fast variant without one, for what the limit costs.
// Run:
//   build/hanning/bin/BenchmarkHanning [--presets=paramecium-18,euplotes-2x27] [--sizes=1,2,3]
//     [--image=512] [--repetitions=3] [--exact-repetitions=1] [--projections=parallel,central]
//     [--tolerance=DEGREES] [--memory-limit=MIB] [--smoke]
//     [--write-images=<directory>] [google-benchmark flags]
// --write-images writes every image's Intensity as raw float32 (W x H x channels, bottom row
// first), named after the benchmark with '/' replaced by '_'.
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::vector<std::string> Presets = { "paramecium-18", "euplotes-2x27", "tobacco-100" };
  std::vector<int> Sizes = { 1, 2, 3 };
  std::vector<std::string> Projections = { "parallel", "central" };
  int Image = 512;
  int Repetitions = 3;
  int ExactRepetitions = 1;   ///< the exact path is slow: fewer repetitions (0: not run)
  double Tolerance = 0.0;     ///< FastAngularTolerance, degrees (0: the filter's default)
  double MemoryLimit = -1.0;  ///< FilteredVolumeMemoryLimit, MiB (< 0: the filter's default)
  std::string ImageDirectory; ///< where to write the images as raw float32 (empty: nowhere)
};

enum class Variant
{
  Plain,
  Exact,
  FastCold,
  FastCached,
  FastCentres,   ///< cold, FilterInterpolation off: the filtered field read at the voxels' centres
  FastUnlimited, ///< cold, no memory limit
  FastTurned     ///< the camera turned by 1 degree before each rendering: a user turning the view
};
const char* Name(Variant v)
{
  switch (v)
  {
    case Variant::Plain:
      return "plain";
    case Variant::Exact:
      return "exact";
    case Variant::FastCold:
      return "fast";
    case Variant::FastCentres:
      return "fast-centres";
    case Variant::FastUnlimited:
      return "fast-unlimited";
    case Variant::FastTurned:
      return "fast-turned";
    default:
      return "fast-cached";
  }
}

struct Scene
{
  std::string Preset;
  vtkSmartPointer<vtkImageData> Volume;
  bool Central = false;
  int Image = 512;
  double Tolerance = 0.0;
  double MemoryLimit = -1.0;
};

/// What a benchmark left behind for the tables.
struct Result
{
  std::vector<float> Intensity;
  double Bytes = 0.0;
  double Bound = 0.0;
  long long Freed = 0; ///< bricks the memory limit freed
};
std::map<std::string, Result>& Results()
{
  static std::map<std::string, Result> results;
  return results;
}

/// What went wrong in the runs (a failed update, an image of the wrong size or not finite):
/// printed at the end, and the program exits 1.
std::vector<std::string>& Failures()
{
  static std::vector<std::string> failures;
  return failures;
}

/// Counts the error events of an algorithm (a failed RequestData reports one).
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* message) override
  {
    ++this->Count;
    this->Last = message ? static_cast<const char*>(message) : "";
  }
  int Count = 0;
  std::string Last;
};

std::string Key(const Scene& scene, int n, Variant v)
{
  return scene.Preset + "/" + (scene.Central ? "central" : "parallel") + "/n" + std::to_string(n) +
    "/" + Name(v);
}

/// The paper's Fig. 15 scene on an oblique view of the volume.
void Configure(
  vtkConfocalRayCastFilter* filter, vtkCamera* camera, const Scene& scene, int n, Variant variant)
{
  filter->SetInputData(scene.Volume);
  filter->SetOutputSize(scene.Image, scene.Image);
  camera->SetViewAngle(15.0);
  camera->SetParallelProjection(!scene.Central);
  filter->SetCamera(camera);
  filter->ResetCamera(scene.Volume);
  camera->Azimuth(30.0);
  camera->Elevation(35.0);
  camera->OrthogonalizeViewUp();
  filter->SetModeToFrontToBack();
  filter->SetTraversalToBresenham();
  filter->SetTransparency(0.85);
  filter->SetThreshold(0.1);
  filter->SetBackgroundIntensity(0.2);
  filter->ShadeOn();
  filter->SetAmbient(0.2);
  filter->SetDiffuse(0.4);
  filter->SetSpecular(0.4);
  filter->SetAmbientLightIntensity(0.2);
  filter->SetNeighbourhoodSize(variant == Variant::Plain ? 0 : n);
  filter->SetActivityRadius(n);
  filter->SetFilterMethod(variant == Variant::Exact ? vtkConfocalRayCastFilter::EXACT_FILTER
                                                    : vtkConfocalRayCastFilter::FAST_FILTER);
  filter->SetFilterInterpolation(variant != Variant::FastCentres);
  if (scene.Tolerance > 0.0)
  {
    filter->SetFastAngularTolerance(scene.Tolerance);
  }
  if (variant == Variant::FastUnlimited)
  {
    filter->SetFilteredVolumeMemoryLimit(0.0);
  }
  else if (scene.MemoryLimit >= 0.0)
  {
    filter->SetFilteredVolumeMemoryLimit(scene.MemoryLimit);
  }
}

void Render(benchmark::State& state, const Scene* scene, int n, Variant variant)
{
  vtkNew<vtkConfocalRayCastFilter> filter;
  vtkNew<vtkCamera> camera;
  Configure(filter, camera, *scene, n, variant);
  vtkNew<ErrorCounter> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->Update(); // warm-up: block grid (and, cached, the filtered volume)
  double turn = 1.0;
  for (auto _ : state)
  {
    if (variant == Variant::FastCold || variant == Variant::FastCentres ||
      variant == Variant::FastUnlimited)
    {
      state.PauseTiming();
      filter->ReleaseFilteredVolume();
      state.ResumeTiming();
    }
    if (variant == Variant::FastTurned)
    {
      // A new direction (and eye): the filtered volume starts again, as when a user turns the
      // view; back and forth, so that every rendering has the scene of the others.
      state.PauseTiming();
      camera->Azimuth(turn);
      turn = -turn;
      state.ResumeTiming();
    }
    filter->Modified();
    filter->Update();
  }
  const std::string key = Key(*scene, n, variant);
  Result& result = Results()[key];
  auto* intensity =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("Intensity"));
  int dims[3];
  filter->GetOutput()->GetDimensions(dims);
  const vtkIdType pixels = static_cast<vtkIdType>(scene->Image) * scene->Image;
  std::string failure;
  if (errors->Count > 0)
  {
    failure = std::to_string(errors->Count) + " failed updates: " + errors->Last;
  }
  else if (!intensity || dims[0] != scene->Image || dims[1] != scene->Image ||
    intensity->GetNumberOfTuples() != pixels)
  {
    failure = "no Intensity image of " + std::to_string(scene->Image) + " x " +
      std::to_string(scene->Image) + " pixels";
  }
  else
  {
    result.Intensity.assign(
      intensity->GetPointer(0), intensity->GetPointer(0) + intensity->GetNumberOfValues());
    if (!std::all_of(result.Intensity.begin(), result.Intensity.end(),
          [](float v) { return std::isfinite(v); }))
    {
      failure = "values that are not finite";
    }
  }
  if (!failure.empty())
  {
    Failures().push_back(key + ": " + failure);
    state.SkipWithError(failure.c_str());
  }
  result.Bytes = static_cast<double>(filter->GetFilteredVolumeBytes());
  result.Bound = filter->GetFastErrorBound();
  result.Freed = static_cast<long long>(filter->GetNumberOfFreedFilteredBricks());
}

/// Medians of the repetitions (or the single run's time), seconds.
class MedianReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
    {
      if (run.run_type == Run::RT_Iteration || run.aggregate_name == "median")
      {
        this->Seconds[run.run_name.function_name] =
          run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      }
    }
  }
  std::map<std::string, double> Seconds;
};

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    items.push_back(item);
  }
  return items;
}

/// RMS(a - b) / RMS(b) and max |a - b| / max |b|.
void Errors(const std::vector<float>& a, const std::vector<float>& b, double& rms, double& max)
{
  double d2 = 0.0, b2 = 0.0, dmax = 0.0, bmax = 0.0;
  const std::size_t count = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < count; ++i)
  {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    d2 += d * d;
    b2 += static_cast<double>(b[i]) * static_cast<double>(b[i]);
    dmax = std::max(dmax, std::abs(d));
    bmax = std::max(bmax, std::abs(static_cast<double>(b[i])));
  }
  rms = b2 > 0.0 ? std::sqrt(d2 / b2) : 0.0;
  max = bmax > 0.0 ? dmax / bmax : 0.0;
}
} // namespace

int main(int argc, char** argv)
{
  const char* backend = vtkConfocalThreads::UseParallelBackend();
  Options options;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&arg](const char* prefix) -> const char*
    {
      const std::size_t length = std::strlen(prefix);
      return arg.compare(0, length, prefix) == 0 ? arg.c_str() + length : nullptr;
    };
    if (const char* v = value("--presets="))
    {
      options.Presets = Split(v);
    }
    else if (const char* v1 = value("--sizes="))
    {
      options.Sizes.clear();
      for (const std::string& s : Split(v1))
      {
        options.Sizes.push_back(std::stoi(s));
      }
    }
    else if (const char* v2 = value("--projections="))
    {
      options.Projections = Split(v2);
    }
    else if (const char* v3 = value("--image="))
    {
      options.Image = std::stoi(v3);
    }
    else if (const char* v4 = value("--repetitions="))
    {
      options.Repetitions = std::max(1, std::stoi(v4));
    }
    else if (const char* v8 = value("--memory-limit="))
    {
      options.MemoryLimit = std::atof(v8);
    }
    else if (const char* v7 = value("--tolerance="))
    {
      options.Tolerance = std::stod(v7);
    }
    else if (const char* v6 = value("--exact-repetitions="))
    {
      options.ExactRepetitions = std::max(0, std::stoi(v6));
    }
    else if (const char* v5 = value("--write-images="))
    {
      options.ImageDirectory = v5;
    }
    else if (arg == "--smoke")
    {
      options.Presets = { "paramecium-18" };
      options.Sizes = { 1 };
      options.Image = 48;
      options.Repetitions = 1;
    }
    else
    {
      rest.push_back(argv[i]);
    }
  }
  int restCount = static_cast<int>(rest.size());
  benchmark::Initialize(&restCount, rest.data());

  std::vector<Scene> scenes;
  std::map<std::string, vtkSmartPointer<vtkImageData>> volumes;
  for (const std::string& preset : options.Presets)
  {
    vtkNew<vtkConfocalPhantomSource> phantom;
    phantom->SetPreset(preset.c_str());
    phantom->Update();
    volumes[preset] = phantom->GetOutput();
    for (const std::string& projection : options.Projections)
    {
      Scene scene;
      scene.Preset = preset;
      scene.Volume = volumes[preset];
      scene.Central = projection == "central";
      scene.Image = options.Image;
      scene.Tolerance = options.Tolerance;
      scene.MemoryLimit = options.MemoryLimit;
      scenes.push_back(scene);
    }
  }
  for (const Scene& scene : scenes)
  {
    auto add = [&](int n, Variant v)
    {
      const int repetitions = v == Variant::Exact ? options.ExactRepetitions : options.Repetitions;
      benchmark::RegisterBenchmark(Key(scene, n, v).c_str(), Render, &scene, n, v)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(repetitions > 1);
    };
    add(0, Variant::Plain);
    for (int n : options.Sizes)
    {
      if (options.ExactRepetitions > 0)
      {
        add(n, Variant::Exact);
      }
      add(n, Variant::FastCentres);
      add(n, Variant::FastCold);
      add(n, Variant::FastCached);
      add(n, Variant::FastUnlimited);
      add(n, Variant::FastTurned);
    }
  }

  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  if (!options.ImageDirectory.empty())
  {
    for (const auto& entry : Results())
    {
      std::string name = entry.first;
      std::replace(name.begin(), name.end(), '/', '_');
      std::ofstream file(options.ImageDirectory + "/" + name + ".f32", std::ios::binary);
      file.write(reinterpret_cast<const char*>(entry.second.Intensity.data()),
        static_cast<std::streamsize>(entry.second.Intensity.size() * sizeof(float)));
    }
  }
  auto& seconds = reporter.Seconds;
  std::cout
    << "\nvtkSMPTools backend " << backend << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
    << " threads; " << options.Image << " x " << options.Image << " pixels; medians of "
    << options.Repetitions << " (Exact: " << options.ExactRepetitions << ")\n"
    << "times in seconds, (ratio to the unfiltered rendering); error of Fast against "
       "Exact: RMS relative to the RMS of Exact, max relative to the max of Exact\n\n"
    << "| preset | projection | n | unfiltered | Exact | Fast at voxel centres "
       "| Fast (filtering + rendering) | Fast / at centres | Fast, cached | Fast error RMS "
       "| Fast error max | filtered volume (bricks freed) | Fast, no memory limit | no limit: "
       "filtered volume | bound | Fast, view turned by 1 degree |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
       "| --- | --- |\n";
  for (const Scene& scene : scenes)
  {
    const double plain = seconds[Key(scene, 0, Variant::Plain)];
    for (int n : options.Sizes)
    {
      const double exact = seconds[Key(scene, n, Variant::Exact)];
      const double fast = seconds[Key(scene, n, Variant::FastCold)];
      const double centres = seconds[Key(scene, n, Variant::FastCentres)];
      const double cached = seconds[Key(scene, n, Variant::FastCached)];
      const double unlimited = seconds[Key(scene, n, Variant::FastUnlimited)];
      const double turned = seconds[Key(scene, n, Variant::FastTurned)];
      const Result& u = Results()[Key(scene, n, Variant::FastUnlimited)];
      const Result& e = Results()[Key(scene, n, Variant::Exact)];
      const Result& f = Results()[Key(scene, n, Variant::FastCold)];
      double rms = 0.0, max = 0.0;
      Errors(f.Intensity, e.Intensity, rms, max);
      auto ratio = [plain](double t)
      {
        std::ostringstream s;
        s << std::fixed << std::setprecision(3) << t << " (" << std::setprecision(1)
          << (plain > 0.0 ? t / plain : 0.0) << ")";
        return s.str();
      };
      std::cout << "| " << scene.Preset << " | " << (scene.Central ? "central" : "parallel")
                << " | " << n << " | " << std::fixed << std::setprecision(3) << plain << " | "
                << ratio(exact) << " | " << ratio(centres) << " | " << ratio(fast) << " | "
                << std::setprecision(2) << (centres > 0.0 ? fast / centres : 0.0) << " | "
                << ratio(cached) << " | " << std::scientific << std::setprecision(1) << rms << " | "
                << max << " | " << std::fixed << std::setprecision(1) << f.Bytes / 1048576.0
                << " MB (" << f.Freed << ") | " << ratio(unlimited) << " | " << std::fixed
                << std::setprecision(1) << u.Bytes / 1048576.0 << " MB | " << std::scientific
                << std::setprecision(1) << f.Bound << " | " << ratio(turned) << " |\n";
    }
  }
  for (const std::string& failure : Failures())
  {
    std::cerr << "BenchmarkHanning: " << failure << "\n";
  }
  return Failures().empty() ? 0 : 1;
}

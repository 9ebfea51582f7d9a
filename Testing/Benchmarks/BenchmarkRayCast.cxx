// Benchmark of vtkConfocalRayCastFilter against VTK's volume mappers: speed against error.
//
// The same volume, transfer function, camera and image size are rendered in one process by our
// filter (Trilinear, SampleDistance 1 voxel), by vtkFixedPointVolumeRayCastMapper and by
// vtkOpenGLGPUVolumeRayCastMapper (on Mesa's llvmpipe here: no GPU), for composite,
// composite with shading (ambient + diffuse; and with specular) and MIP. Each image is compared
// with a converged reference: ours, Trilinear, at a very fine step (1/16 voxel; its distance to
// the 1/32 image shows convergence); and, so that no row rests on our renderer as the only
// judge, with a second reference made by VTK's GPU mapper at the same fine step (8-bit, as the
// mappers' images are read back). Each timed run is one rendering after a warm-up rendering
// (ours: Modified() + Update(); VTK: Render() + glFinish, without the read-back), repeated, the
// repetitions of all runs interleaved at random; the tables give the median and best wall time
// and the ratios VTK / ours of the medians of wall and of process CPU time, then the first
// rendering after the voxels changed. A second table gives time and error of each of our
// traversals (Bresenham, Exact, Trilinear at 2, 1, 0.5, 0.25 voxel).
// Every mapping of parameters is in docs/benchmarks.md. Run (VTK's OpenGL needs an X display):
//
//   LP_NUM_THREADS=2 xvfb-run -a -s "-screen 0 1024x768x24" build/bench/bin/BenchmarkRayCast
//     [--volumes=cell-256,paramecium-18,euplotes-2x27] [--image=512] [--repetitions=7]
//     [--reference-step=0.0625] [--check-step=0.03125] [--central] [--smoke]
//     [--write-images=<directory>] [--timings-only] [--vtk-step=1] [--tolerance=1e-4]
//     [--json=<file>] [google-benchmark flags]
//
// --json writes the tables' points (renderer, traversal and step, row, median time, RMS) for
// scripts/plot-speed-error.py, which draws the speed-against-error plot of docs/benchmarks.md.
//
// A volume is cell-<n> (the synthetic cell of RayCastTiming, n^3) or a phantom preset, with
// :<channel> for a multi-channel one (default channel 1, "structures"). Without an X display
// the program exits with 77 (skipped).
#include "BenchmarkRayCastRenderers.h"
#include "BenchmarkRayCastScenes.h"

#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkSMPTools.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using bench::Look;

struct Options
{
  std::vector<std::string> Volumes = { "cell-256", "paramecium-18", "euplotes-2x27" };
  int Image = 512;
  int Repetitions = 7;
  double ReferenceStep = 1.0 / 16.0;
  double CheckStep = 1.0 / 32.0; ///< 0: no convergence check
  bool Central = false;
  bool Smoke = false;
  std::string ImageDirectory; ///< where to write the images as PNG files (empty: nowhere)
  bool Errors = true;         ///< false: timings only (for profiling)
  double VtkStep = 1.0;       ///< VTK's sample distance, voxels
  double Tolerance = 1e-4;    ///< our TerminationTolerance (the filter's default)
  std::string JsonFile;       ///< where to write the points as JSON (empty: nowhere)
};

/// Our traversals in the second table (Trilinear 2 beyond the list: a cheaper point of
/// the speed/error curve).
struct Traversal
{
  const char* Name;
  int Method;
  double Step;
};
const std::vector<Traversal>& Traversals()
{
  static const std::vector<Traversal> traversals = {
    { "Bresenham", vtkConfocalRayCastFilter::BRESENHAM, 1.0 },
    { "Exact", vtkConfocalRayCastFilter::EXACT, 1.0 },
    { "Trilinear 2", vtkConfocalRayCastFilter::TRILINEAR, 2.0 },
    { "Trilinear 1", vtkConfocalRayCastFilter::TRILINEAR, 1.0 },
    { "Trilinear 0.5", vtkConfocalRayCastFilter::TRILINEAR, 0.5 },
    { "Trilinear 0.25", vtkConfocalRayCastFilter::TRILINEAR, 0.25 },
  };
  return traversals;
}
const std::vector<Look>& TraversalLooks()
{
  static const std::vector<Look> looks = { Look::Composite, Look::ShadedSpecular, Look::Maximum };
  return looks;
}

/// One row of the first table: errors against the reference, the VTK scenes.
struct Row
{
  Look Appearance = Look::Composite;
  double Convergence = -1.0; ///< RMS(reference, reference at the check step)
  double Ours = 0.0, Ours8 = 0.0, FixedPoint = 0.0, Gpu = 0.0;
  double VtkPeak[2] = { 0.0, 0.0 }; ///< brightest pixel of each VTK image (sanity)
  /// RMS against the GPU mapper at the reference step: ours (8-bit), fixed point, GPU at the
  /// timed step, and our reference (8-bit): how far the two references are apart.
  double VsVtk[4] = { -1.0, -1.0, -1.0, -1.0 };
  int Scene[2] = { -1, -1 }; ///< VtkRenderers ids: fixed point, GPU
  std::map<std::string, double> TraversalError;
};

struct VolumeRun
{
  bench::Volume Data;
  vtkSmartPointer<vtkCamera> Camera;
  std::vector<Row> Rows;
  bench::OursRenderer Ours;
};

// Names of the timed runs.
std::string TimeName(const std::string& what, const VolumeRun& run, Look look)
{
  std::string name = what + "/" + run.Data.Name + "/" + bench::LookName(look);
  for (char& c : name)
  {
    c = c == ' ' ? '_' : c;
  }
  return name;
}

/// Per timed run, over its repetitions: the median and the best wall time, and the median
/// process CPU time (every thread of the process: ours, the fixed-point mapper's, llvmpipe's).
struct Timing
{
  double Median = -1.0;
  double Best = -1.0;
  double Cpu = -1.0;
};

class TimingReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
    {
      const double unit = benchmark::GetTimeUnitMultiplier(run.time_unit);
      Timing& t = this->Times[run.run_name.function_name];
      if (run.run_type == Run::RT_Iteration)
      {
        t.Median = t.Best = run.GetAdjustedRealTime() / unit;
        t.Cpu = run.GetAdjustedCPUTime() / unit;
      }
      else if (run.aggregate_name == "median")
      {
        t.Median = run.GetAdjustedRealTime() / unit;
        t.Cpu = run.GetAdjustedCPUTime() / unit;
      }
      else if (run.aggregate_name == "min")
      {
        t.Best = run.GetAdjustedRealTime() / unit;
      }
    }
  }
  Timing Get(const std::string& name) const
  {
    const auto it = this->Times.find(name);
    return it == this->Times.end() ? Timing() : it->second;
  }

private:
  std::map<std::string, Timing> Times;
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

bench::Volume MakeVolume(const std::string& spec)
{
  if (spec.rfind("cell-", 0) == 0)
  {
    const int n = std::atoi(spec.c_str() + 5);
    if (n < 8 || n > 1024)
    {
      throw std::runtime_error("cell size in " + spec + " is not in [8, 1024]");
    }
    return bench::MakeSyntheticCell(n);
  }
  const std::size_t colon = spec.find(':');
  const std::string preset = spec.substr(0, colon);
  const int channel = colon == std::string::npos ? -1 : std::atoi(spec.c_str() + colon + 1);
  return bench::MakePhantom(preset, channel);
}

std::string Milliseconds(const Timing& t)
{
  char text[48];
  if (t.Median < 0.0)
  {
    return "—";
  }
  const int digits = t.Median < 0.1 ? 1 : 0;
  std::snprintf(text, sizeof(text), "%.*f (%.*f)", digits, t.Median * 1e3, digits, t.Best * 1e3);
  return text;
}

std::string Ratio(double a, double b)
{
  char text[32];
  if (a < 0.0 || b <= 0.0)
  {
    return "—";
  }
  std::snprintf(text, sizeof(text), "%.2f", a / b);
  return text;
}

std::string Error(double e)
{
  char text[32];
  if (e < 0.0)
  {
    return "—";
  }
  std::snprintf(text, sizeof(text), "%.2e", e);
  return text;
}

std::string Load()
{
  double load[3] = { -1.0, -1.0, -1.0 };
  if (getloadavg(load, 3) < 3)
  {
    return "unknown";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return text;
}

/// Reads our flags; the others are left for Google Benchmark.
bool ParseOptions(int argc, char** argv, Options& options, std::vector<char*>& rest)
{
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&arg](const char* flag) -> const char*
    {
      const std::size_t n = std::strlen(flag);
      return arg.compare(0, n, flag) == 0 ? arg.c_str() + n : nullptr;
    };
    if (const char* v = value("--volumes="))
    {
      options.Volumes = Split(v);
    }
    else if (const char* v1 = value("--image="))
    {
      options.Image = std::atoi(v1);
    }
    else if (const char* v2 = value("--repetitions="))
    {
      options.Repetitions = std::atoi(v2);
    }
    else if (const char* v3 = value("--reference-step="))
    {
      options.ReferenceStep = std::atof(v3);
    }
    else if (const char* v4 = value("--check-step="))
    {
      options.CheckStep = std::atof(v4);
    }
    else if (const char* v5 = value("--write-images="))
    {
      options.ImageDirectory = v5;
    }
    else if (const char* v6 = value("--vtk-step="))
    {
      options.VtkStep = std::atof(v6);
    }
    else if (const char* v7 = value("--tolerance="))
    {
      options.Tolerance = std::atof(v7);
    }
    else if (const char* v8 = value("--json="))
    {
      options.JsonFile = v8;
    }
    else if (arg == "--timings-only")
    {
      options.Errors = false;
    }
    else if (arg == "--central")
    {
      options.Central = true;
    }
    else if (arg == "--smoke")
    {
      options.Smoke = true;
      options.Volumes = { "cell-32", "paramecium-18" };
      options.Image = 64;
      options.Repetitions = 1;
      options.ReferenceStep = 0.25;
      options.CheckStep = 0.125;
    }
    else
    {
      rest.push_back(argv[i]);
    }
  }
  if (options.Image < 8 || options.Image > 4096 || options.Repetitions < 1 ||
    !(options.ReferenceStep >= 1e-3) || options.CheckStep < 0.0 || !(options.VtkStep > 0.0) ||
    !(options.Tolerance >= 0.0 && options.Tolerance <= 1.0) || options.Volumes.empty())
  {
    std::cerr << "BenchmarkRayCast: bad options (image in [8, 4096], repetitions >= 1, "
                 "reference step >= 0.001, check step >= 0, at least one volume)\n";
    return false;
  }
  return true;
}

/// Writes an image in [0, 1] as an 8-bit grey PNG file <directory>/<volume>_<look>_<what>.png.
void WriteImage(const Options& options, const VolumeRun& run, Look look, const std::string& what,
  const std::vector<float>& image)
{
  if (options.ImageDirectory.empty())
  {
    return;
  }
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(options.Image, options.Image, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(picture->GetScalarPointer());
  const std::vector<float> q = bench::Quantized8(image);
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    p[i] = static_cast<unsigned char>(std::lround(q[i] * 255.0f));
  }
  std::string name = run.Data.Name + "_" + bench::LookName(look) + "_" + what;
  for (char& c : name)
  {
    c = std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName((options.ImageDirectory + "/" + name + ".png").c_str());
  writer->Write();
}

/// The largest RMS error (normalised) a renderer may show against the reference. --smoke (its
/// fixed volumes and 64^2 pictures): a few times the largest measured (cell-32 and
/// paramecium-18, ours / fixed point / GPU on llvmpipe: composite up to 8.5e-3, shaded up to
/// 1.4e-2, MIP up to 3.0e-2), so that a renderer that drifts fails; other runs: a quarter of the
/// range, which only a broken mapping reaches.
double ErrorLimit(const Options& options, Look look)
{
  if (!options.Smoke)
  {
    return 0.25;
  }
  switch (look)
  {
    case Look::Composite:
      return 0.03;
    case Look::Shaded:
    case Look::ShadedSpecular:
      return 0.05;
    default:
      return 0.1;
  }
}

/// Renders every image once and measures its error; returns false if a VTK image is black or
/// an error is not below ErrorLimit().
bool MeasureErrors(VolumeRun& run, bench::VtkRenderers& vtk, const Options& options)
{
  bool ok = true;
  for (Look look : bench::AllLooks())
  {
    Row row;
    row.Appearance = look;
    const bool traversalRow =
      std::find(TraversalLooks().begin(), TraversalLooks().end(), look) != TraversalLooks().end();
    if (!options.Errors)
    {
      row.Ours = row.Ours8 = row.FixedPoint = row.Gpu = -1.0;
      for (int m = 0; m < 2; ++m)
      {
        row.Scene[m] = vtk.Add(
          run.Data, run.Camera, look, static_cast<bench::VtkRenderers::Mapper>(m), options.VtkStep);
      }
      for (const Traversal& t : Traversals())
      {
        if (traversalRow)
        {
          row.TraversalError[t.Name] = -1.0;
        }
      }
      run.Rows.push_back(row);
      continue;
    }
    run.Ours.Setup(run.Data, run.Camera, options.Image, look, vtkConfocalRayCastFilter::TRILINEAR,
      options.ReferenceStep, 1e-6);
    const std::vector<float> reference = run.Ours.Image();
    WriteImage(options, run, look, "reference", reference);
    if (options.CheckStep > 0.0)
    {
      run.Ours.Setup(run.Data, run.Camera, options.Image, look, vtkConfocalRayCastFilter::TRILINEAR,
        options.CheckStep, 1e-6);
      row.Convergence = bench::RmsDifference(reference, run.Ours.Image());
    }
    run.Ours.Setup(run.Data, run.Camera, options.Image, look, vtkConfocalRayCastFilter::TRILINEAR,
      1.0, options.Tolerance);
    const std::vector<float> ours = run.Ours.Image();
    WriteImage(options, run, look, "ours", ours);
    row.Ours = bench::RmsDifference(reference, ours);
    row.Ours8 = bench::RmsDifference(reference, bench::Quantized8(ours));
    std::vector<float> mapped[2];
    for (int m = 0; m < 2; ++m)
    {
      const auto mapper = static_cast<bench::VtkRenderers::Mapper>(m);
      row.Scene[m] = vtk.Add(run.Data, run.Camera, look, mapper, options.VtkStep);
      vtk.Show(row.Scene[m]);
      const std::vector<float> image = vtk.Image();
      mapped[m] = image;
      WriteImage(options, run, look, m == 0 ? "fixed_point" : "gpu", image);
      (m == 0 ? row.FixedPoint : row.Gpu) = bench::RmsDifference(reference, image);
      for (float v : image)
      {
        row.VtkPeak[m] = std::max(row.VtkPeak[m], static_cast<double>(v));
      }
      if (!(row.VtkPeak[m] > 0.02))
      {
        std::cerr << "BenchmarkRayCast: " << bench::VtkRenderers::MapperName(mapper)
                  << " rendered a black image (" << run.Data.Name << ", " << bench::LookName(look)
                  << ")\n";
        ok = false;
      }
    }
    // The second judge: VTK's GPU mapper at the reference step (a scene that is not timed).
    vtk.Show(vtk.Add(run.Data, run.Camera, look, bench::VtkRenderers::Gpu, options.ReferenceStep));
    const std::vector<float> vtkReference = vtk.Image();
    WriteImage(options, run, look, "gpu_reference", vtkReference);
    row.VsVtk[0] = bench::RmsDifference(vtkReference, bench::Quantized8(ours));
    row.VsVtk[1] = bench::RmsDifference(vtkReference, mapped[0]);
    row.VsVtk[2] = bench::RmsDifference(vtkReference, mapped[1]);
    row.VsVtk[3] = bench::RmsDifference(vtkReference, bench::Quantized8(reference));
    for (const double error : { row.Ours, row.FixedPoint, row.Gpu })
    {
      if (!(error < ErrorLimit(options, look)))
      {
        std::cerr << "BenchmarkRayCast: RMS error " << error << " (" << run.Data.Name << ", "
                  << bench::LookName(look) << ") is not below " << ErrorLimit(options, look)
                  << "\n";
        ok = false;
      }
    }
    if (std::find(TraversalLooks().begin(), TraversalLooks().end(), look) != TraversalLooks().end())
    {
      for (const Traversal& t : Traversals())
      {
        run.Ours.Setup(
          run.Data, run.Camera, options.Image, look, t.Method, t.Step, options.Tolerance);
        row.TraversalError[t.Name] = bench::RmsDifference(reference, run.Ours.Image());
      }
    }
    std::printf("%-24s %-30s ref. convergence %s, RMS ours %s (8-bit %s), fixed point %s, GPU %s\n",
      run.Data.Name.c_str(), bench::LookName(look), Error(row.Convergence).c_str(),
      Error(row.Ours).c_str(), Error(row.Ours8).c_str(), Error(row.FixedPoint).c_str(),
      Error(row.Gpu).c_str());
    std::fflush(stdout);
    run.Rows.push_back(row);
  }
  return ok;
}

void RegisterTimings(VolumeRun& run, bench::VtkRenderers& vtk, const Options& options)
{
  auto configure = [&options](benchmark::internal::Benchmark* b)
  {
    b->Iterations(1)
      ->Repetitions(options.Repetitions)
      ->ComputeStatistics(
        "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
      ->ReportAggregatesOnly(true)
      ->MeasureProcessCPUTime()
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  };
  VolumeRun* r = &run;
  bench::VtkRenderers* v = &vtk;
  const int size = options.Image;
  for (const Row& row : run.Rows)
  {
    const Look look = row.Appearance;
    const double tolerance = options.Tolerance;
    auto ours = [r, size, look, tolerance](int method, double step, bool dataChanged)
    {
      return [r, size, look, tolerance, method, step, dataChanged](benchmark::State& state)
      {
        r->Ours.Setup(r->Data, r->Camera, size, look, method, step, tolerance);
        r->Ours.Render(); // warm-up: block grid and tables
        for (auto _ : state)
        {
          if (dataChanged)
          {
            state.PauseTiming();
            bench::MarkDataModified(r->Data);
            state.ResumeTiming();
          }
          r->Ours.Render();
        }
      };
    };
    configure(benchmark::RegisterBenchmark(
      TimeName("ours", run, look).c_str(), ours(vtkConfocalRayCastFilter::TRILINEAR, 1.0, false)));
    configure(benchmark::RegisterBenchmark(TimeName("ours_data_changed", run, look).c_str(),
      ours(vtkConfocalRayCastFilter::TRILINEAR, 1.0, true)));
    for (int m = 0; m < 2; ++m)
    {
      const int id = row.Scene[m];
      const std::string name = m == 0 ? "fixed_point" : "gpu";
      for (const bool dataChanged : { false, true })
      {
        configure(benchmark::RegisterBenchmark(
          TimeName(name + (dataChanged ? "_data_changed" : ""), run, look).c_str(),
          [r, v, id, dataChanged](benchmark::State& state)
          {
            v->Show(id);
            v->Render(); // warm-up: shaders, texture, gradients
            for (auto _ : state)
            {
              if (dataChanged)
              {
                state.PauseTiming();
                bench::MarkDataModified(r->Data);
                state.ResumeTiming();
              }
              v->Render();
            }
          }));
      }
    }
    if (!row.TraversalError.empty())
    {
      for (const Traversal& t : Traversals())
      {
        configure(benchmark::RegisterBenchmark(
          TimeName(std::string("traversal_") + t.Name, run, look).c_str(),
          ours(t.Method, t.Step, false)));
      }
    }
  }
}

void PrintTables(const std::vector<std::unique_ptr<VolumeRun>>& runs, const TimingReporter& times,
  const Options& options)
{
  auto stepName = [](double step)
  {
    std::ostringstream s;
    if (step > 0.0 && step < 1.0 && std::abs(1.0 / step - std::round(1.0 / step)) < 1e-9)
    {
      s << "1/" << std::lround(1.0 / step);
    }
    else
    {
      s << step;
    }
    return s.str();
  };
  for (const auto& run : runs)
  {
    std::cout << "\n#### " << run->Data.Name << "\n\n"
              << run->Data.Description << " (face voxels above the opacity threshold: "
              << 100.0 * run->Data.OpaqueFaceFraction << " %); image " << options.Image << " x "
              << options.Image << ", " << (options.Central ? "central" : "parallel")
              << " projection; VTK's sample distance " << options.VtkStep
              << " voxel; our termination tolerance " << options.Tolerance
              << ". Times in ms: median (best) of " << options.Repetitions
              << "; ratios of medians, of wall time and of process CPU time. RMS against ours, "
                 "Trilinear, step "
              << stepName(options.ReferenceStep) << " voxel (values in [0, 1], all pixels).\n\n"
              << "| row | ours | fixed point | GPU (llvmpipe) | fixed / ours | GPU / ours | CPU "
                 "fixed / ours | CPU GPU / ours | RMS ours | RMS ours 8-bit | RMS fixed | RMS GPU "
                 "| reference "
              << stepName(options.ReferenceStep) << " vs " << stepName(options.CheckStep)
              << " |\n|";
    for (int i = 0; i < 13; ++i)
    {
      std::cout << " --- |";
    }
    std::cout << "\n";
    auto timing = [&times, &run](const char* what, Look look)
    { return times.Get(TimeName(what, *run, look)); };
    for (const Row& row : run->Rows)
    {
      const Look look = row.Appearance;
      const Timing ours = timing("ours", look), fixed = timing("fixed_point", look),
                   gpu = timing("gpu", look);
      std::cout << "| " << bench::LookName(look) << " | " << Milliseconds(ours) << " | "
                << Milliseconds(fixed) << " | " << Milliseconds(gpu) << " | "
                << Ratio(fixed.Median, ours.Median) << " | " << Ratio(gpu.Median, ours.Median)
                << " | " << Ratio(fixed.Cpu, ours.Cpu) << " | " << Ratio(gpu.Cpu, ours.Cpu) << " | "
                << Error(row.Ours) << " | " << Error(row.Ours8) << " | " << Error(row.FixedPoint)
                << " | " << Error(row.Gpu) << " | " << Error(row.Convergence) << " |\n";
    }
    std::cout << "\nThe same images against the second reference, VTK's GPU mapper at step "
              << stepName(options.ReferenceStep)
              << " voxel (8-bit; RMS, values in [0, 1]). The last column is how far the two "
                 "references are apart (ours 8-bit against it):\n\n"
              << "| row | ours 8-bit | fixed point | GPU | our reference |\n"
              << "| --- | --- | --- | --- | --- |\n";
    for (const Row& row : run->Rows)
    {
      std::cout << "| " << bench::LookName(row.Appearance) << " | " << Error(row.VsVtk[0]) << " | "
                << Error(row.VsVtk[1]) << " | " << Error(row.VsVtk[2]) << " | "
                << Error(row.VsVtk[3]) << " |\n";
    }
    std::cout << "\nThe first rendering after the voxels changed (each repetition marks them "
                 "modified first: our block grid, the fixed-point mapper's gradients and min-max "
                 "volume, the GPU mapper's texture are made again):\n\n"
              << "| row | ours | fixed point | GPU (llvmpipe) | fixed / ours | GPU / ours |\n"
              << "| --- | --- | --- | --- | --- | --- |\n";
    for (const Row& row : run->Rows)
    {
      const Look look = row.Appearance;
      const Timing ours = timing("ours_data_changed", look),
                   fixed = timing("fixed_point_data_changed", look),
                   gpu = timing("gpu_data_changed", look);
      std::cout << "| " << bench::LookName(look) << " | " << Milliseconds(ours) << " | "
                << Milliseconds(fixed) << " | " << Milliseconds(gpu) << " | "
                << Ratio(fixed.Median, ours.Median) << " | " << Ratio(gpu.Median, ours.Median)
                << " |\n";
    }
    std::cout << "\nOur traversals: time in ms, median (best), and RMS error against the same "
                 "reference.\n\n| traversal |";
    for (Look look : TraversalLooks())
    {
      std::cout << " " << bench::LookName(look) << " | RMS |";
    }
    std::cout << "\n| --- |";
    for (std::size_t i = 0; i < TraversalLooks().size(); ++i)
    {
      std::cout << " --- | --- |";
    }
    std::cout << "\n";
    for (const Traversal& t : Traversals())
    {
      std::cout << "| " << t.Name << " |";
      for (const Row& row : run->Rows)
      {
        const auto it = row.TraversalError.find(t.Name);
        if (it == row.TraversalError.end())
        {
          continue;
        }
        std::cout << " "
                  << Milliseconds(times.Get(
                       TimeName(std::string("traversal_") + t.Name, *run, row.Appearance)))
                  << " | " << Error(it->second) << " |";
      }
      std::cout << "\n";
    }
  }
}
/// A JSON string (the names here are plain text; quotes, backslashes and controls escaped).
std::string Quoted(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x", static_cast<unsigned>(c));
      out += escape;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

/**
 * The points of the tables as JSON: per volume, one point per renderer (ours at the first
 * table's setting, the fixed-point and GPU mappers, and each of our traversals and steps) and
 * row, with the median and best wall time in ms and the RMS against the reference (-1 when
 * errors were not measured). Returns false when the file cannot be written.
 */
bool WriteJson(const std::vector<std::unique_ptr<VolumeRun>>& runs, const TimingReporter& times,
  const Options& options, int threads, const std::string& gl)
{
  std::ostringstream json;
  json.precision(6);
  json << "{\n  \"image\": " << options.Image
       << ",\n  \"projection\": " << Quoted(options.Central ? "central" : "parallel")
       << ",\n  \"threads\": " << threads << ",\n  \"repetitions\": " << options.Repetitions
       << ",\n  \"reference_step\": " << options.ReferenceStep
       << ",\n  \"vtk_step\": " << options.VtkStep << ",\n  \"opengl\": " << Quoted(gl)
       << ",\n  \"volumes\": [";
  const char* separator = "";
  for (const auto& run : runs)
  {
    json << separator << "\n    {\"name\": " << Quoted(run->Data.Name)
         << ", \"description\": " << Quoted(run->Data.Description) << ", \"points\": [";
    separator = ",";
    const char* comma = "";
    auto point = [&](const std::string& renderer, const std::string& traversal, Look look,
                   const std::string& timed, double rms, double rmsVtk = -1.0)
    {
      const Timing t = times.Get(TimeName(timed, *run, look));
      json << comma << "\n      {\"renderer\": " << Quoted(renderer)
           << ", \"traversal\": " << Quoted(traversal)
           << ", \"row\": " << Quoted(bench::LookName(look)) << ", \"ms\": " << t.Median * 1e3
           << ", \"best_ms\": " << t.Best * 1e3 << ", \"rms\": " << (options.Errors ? rms : -1.0)
           << ", \"rms_vtk_reference\": " << (options.Errors ? rmsVtk : -1.0) << "}";
      comma = ",";
    };
    for (const Row& row : run->Rows)
    {
      // (ours against VTK's reference in 8 bits, as the mappers' images are)
      point("ours", "Trilinear 1", row.Appearance, "ours", row.Ours, row.VsVtk[0]);
      point("fixed point", "", row.Appearance, "fixed_point", row.FixedPoint, row.VsVtk[1]);
      point("GPU (llvmpipe)", "", row.Appearance, "gpu", row.Gpu, row.VsVtk[2]);
      for (const Traversal& t : Traversals())
      {
        const auto it = row.TraversalError.find(t.Name);
        if (it != row.TraversalError.end())
        {
          point("ours, traversals", t.Name, row.Appearance, std::string("traversal_") + t.Name,
            it->second);
        }
      }
    }
    json << "\n    ]}";
  }
  json << "\n  ]\n}\n";
  std::FILE* file = std::fopen(options.JsonFile.c_str(), "wb");
  const std::string text = json.str();
  const bool written = file && std::fwrite(text.data(), 1, text.size(), file) == text.size();
  if (file)
  {
    std::fclose(file);
  }
  if (!written)
  {
    std::cerr << "BenchmarkRayCast: cannot write " << options.JsonFile << "\n";
  }
  return written;
}
} // namespace

int main(int argc, char** argv)
{
  Options options;
  std::vector<char*> rest;
  if (!ParseOptions(argc, argv, options, rest))
  {
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cout << "BenchmarkRayCast: no X display (run it under xvfb-run): skipped\n";
    return 77;
  }
  const char* backend = vtkConfocalThreads::UseParallelBackend();
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  // llvmpipe reads LP_NUM_THREADS when the context is made: as many threads as ours by default.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);

  // Interleave the repetitions of all runs at random, so that a change of load on the shared
  // machine hits every renderer alike (a later flag on the command line overrides this).
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  rest.insert(rest.begin() + 1, interleave);
  int restCount = static_cast<int>(rest.size());
  benchmark::Initialize(&restCount, rest.data());

  const std::string loadBefore = Load();
  std::vector<std::unique_ptr<VolumeRun>> runs;
  try
  {
    for (const std::string& spec : options.Volumes)
    {
      auto run = std::make_unique<VolumeRun>();
      run->Data = MakeVolume(spec);
      run->Camera = bench::MakeCamera(run->Data, options.Central);
      runs.push_back(std::move(run));
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "BenchmarkRayCast: " << e.what() << "\n";
    return 2;
  }

  bench::VtkRenderers vtk(options.Image, threads);
  bool ok = true;
  for (const auto& run : runs)
  {
    ok = MeasureErrors(*run, vtk, options) && ok;
  }
  const std::string gl = vtk.GetOpenGLDescription();
  for (const auto& run : runs)
  {
    RegisterTimings(*run, vtk, options);
  }
  TimingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::cout << "\nours: vtkSMPTools backend " << backend << ", " << threads
            << " threads; fixed point: vtkMultiThreader, " << threads
            << " threads; GPU mapper: LP_NUM_THREADS=" << std::getenv("LP_NUM_THREADS") << ", "
            << gl << "\nload average (1, 5, 15 min) before " << loadBefore << ", after " << Load()
            << "; times are medians of " << options.Repetitions << " repetitions\n";
  PrintTables(runs, reporter, options);
  if (!options.JsonFile.empty())
  {
    ok = WriteJson(runs, reporter, options, threads, gl) && ok;
  }
  return ok ? 0 : 1;
}

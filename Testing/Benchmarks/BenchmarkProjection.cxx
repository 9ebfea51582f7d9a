// Benchmark of the stack reader and the axis projections on the phantom presets.
//
// Every timing is printed next to a baseline measured in the same process on the same volume:
// a plain multithreaded read of its bytes (a sum of 64-bit words, which the compiler vectorises
// and which is bound by memory bandwidth). The ratio projection time / read time says how close
// a projection runs to memory speed; the reader is compared with the same baseline and reported
// as MB/s of voxels. Run:
//   build/release/bin/BenchmarkProjection [--presets=paramecium-18,euplotes-2x27] [google-benchmark
//   flags]
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalStackReader.h"
#include "vtkConfocalStackWriter.h"
#include "vtkConfocalThreads.h"
#include "vtkIntensityProjectionFilter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Volume
{
  std::string Preset;
  vtkSmartPointer<vtkImageData> Image;
  std::string TiffPath;
  double Bytes = 0;
};

std::map<std::string, Volume>& Volumes()
{
  static std::map<std::string, Volume> volumes;
  return volumes;
}

// The baseline: every byte of the volume read once, by all threads.
std::uint64_t ReadAllBytes(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const auto* bytes = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  const std::size_t size =
    static_cast<std::size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
  const std::size_t words = size / sizeof(std::uint64_t);
  vtkSMPThreadLocal<std::uint64_t> sums;
  vtkSMPTools::For(0, static_cast<vtkIdType>(words), 1 << 16,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::uint64_t sum = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        std::uint64_t word;
        std::memcpy(&word, bytes + static_cast<std::size_t>(i) * sizeof(word), sizeof(word));
        sum += word;
      }
      sums.Local() += sum;
    });
  std::uint64_t total = 0;
  for (std::uint64_t s : sums)
  {
    total += s;
  }
  return total;
}

void MemoryRead(benchmark::State& state, const Volume* volume)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(ReadAllBytes(volume->Image));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * volume->Bytes));
}

void Project(benchmark::State& state, const Volume* volume, int mode, int axis)
{
  vtkNew<vtkIntensityProjectionFilter> filter;
  filter->SetInputData(volume->Image);
  filter->SetMode(mode);
  filter->SetAxis(axis);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetScalarPointer());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * volume->Bytes));
}

void ReadTiff(benchmark::State& state, const Volume* volume)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(volume->TiffPath.c_str());
  for (auto _ : state)
  {
    reader->Modified();
    reader->Update();
    benchmark::DoNotOptimize(reader->GetOutput()->GetScalarPointer());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * volume->Bytes));
}

// Collects the mean real time of every run for the ratio table printed at the end.
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
    {
      if (run.run_type == Run::RT_Iteration || run.aggregate_name == "mean")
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
} // namespace

int main(int argc, char** argv)
{
  const char* backend = vtkConfocalThreads::UseParallelBackend();
  std::vector<std::string> presets = { "paramecium-18", "euplotes-2x27", "tobacco-100",
    "paramecium-56" };
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--presets=", 10) == 0)
    {
      presets = Split(argv[i] + 10);
    }
    else
    {
      rest.push_back(argv[i]);
    }
  }
  int restCount = static_cast<int>(rest.size());
  benchmark::Initialize(&restCount, rest.data());

  const std::string tempDir = CONFOCAL_BENCHMARK_TEMP_DIR;
  for (const std::string& preset : presets)
  {
    vtkNew<vtkConfocalPhantomSource> phantom;
    phantom->SetPreset(preset.c_str());
    phantom->Update();
    Volume& volume = Volumes()[preset];
    volume.Preset = preset;
    volume.Image = phantom->GetOutput();
    vtkDataArray* scalars = volume.Image->GetPointData()->GetScalars();
    volume.Bytes = static_cast<double>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
    volume.TiffPath = tempDir + "/bench_" + preset + ".tif";
    vtkNew<vtkConfocalStackWriter> writer;
    writer->SetInputData(volume.Image);
    writer->SetFileName(volume.TiffPath.c_str());
    writer->Write();

    const Volume* v = &volume;
    benchmark::RegisterBenchmark(("read_memory/" + preset).c_str(), MemoryRead, v)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
    benchmark::RegisterBenchmark(("read_tiff/" + preset).c_str(), ReadTiff, v)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
    for (int mode = 0; mode <= 3; ++mode)
    {
      for (int axis = 0; axis <= 2; ++axis)
      {
        const std::string name = std::string("project_") +
          vtkIntensityProjectionFilter::GetModeAsString(mode) + "_" + "xyz"[axis] + "/" + preset;
        benchmark::RegisterBenchmark(name.c_str(), Project, v, mode, axis)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      }
    }
  }

  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::cout << "\nvtkSMPTools backend " << backend << ", "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads\n"
            << "time / time of a plain read of the same volume in memory (1.00 = memory speed)\n\n"
            << "| preset | voxels (MB) | memory read | TIFF read | FIP x/y/z | MIP x/y/z | SIP "
               "x/y/z | AIP x/y/z |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  auto& seconds = reporter.Seconds;
  for (const std::string& preset : presets)
  {
    const double base = seconds["read_memory/" + preset];
    if (base <= 0)
    {
      continue;
    }
    std::cout << std::fixed << "| " << preset << " | " << std::setprecision(1)
              << Volumes()[preset].Bytes / 1e6 << " | " << std::setprecision(2) << base * 1e3
              << " ms | " << std::setprecision(1) << seconds["read_tiff/" + preset] / base << " |";
    for (int mode = 0; mode <= 3; ++mode)
    {
      std::cout << " ";
      for (int axis = 0; axis <= 2; ++axis)
      {
        const std::string name = std::string("project_") +
          vtkIntensityProjectionFilter::GetModeAsString(mode) + "_" + "xyz"[axis] + "/" + preset;
        std::cout << (axis ? " / " : "") << std::setprecision(2) << seconds[name] / base;
      }
      std::cout << " |";
    }
    std::cout << "\n";
  }
  for (const auto& entry : Volumes())
  {
    std::remove(entry.second.TiffPath.c_str());
  }
  return 0;
}

// ProfileRayCast: renders one scene of BenchmarkRayCast with our filter alone (no X display, no
// VTK mapper), for instruction counts under callgrind and quick timings. Not a test.
//
//   ProfileRayCast [--volume=cell-256] [--look=composite|shaded|specular|mip]
//     [--traversal=trilinear|bresenham|exact] [--step=1] [--image=512] [--repetitions=1]
//     [--threads=N] [--central] [--data-changed]
//
// The first rendering (block grid, tables) is not counted; then `repetitions` renderings are
// timed (wall clock) and their median printed, with a checksum of the image (to see that two
// builds render the same picture). Under callgrind, use --toggle-collect=*RenderTile* or
// compare whole-run counts with and without the repetitions.
#include "BenchmarkRayCastRenderers.h"
#include "BenchmarkRayCastScenes.h"

#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  std::string volumeName = "cell-256", look = "composite", traversal = "trilinear";
  double step = 1.0;
  int image = 512, repetitions = 1, threads = 0;
  bool central = false, dataChanged = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&a](const char* key) -> const char*
    {
      const std::size_t n = std::strlen(key);
      return a.compare(0, n, key) == 0 ? a.c_str() + n : nullptr;
    };
    if (const char* v = value("--volume="))
    {
      volumeName = v;
    }
    else if (const char* v1 = value("--look="))
    {
      look = v1;
    }
    else if (const char* v2 = value("--traversal="))
    {
      traversal = v2;
    }
    else if (const char* v3 = value("--step="))
    {
      step = std::atof(v3);
    }
    else if (const char* v4 = value("--image="))
    {
      image = std::atoi(v4);
    }
    else if (const char* v5 = value("--repetitions="))
    {
      repetitions = std::max(1, std::atoi(v5));
    }
    else if (const char* v6 = value("--threads="))
    {
      threads = std::atoi(v6);
    }
    else if (a == "--central")
    {
      central = true;
    }
    else if (a == "--data-changed")
    {
      dataChanged = true;
    }
    else
    {
      std::cerr << "ProfileRayCast: unknown argument " << a << "\n";
      return 2;
    }
  }
  const bench::Look looks[] = { bench::Look::Composite, bench::Look::Shaded,
    bench::Look::ShadedSpecular, bench::Look::Maximum };
  const char* lookNames[] = { "composite", "shaded", "specular", "mip" };
  int lookIndex = -1;
  for (int i = 0; i < 4; ++i)
  {
    lookIndex = look == lookNames[i] ? i : lookIndex;
  }
  const char* traversalNames[] = { "bresenham", "exact", "trilinear" };
  int method = -1;
  for (int i = 0; i < 3; ++i)
  {
    method = traversal == traversalNames[i] ? i : method;
  }
  if (lookIndex < 0 || method < 0)
  {
    std::cerr << "ProfileRayCast: unknown look or traversal\n";
    return 2;
  }
  vtkConfocalThreads::UseParallelBackend();
  bench::Volume volume;
  if (volumeName.rfind("cell-", 0) == 0)
  {
    volume = bench::MakeSyntheticCell(std::atoi(volumeName.c_str() + 5));
  }
  else
  {
    const std::size_t colon = volumeName.find(':');
    volume = bench::MakePhantom(volumeName.substr(0, colon),
      colon == std::string::npos ? -1 : std::atoi(volumeName.c_str() + colon + 1));
  }
  auto camera = bench::MakeCamera(volume, central);
  bench::OursRenderer ours;
  auto run = [&]()
  {
    ours.Setup(volume, camera, image, looks[lookIndex], method, step);
    ours.Render(); // block grid, tables
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r)
    {
      if (dataChanged)
      {
        bench::MarkDataModified(volume);
      }
      const auto start = std::chrono::steady_clock::now();
      ours.Render();
      times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    const std::vector<float> picture = ours.Image();
    double sum = 0.0, weighted = 0.0;
    for (std::size_t i = 0; i < picture.size(); ++i)
    {
      sum += static_cast<double>(picture[i]);
      weighted += static_cast<double>(picture[i]) * static_cast<double>(i % 977);
    }
    std::printf("%s %s %s step %g: median %.1f ms (best %.1f) of %d, %d threads; checksum "
                "%.9g %.9g\n",
      volume.Name.c_str(), lookNames[lookIndex], traversalNames[method], step,
      1e3 * times[times.size() / 2], 1e3 * times.front(), repetitions,
      vtkSMPTools::GetEstimatedNumberOfThreads(), sum, weighted);
  };
  if (threads > 0)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads }, run);
  }
  else
  {
    run();
  }
  return 0;
}

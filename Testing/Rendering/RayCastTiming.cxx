// RayCastTiming: wall-clock timings of vtkConfocalRayCastFilter (not a test).
//
//   RayCastTiming [size=256] [image=512] [repeats=5] [only=<mode name part>]
//
// Renders a synthetic cell (a membrane shell, a nucleus, vesicles, noise; uint8, size^3) into an
// image x image picture with the default microscope view (central, 30 degrees), for each mode
// and traversal, and prints the median (and the best) wall time of `repeats` runs with the
// default number of threads and the median with one thread. On a shared machine the best of
// several runs is the better estimate of the uncontended time. The block grid is built once
// (first run, reported separately), as in an interactive session.
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "confocalSyntheticCell.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double Seconds(vtkConfocalRayCastFilter* filter)
{
  filter->Modified();
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}

int main(int argc, char* argv[])
{
  const int size = argc > 1 ? std::atoi(argv[1]) : 256;
  const int pixels = argc > 2 ? std::atoi(argv[2]) : 512;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  const std::string only = argc > 4 ? argv[4] : "";
  vtkConfocalThreads::UseParallelBackend(); // the ParaView SDK's VTK defaults to one thread
  auto t0 = std::chrono::steady_clock::now();
  auto volume = confocal::testing::SyntheticCell(size);
  std::printf("volume %d^3 uint8 (%.1f s to make), image %d x %d, %d threads (%s)\n", size,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), pixels, pixels,
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());

  vtkNew<vtkPiecewiseFunction> opacity; // a ramp above the noise, per µm
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(1.0, 0.3);
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetInputData(volume);
  filter->SetOutputSize(pixels, pixels);
  filter->SetValueRange(0.0, 255.0);
  filter->SetOpacityTransferFunction(0, opacity);
  filter->SetThreshold(0.1);
  filter->SetTransparency(0.85);
  filter->ResetCamera(volume);
  filter->SetPosition(filter->GetPosition()[0] + 0.4 * size, filter->GetPosition()[1] + 0.3 * size,
    filter->GetPosition()[2]); // oblique, as a user would turn it
  filter->SetViewUp(0.0, 1.0, 0.0);
  t0 = std::chrono::steady_clock::now();
  filter->Update();
  std::printf("first run (block grid built): %.3f s\n\n",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  struct Case
  {
    const char* Name;
    int Mode, Opacity;
    bool Shade;
  };
  const Case cases[] = { { "MIP", vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, 0, false },
    { "AIP", vtkConfocalRayCastFilter::AVERAGE_INTENSITY, 0, false },
    { "FIP", vtkConfocalRayCastFilter::FIRST_INTENSITY, 0, false },
    { "FtB transparency t=0.85", vtkConfocalRayCastFilter::FRONT_TO_BACK, 0, false },
    { "BtF transparency t=0.85", vtkConfocalRayCastFilter::BACK_TO_FRONT, 0, false },
    { "FtB transfer function", vtkConfocalRayCastFilter::FRONT_TO_BACK, 1, false },
    { "FtB transfer fn + Phong", vtkConfocalRayCastFilter::FRONT_TO_BACK, 1, true },
    { "FtB transparency + Phong", vtkConfocalRayCastFilter::FRONT_TO_BACK, 0, true } };
  const char* traversals[] = { "Bresenham", "Exact", "Trilinear" };
  std::printf("%-26s %-10s %10s %10s %10s %8s\n", "mode", "traversal", "N threads", "(best)",
    "1 thread", "speed-up");
  for (const Case& c : cases)
  {
    if (!only.empty() && std::string(c.Name).find(only) == std::string::npos)
    {
      continue;
    }
    for (int traversal = 0; traversal < 3; ++traversal)
    {
      filter->SetMode(c.Mode);
      filter->SetOpacityModel(c.Opacity);
      filter->SetShade(c.Shade);
      filter->SetTraversal(traversal);
      std::vector<double> many, one;
      for (int r = 0; r < repeats; ++r)
      {
        many.push_back(Seconds(filter));
      }
      vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 },
        [&]()
        {
          for (int r = 0; r < std::max(1, repeats / 2); ++r)
          {
            one.push_back(Seconds(filter));
          }
        });
      std::printf("%-26s %-10s %9.3fs %9.3fs %9.3fs %7.2fx\n", c.Name, traversals[traversal],
        Median(many), *std::min_element(many.begin(), many.end()), Median(one),
        Median(one) / Median(many));
    }
  }
  if (!only.empty())
  {
    return 0;
  }
  // What skipping and termination buy (default threads, trilinear).
  std::printf("\nwithout empty-space skipping / early termination (Trilinear):\n");
  for (const Case& c : { cases[0], cases[5], cases[6] })
  {
    filter->SetMode(c.Mode);
    filter->SetOpacityModel(c.Opacity);
    filter->SetShade(c.Shade);
    filter->SetTraversalToTrilinear();
    double times[4];
    int k = 0;
    for (const bool skip : { true, false })
    {
      for (const bool stop : { true, false })
      {
        filter->SetEmptySpaceSkipping(skip);
        filter->SetEarlyRayTermination(stop);
        std::vector<double> t;
        for (int r = 0; r < std::max(1, repeats / 2); ++r)
        {
          t.push_back(Seconds(filter));
        }
        times[k++] = Median(t);
      }
    }
    std::printf("%-26s both %.3fs, no termination %.3fs, no skipping %.3fs, neither %.3fs\n",
      c.Name, times[0], times[1], times[2], times[3]);
  }
  filter->EmptySpaceSkippingOn();
  filter->EarlyRayTerminationOn();
  return 0;
}

// Determinism and concurrency of the renderers (docs/hardening.md): every mode, traversal and
// filter of vtkConfocalRayCastFilter and every projection of vtkIntensityProjectionFilter give
// the same bits with 1, 2 and 8 threads and across repeated runs; two filters rendering at the
// same time in one process do not interfere; AbortExecute set by another thread stops a long
// rendering quickly and leaves no output.
#include "RayCastTestUtilities.h"

#include "vtkCamera.h"
#include "vtkIntensityProjectionFilter.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace raycasttest;

namespace
{
const double Zero[3] = { 0.0, 0.0, 0.0 };

/// Two noisy blobs in two channels, anisotropic spacing: every code path has work to do.
vtkSmartPointer<vtkImageData> NoisyCell(int side = 40)
{
  const int dims[3] = { side, side - 4, side / 2 };
  const double spacing[3] = { 0.5, 0.5, 1.5 };
  return MakeVolume<unsigned short>(dims, spacing, Zero, 2,
    [side](int i, int j, int k, int c)
    {
      const double s = side / 40.0;
      const double x = i / s - 16.0 - 6.0 * c, y = j / s - 15.0, z = (k / s - 10.0) * 3.0;
      const double blob = std::max(0.0, 1.0 - (x * x + y * y + z * z) / 150.0);
      const unsigned hash =
        (static_cast<unsigned>(i) * 73856093u ^ static_cast<unsigned>(j) * 19349663u ^
          static_cast<unsigned>(k) * 83492791u) +
        static_cast<unsigned>(c) * 2654435761u;
      return 3000.0 * blob + (hash >> 20) % 400;
    });
}

struct Scene
{
  int Mode, Traversal;
  bool Shade;
  int Hanning; // 0: off, 1: fast, 2: exact
  bool Central;
};

void Configure(vtkConfocalRayCastFilter* filter, const Scene& s, int size)
{
  filter->SetOutputSize(size, size);
  filter->SetFocalPoint(10.0, 9.0, 15.0);
  filter->SetPosition(10.0 + 60.0, 9.0 - 40.0, 15.0 + 90.0);
  filter->SetViewUp(0.0, 0.0, 1.0);
  filter->SetViewAngle(30.0);
  filter->SetParallelProjection(!s.Central);
  filter->SetParallelScale(18.0);
  filter->SetMode(s.Mode);
  filter->SetTraversal(s.Traversal);
  filter->SetSampleDistance(0.7);
  filter->SetShade(s.Shade);
  filter->SetThreshold(0.15);
  filter->SetTransparency(0.8);
  filter->SetNeighbourhoodSize(s.Hanning ? 1 : 0);
  filter->SetActivityRadius(1.5);
  filter->SetFilterMethod(s.Hanning == 2 ? vtkConfocalRayCastFilter::EXACT_FILTER
                                         : vtkConfocalRayCastFilter::FAST_FILTER);
  filter->ComputeDepthOn();
}

std::vector<Scene> Scenes()
{
  std::vector<Scene> scenes;
  for (int mode = 0; mode <= 5; ++mode)
  {
    for (int traversal = 0; traversal <= 2; ++traversal)
    {
      scenes.push_back({ mode, traversal, mode >= 4, 0, (mode + traversal) % 2 == 0 });
    }
  }
  // The Hanning filter, fast (its bricks are computed by whichever thread reaches them first)
  // and exact, both projections.
  scenes.push_back({ vtkConfocalRayCastFilter::FRONT_TO_BACK, 0, true, 1, false });
  scenes.push_back({ vtkConfocalRayCastFilter::FRONT_TO_BACK, 2, true, 1, true });
  scenes.push_back({ vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, 1, false, 1, true });
  scenes.push_back({ vtkConfocalRayCastFilter::BACK_TO_FRONT, 0, false, 2, true });
  return scenes;
}

std::string Name(const Scene& s)
{
  return "mode " + std::to_string(s.Mode) + ", traversal " + std::to_string(s.Traversal) +
    (s.Shade ? ", shaded" : "") +
    (s.Hanning ? (s.Hanning == 1 ? ", Hanning fast" : ", Hanning exact") : "") +
    (s.Central ? ", central" : ", parallel");
}

Image RenderWith(int threads, vtkConfocalRayCastFilter* filter, vtkImageData* volume)
{
  Image image;
  vtkSMPTools::LocalScope(
    vtkSMPTools::Config{ threads }, [&]() { image = Render(filter, volume); });
  return image;
}
} // namespace

// Every scene: 1, 2 and 8 threads, and the 8-thread rendering repeated with a fresh filter
// (no cache), give the same bits.
TEST(RenderingDeterminism, EveryModeTraversalAndFilterForAnyThreadCount)
{
  auto volume = NoisyCell();
  for (const Scene& s : Scenes())
  {
    SCOPED_TRACE(Name(s));
    vtkNew<vtkConfocalRayCastFilter> filter;
    Configure(filter, s, 72); // 5 x 5 tiles of 16: work for 8 threads
    const Image one = RenderWith(1, filter, volume);
    ASSERT_TRUE(one.Ok);
    const Image two = RenderWith(2, filter, volume);
    const Image eight = RenderWith(8, filter, volume);
    vtkNew<vtkConfocalRayCastFilter> fresh;
    Configure(fresh, s, 72);
    const Image again = RenderWith(8, fresh, volume);
    EXPECT_TRUE(one == two);
    EXPECT_TRUE(one == eight);
    EXPECT_TRUE(one == again);
    double largest = 0.0;
    for (const float v : one.Intensity)
    {
      largest = std::max(largest, static_cast<double>(v));
    }
    EXPECT_GT(largest, 0.05); // the scene shows something
  }
}

TEST(RenderingDeterminism, ProjectionsForAnyThreadCount)
{
  auto volume = NoisyCell(48);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int mode = 0; mode < 4; ++mode)
    {
      SCOPED_TRACE("axis " + std::to_string(axis) + ", mode " + std::to_string(mode));
      std::vector<double> images[3];
      const int threads[3] = { 1, 2, 8 };
      for (int n = 0; n < 3; ++n)
      {
        vtkNew<vtkIntensityProjectionFilter> projection;
        projection->SetInputData(volume);
        projection->SetAxis(axis);
        projection->SetMode(mode);
        projection->SetThreshold(1500.0);
        vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads[n] }, [&]() { projection->Update(); });
        vtkDataArray* out = projection->GetOutput()->GetPointData()->GetScalars();
        for (vtkIdType v = 0; out && v < out->GetNumberOfValues(); ++v)
        {
          images[n].push_back(out->GetComponent(
            v / out->GetNumberOfComponents(), static_cast<int>(v % out->GetNumberOfComponents())));
        }
        ASSERT_FALSE(images[n].empty());
      }
      EXPECT_EQ(images[0], images[1]);
      EXPECT_EQ(images[0], images[2]);
    }
  }
}

// Two filters rendering different scenes at the same time, each with the thread pool, give
// exactly what each gives alone.
TEST(RenderingDeterminism, TwoFiltersInParallelDoNotInterfere)
{
  auto volume = NoisyCell();
  const Scene a = { vtkConfocalRayCastFilter::FRONT_TO_BACK, 2, true, 1, true };
  const Scene b = { vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, 0, false, 0, false };
  vtkNew<vtkConfocalRayCastFilter> first, second;
  Configure(first, a, 48);
  Configure(second, b, 48);
  const Image aloneA = Render(first, volume);
  const Image aloneB = Render(second, volume);
  ASSERT_TRUE(aloneA.Ok && aloneB.Ok);
  for (int round = 0; round < 3; ++round)
  {
    Image togetherA, togetherB;
    first->ReleaseFilteredVolume(); // the fast path recomputes its bricks meanwhile
    std::thread other([&]() { togetherB = Render(second, volume); });
    togetherA = Render(first, volume);
    other.join();
    EXPECT_TRUE(togetherA == aloneA);
    EXPECT_TRUE(togetherB == aloneB);
  }
}

// AbortExecute set by another thread (a GUI, confocal-render's signal watcher) while a slow
// rendering runs: Update returns soon after, reports failure and leaves no image. The bound
// asserted is generous (the machine is shared); the latency is printed and is in
// docs/hardening.md.
TEST(RenderingDeterminism, AbortStopsQuickly)
{
  auto volume = NoisyCell(96);
  vtkNew<vtkConfocalRayCastFilter> filter;
  const Scene slow = { vtkConfocalRayCastFilter::FRONT_TO_BACK, 2, true, 2, true };
  Configure(filter, slow, 256);
  filter->SetNeighbourhoodSize(3); // the exact path at n = 3: seconds for this image
  filter->SetActivityRadius(3.0);
  filter->SetInputData(volume);
  std::atomic<bool> done{ false };
  std::atomic<int> result{ -1 };
  std::thread render(
    [&]()
    {
      result = filter->GetExecutive()->Update();
      done = true;
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_FALSE(done.load()) << "the rendering was too fast to be aborted: make it slower";
  const auto start = std::chrono::steady_clock::now();
  while (!done.load()) // (the pipeline clears the flag when an algorithm starts executing)
  {
    filter->SetAbortExecute(1);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  const double latency =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  render.join();
  std::printf(
    "abort latency: %.1f ms (exact Hanning n = 3, shaded, trilinear, 256 x 256)\n", latency);
  ::testing::Test::RecordProperty("AbortLatencyMs", std::to_string(latency));
  EXPECT_EQ(result.load(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_LT(latency, 1000.0);
}

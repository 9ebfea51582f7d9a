// Tests of vtkConfocalRayCastFilter's invariants and hard cases: back-to-front equals
// front-to-back, skipping and early termination change nothing, threads change nothing,
// central projection tends to parallel projection, axis permutations, hard cameras
// (axis-parallel, corners, faces, inside, behind, 1-slice, 1-voxel, 1:50 spacing, 10^4 samples),
// bad parameters, progress and abort, pipeline modification times.
#include "RayCastTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

using namespace raycasttest;

namespace
{
const double Zero[3] = { 0.0, 0.0, 0.0 };

/// A small "cell": three blobs of different brightness in a dark, slightly noisy volume, with
/// large empty regions (for skipping) and anisotropic spacing.
vtkSmartPointer<vtkImageData> Cell(int nc = 1)
{
  const int dims[3] = { 40, 36, 20 };
  const double spacing[3] = { 1.0, 1.0, 3.0 };
  return MakeVolume<unsigned char>(dims, spacing, Zero, nc,
    [](int i, int j, int k, int c)
    {
      auto blob = [&](double x, double y, double z, double r, double peak)
      {
        const double d2 =
          ((i - x) * (i - x) + (j - y) * (j - y) + 9.0 * (k - z) * (k - z)) / (r * r);
        return d2 < 1.0 ? peak * (1.0 - d2) : 0.0;
      };
      const double noise = ((i * 73 + j * 37 + k * 11 + c * 5) % 13) * (k > 12 ? 1.0 : 0.0);
      const double v =
        blob(12, 12, 8, 8, 250) + blob(26, 22, 10, 7, 160 + 40 * c) + blob(30, 8, 14, 4, 220);
      return std::min(255.0, v + noise);
    });
}

void Oblique(vtkConfocalRayCastFilter* filter, double dx, double dy, double dz, int size = 24)
{
  const double c[3] = { 19.5, 17.5, 28.5 };
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  filter->SetOutputSize(size, size);
  filter->SetFocalPoint(c[0], c[1], c[2]);
  filter->SetPosition(c[0] + 120 * dx / n, c[1] + 120 * dy / n, c[2] + 120 * dz / n);
  filter->SetViewUp(0.0, 1.0, 0.0);
  filter->SetViewAngle(35.0);
}

struct Config
{
  int Mode, Traversal, Opacity;
  bool Shade;
};

const Config Configs[] = {
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 0, 0, false },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 1, 0, true },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 2, 0, true },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 0, 1, true },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 1, 1, false },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 2, 1, true },
};

void Apply(vtkConfocalRayCastFilter* filter, const Config& c)
{
  filter->SetMode(c.Mode);
  filter->SetTraversal(c.Traversal);
  filter->SetOpacityModel(c.Opacity);
  filter->SetShade(c.Shade);
}

vtkSmartPointer<vtkPiecewiseFunction> Ramp()
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(0.2, 0.0);
  f->AddPoint(1.0, 0.6);
  return f;
}
} // namespace

// Eq. 5 and eq. 6 in one convention give the same picture to rounding.
TEST(ConfocalRayCastRobustness, BackToFrontEqualsFrontToBack)
{
  for (const int nc : { 1, 2 })
  {
    auto volume = Cell(nc);
    vtkNew<vtkConfocalRayCastFilter> filter;
    Oblique(filter, 0.4, -0.3, 1.0);
    filter->SetThreshold(0.1);
    filter->SetTransparency(0.8);
    filter->SetBackgroundIntensity(0.2);
    filter->SetSampleDistance(0.6);
    filter->SetOpacityTransferFunction(0, Ramp());
    filter->SetOpacityTransferFunction(1, Ramp());
    vtkNew<vtkColorTransferFunction> colour;
    colour->AddRGBPoint(0.0, 0.0, 0.2, 1.0);
    colour->AddRGBPoint(1.0, 1.0, 0.8, 0.0);
    filter->SetColorTransferFunction(1, colour);
    filter->AddPositionalLight(80.0, -20.0, 120.0, 0.7);
    filter->AddDirectionalLight(0.0, 0.0, 1.0, 0.4);
    filter->ComputeDepthOn();
    filter->EarlyRayTerminationOff();
    for (const Config& c : Configs)
    {
      Apply(filter, c);
      const Image btf = Render(filter, volume);
      filter->SetModeToFrontToBack();
      const Image ftb = Render(filter, volume);
      ASSERT_TRUE(btf.Ok && ftb.Ok);
      EXPECT_LT(MaxAbsDifference(btf.Intensity, ftb.Intensity), 2e-6);
      EXPECT_LT(MaxAbsDifference(btf.Rgba, ftb.Rgba), 2e-6);
      EXPECT_EQ(btf.Depth, ftb.Depth);
      double largest = 0.0;
      for (float v : ftb.Intensity)
      {
        largest = std::max(largest, static_cast<double>(v));
      }
      EXPECT_GT(largest, 0.2); // something was rendered
    }
  }
}

// A small object in a large empty volume: most rays meet no block that could change them and
// skip the walk at once, the others jump past cubes and regions of empty blocks; none of it
// changes a bit, in every mode and traversal, parallel and central, from outside and from inside
// the volume, for one and two channels (a dark second channel: its own boxes).
TEST(ConfocalRayCastRobustness, SkippingRaysThatMeetNothingChangesNothing)
{
  const int dims[3] = { 72, 64, 40 };
  const double spacing[3] = { 1.0, 1.0, 2.0 };
  for (const int nc : { 1, 2 })
  {
    // A blob near a corner and, for MIP and SIP (which see any value above 0), faint values in a
    // slab at low x only.
    auto volume = MakeVolume<unsigned char>(dims, spacing, Zero, nc,
      [](int i, int j, int k, int c)
      {
        if (c == 1)
        {
          return i > 60 && j > 50 ? 90.0 : 0.0;
        }
        const double d2 =
          ((i - 50) * (i - 50) + (j - 44) * (j - 44) + 4.0 * (k - 28) * (k - 28)) / 36.0;
        const double faint = i < 10 ? static_cast<double>((i * 7 + j * 3 + k) % 20) : 0.0;
        return d2 < 1.0 ? 250.0 * (1.0 - d2) : faint;
      });
    vtkNew<vtkConfocalRayCastFilter> filter;
    filter->SetThreshold(0.2);
    filter->SetTransparency(0.6);
    filter->SetBackgroundIntensity(0.3);
    filter->ComputeDepthOn();
    filter->EarlyRayTerminationOff();
    int cameras = 0, nonEmpty = 0;
    for (const int camera : { 0, 1, 2 })
    {
      const double c[3] = { 35.5, 31.5, 39.0 };
      filter->SetOutputSize(40, 36);
      filter->SetViewUp(0.0, 1.0, 0.0);
      filter->SetViewAngle(40.0);
      filter->SetFocalPoint(c[0] + 10.0, c[1] + 8.0, c[2] + 6.0);
      filter->SetParallelProjection(camera == 1);
      filter->SetParallelScale(45.0);
      if (camera == 2)
      {
        filter->SetPosition(c[0] - 15.0, c[1] - 10.0, c[2]); // inside, looking at the blob
      }
      else
      {
        filter->SetPosition(c[0] - 60.0, c[1] - 40.0, c[2] + 150.0);
      }
      ++cameras;
      for (int mode = 0; mode <= 5; ++mode)
      {
        for (int traversal = 0; traversal < 3; ++traversal)
        {
          filter->SetMode(mode);
          filter->SetTraversal(traversal);
          filter->SetShade(mode >= 4);
          filter->EmptySpaceSkippingOn();
          const Image skipped = Render(filter, volume);
          filter->EmptySpaceSkippingOff();
          const Image walked = Render(filter, volume);
          ASSERT_TRUE(skipped.Ok && walked.Ok);
          std::ostringstream what;
          what << nc << " channels, camera " << camera << ", mode " << mode << ", traversal "
               << traversal;
          EXPECT_EQ(skipped.Intensity, walked.Intensity) << what.str();
          EXPECT_EQ(skipped.Rgba, walked.Rgba) << what.str();
          EXPECT_EQ(skipped.Depth, walked.Depth) << what.str();
          nonEmpty += *std::max_element(walked.Intensity.begin(), walked.Intensity.end()) > 0.35f;
        }
      }
    }
    EXPECT_EQ(cameras, 3);
    EXPECT_GT(nonEmpty, 2 * 18); // the blob is in the pictures
  }
}

// Skipping empty blocks changes nothing, bit for bit, for every traversal and scalar type;
// early termination changes nothing beyond its tolerance.
TEST(ConfocalRayCastRobustness, SkippingAndTerminationChangeNothing)
{
  vtkNew<vtkConfocalRayCastFilter> filter;
  Oblique(filter, -0.5, 0.2, 1.0);
  filter->SetThreshold(0.25);
  filter->SetTransparency(0.7);
  filter->SetBackgroundIntensity(0.3);
  filter->SetOpacityTransferFunction(0, Ramp());
  filter->ComputeDepthOn();
  // The cell in uint8, and in float with an offset and a range that does not start at 0 (so
  // that trilinear rounding near the block ranges matters).
  auto bytes = Cell(2);
  vtkNew<vtkImageData> floats;
  floats->CopyStructure(bytes);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfComponents(2);
  values->SetNumberOfTuples(bytes->GetNumberOfPoints());
  for (vtkIdType i = 0; i < 2 * bytes->GetNumberOfPoints(); ++i)
  {
    values->SetValue(i,
      0.37f * static_cast<float>(bytes->GetPointData()->GetScalars()->GetComponent(i / 2, i % 2)) +
        1000.1f);
  }
  floats->GetPointData()->SetScalars(values);
  for (vtkImageData* volume : { static_cast<vtkImageData*>(bytes), floats.Get() })
  {
    filter->SetValueRange(
      volume == bytes ? 0.0 : 1000.1 + 0.37 * 9.0, volume == bytes ? 0.0 : 1000.1 + 0.37 * 250.0);
    for (int mode = 0; mode <= 5; ++mode)
    {
      for (int traversal = 0; traversal < 3; ++traversal)
      {
        for (const int opacity : { 0, 1 })
        {
          if (opacity == 1 && mode < 4)
          {
            continue;
          }
          filter->SetMode(mode);
          filter->SetTraversal(traversal);
          filter->SetOpacityModel(opacity);
          filter->SetShade(mode >= 4 && traversal != 1);
          filter->EmptySpaceSkippingOn();
          filter->EarlyRayTerminationOn();
          filter->SetTerminationTolerance(1e-4);
          const Image fast = Render(filter, volume);
          filter->EmptySpaceSkippingOff();
          const Image noSkip = Render(filter, volume);
          filter->EarlyRayTerminationOff();
          const Image slow = Render(filter, volume);
          ASSERT_TRUE(fast.Ok && noSkip.Ok && slow.Ok);
          std::ostringstream what;
          what << "mode " << mode << " traversal " << traversal << " opacity " << opacity;
          what << (volume == bytes ? " uint8" : " float");
          // Skipping alone: identical.
          filter->EmptySpaceSkippingOn();
          const Image skipOnly = Render(filter, volume);
          EXPECT_EQ(skipOnly.Intensity, slow.Intensity) << what.str();
          EXPECT_EQ(skipOnly.Rgba, slow.Rgba) << what.str();
          EXPECT_EQ(skipOnly.Depth, slow.Depth) << what.str();
          // Termination: within the tolerance (exact for FIP and MIP, which stop only when
          // nothing can change).
          const double bound = mode >= 4 ? 1e-4 + 1e-6 : 0.0;
          EXPECT_LE(MaxAbsDifference(fast.Intensity, slow.Intensity), bound) << what.str();
          EXPECT_LE(
            MaxAbsDifference(noSkip.Intensity, slow.Intensity), mode >= 4 ? 1e-4 + 1e-6 : 0.0)
            << what.str();
          EXPECT_EQ(fast.Depth, slow.Depth) << what.str();
        }
      }
    }
  }
  filter->SetValueRange(0.0, 0.0);
  auto volume = bytes;
  // A tighter tolerance: differences at rounding level.
  filter->SetModeToFrontToBack();
  filter->SetTraversalToBresenham();
  filter->SetOpacityModelToTransparency();
  filter->EarlyRayTerminationOn();
  filter->SetTerminationTolerance(1e-7);
  const Image tight = Render(filter, volume);
  filter->EarlyRayTerminationOff();
  const Image full = Render(filter, volume);
  EXPECT_LT(MaxAbsDifference(tight.Intensity, full.Intensity), 2e-7);
}

// Every pixel depends only on its ray: 1, 2 and 8 threads give the same bits.
TEST(ConfocalRayCastRobustness, ThreadsDoNotChangeTheImage)
{
  auto volume = Cell(2);
  vtkNew<vtkConfocalRayCastFilter> filter;
  Oblique(filter, 0.3, 0.3, 1.0, 70); // several bands of tiles, a partial last tile
  filter->SetOpacityTransferFunction(0, Ramp());
  filter->SetThreshold(0.1);
  filter->ComputeDepthOn();
  const Config configs[] = { { 1, 0, 0, false }, { 4, 1, 0, true }, { 5, 2, 1, true },
    { 0, 2, 0, false } };
  for (const Config& c : configs)
  {
    Apply(filter, c);
    Image images[3];
    const int threads[3] = { 1, 2, 8 };
    for (int n = 0; n < 3; ++n)
    {
      vtkSMPTools::LocalScope(
        vtkSMPTools::Config{ threads[n] }, [&]() { images[n] = Render(filter, volume); });
      ASSERT_TRUE(images[n].Ok);
    }
    EXPECT_TRUE(images[0] == images[1]);
    EXPECT_TRUE(images[0] == images[2]);
  }
}

// As the view angle tends to 0 with the eye moved back to keep the framing, the central
// projection tends to the parallel one.
TEST(ConfocalRayCastRobustness, CentralTendsToParallel)
{
  auto volume = Cell();
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetTraversalToTrilinear();
  filter->SetOutputSize(32, 32);
  filter->SetModeToMaximumIntensity();
  const double c[3] = { 19.5, 17.5, 28.5 }, scale = 24.0;
  const double d[3] = { 0.2, -0.3, 1.0 };
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  filter->SetFocalPoint(c[0], c[1], c[2]);
  filter->SetViewUp(0.0, 1.0, 0.0);
  filter->ParallelProjectionOn();
  filter->SetParallelScale(scale);
  filter->SetPosition(c[0] + 100 * d[0] / n, c[1] + 100 * d[1] / n, c[2] + 100 * d[2] / n);
  const Image parallel = Render(filter, volume);
  filter->ParallelProjectionOff();
  double previous = HUGE_VAL;
  std::ostringstream report;
  for (const double angle : { 30.0, 5.0, 1.0, 0.1 })
  {
    const double distance = scale / std::tan(angle * 3.14159265358979323846 / 360.0);
    filter->SetViewAngle(angle);
    filter->SetPosition(
      c[0] + distance * d[0] / n, c[1] + distance * d[1] / n, c[2] + distance * d[2] / n);
    const Image central = Render(filter, volume);
    double sum = 0.0;
    for (std::size_t k = 0; k < central.Intensity.size(); ++k)
    {
      sum += std::abs(
        static_cast<double>(central.Intensity[k]) - static_cast<double>(parallel.Intensity[k]));
    }
    const double mean = sum / static_cast<double>(central.Intensity.size());
    report << angle << " degrees: mean difference " << mean << "\n";
    EXPECT_LT(mean, previous) << report.str();
    previous = mean;
  }
  EXPECT_LT(previous, 2e-3) << report.str();
}

// Relabelling the axes (a cyclic permutation, a rotation of the world) with the spacing and the
// camera permuted alike gives the same picture.
TEST(ConfocalRayCastRobustness, AxisPermutationInvariance)
{
  const int dims[3] = { 14, 11, 9 };
  const double spacing[3] = { 0.6, 1.1, 2.3 }, origin[3] = { 1.0, -2.0, 4.0 };
  auto f = [](int i, int j, int k)
  { return ((i * 31 + j * 17 + k * 7) % 23) * 10.0 + (i > 6 ? 20 : 0); };
  auto volume = MakeVolume<unsigned char>(
    dims, spacing, origin, 1, [&](int i, int j, int k, int) { return f(i, j, k); });
  // world' = (y, z, x): voxel (i, j, k) becomes (j, k, i).
  const int pdims[3] = { dims[1], dims[2], dims[0] };
  const double pspacing[3] = { spacing[1], spacing[2], spacing[0] },
               porigin[3] = { origin[1], origin[2], origin[0] };
  auto permuted = MakeVolume<unsigned char>(
    pdims, pspacing, porigin, 1, [&](int a, int b, int c, int) { return f(c, a, b); });
  const double position[3] = { 30.0, 20.0, 45.0 }, focal[3] = { 4.5, 3.0, 12.0 },
               up[3] = { 0.1, 1.0, 0.2 };
  vtkNew<vtkConfocalRayCastFilter> a, b;
  for (vtkConfocalRayCastFilter* filter : { a.Get(), b.Get() })
  {
    filter->SetOutputSize(20, 16);
    filter->SetViewAngle(40.0);
    filter->SetThreshold(0.2);
    filter->ComputeDepthOn();
  }
  a->SetPosition(position[0], position[1], position[2]);
  a->SetFocalPoint(focal[0], focal[1], focal[2]);
  a->SetViewUp(up[0], up[1], up[2]);
  b->SetPosition(position[1], position[2], position[0]);
  b->SetFocalPoint(focal[1], focal[2], focal[0]);
  b->SetViewUp(up[1], up[2], up[0]);
  for (int mode : { 1, 3, 5 })
  {
    for (int traversal = 0; traversal < 3; ++traversal)
    {
      for (vtkConfocalRayCastFilter* filter : { a.Get(), b.Get() })
      {
        filter->SetMode(mode);
        filter->SetTraversal(traversal);
        filter->SetShade(mode == 5);
      }
      const Image x = Render(a, volume);
      const Image y = Render(b, permuted);
      ASSERT_TRUE(x.Ok && y.Ok);
      EXPECT_LT(MaxAbsDifference(x.Intensity, y.Intensity), 2e-5) << mode << " " << traversal;
      EXPECT_LT(MaxAbsDifference(x.Depth, y.Depth), 1e-4) << mode << " " << traversal;
    }
  }
}

// A direction matrix rotates the volume in the world: rendering it from the rotated camera
// gives the unrotated picture (normals included).
TEST(ConfocalRayCastRobustness, DirectionMatrixIsRespected)
{
  const int dims[3] = { 12, 9, 7 };
  const double spacing[3] = { 0.8, 1.3, 2.0 }, origin[3] = { 2.0, -1.0, 3.0 };
  auto f = [](int i, int j, int k, int)
  { return ((i * 13 + j * 7 + k * 5) % 11) * 20.0 + 2.0 * i; };
  auto plain = MakeVolume<unsigned char>(dims, spacing, origin, 1, f);
  auto rotated = MakeVolume<unsigned char>(dims, spacing, origin, 1, f);
  // 90 degrees about z through the origin point: (x, y, z) -> (-y, x, z) relative to it.
  rotated->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  auto rotate = [&](const double p[3], double q[3], bool vector)
  {
    const double x = p[0] - (vector ? 0.0 : origin[0]), y = p[1] - (vector ? 0.0 : origin[1]);
    q[0] = -y + (vector ? 0.0 : origin[0]);
    q[1] = x + (vector ? 0.0 : origin[1]);
    q[2] = p[2];
  };
  const double position[3] = { 30.0, 25.0, 40.0 }, focal[3] = { 6.0, 4.0, 9.0 },
               up[3] = { 0.0, 1.0, 0.3 };
  double rp[3], rf[3], ru[3];
  rotate(position, rp, false);
  rotate(focal, rf, false);
  rotate(up, ru, true);
  vtkNew<vtkConfocalRayCastFilter> a, b;
  for (vtkConfocalRayCastFilter* filter : { a.Get(), b.Get() })
  {
    filter->SetOutputSize(18, 14);
    filter->SetThreshold(0.2);
    filter->ComputeDepthOn();
  }
  a->SetPosition(position[0], position[1], position[2]);
  a->SetFocalPoint(focal[0], focal[1], focal[2]);
  a->SetViewUp(up[0], up[1], up[2]);
  b->SetPosition(rp);
  b->SetFocalPoint(rf);
  b->SetViewUp(ru);
  for (int mode : { 1, 5 })
  {
    for (int traversal = 0; traversal < 3; ++traversal)
    {
      for (vtkConfocalRayCastFilter* filter : { a.Get(), b.Get() })
      {
        filter->SetMode(mode);
        filter->SetTraversal(traversal);
        filter->SetShade(mode == 5);
        filter->RemoveAllLights(); // the headlight turns with the camera
      }
      const Image x = Render(a, plain);
      const Image y = Render(b, rotated);
      ASSERT_TRUE(x.Ok && y.Ok);
      EXPECT_LT(MaxAbsDifference(x.Intensity, y.Intensity), 2e-5) << mode << " " << traversal;
      EXPECT_LT(MaxAbsDifference(x.Depth, y.Depth), 1e-4) << mode << " " << traversal;
      EXPECT_GT(*std::max_element(x.Intensity.begin(), x.Intensity.end()), 0.5f); // not empty
    }
  }
  // Without the rotated camera the picture differs: the matrix is not ignored.
  EXPECT_GT(MaxAbsDifference(Render(a, plain).Intensity, Render(a, rotated).Intensity), 0.1);
}

// An extent that does not start at 0: the same points in the world give the same picture.
TEST(ConfocalRayCastRobustness, ExtentOffsetIsRespected)
{
  const int dims[3] = { 8, 8, 4 };
  const double spacing[3] = { 1.0, 0.5, 2.0 }, origin[3] = { 3.0, -2.0, 1.0 };
  auto f = [](int i, int j, int k, int) { return ((i * 5 + j * 3 + k * 7) % 9) * 25.0; };
  auto zero = MakeVolume<unsigned char>(dims, spacing, origin, 1, f);
  auto shifted = MakeVolume<unsigned char>(dims, spacing, origin, 1, f);
  shifted->SetExtent(2, 9, -3, 4, 5, 8);
  // Point (2, -3, 5) of the shifted image is where point (0, 0, 0) of the other one is.
  shifted->SetOrigin(
    origin[0] - 2 * spacing[0], origin[1] + 3 * spacing[1], origin[2] - 5 * spacing[2]);
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetOutputSize(16, 16);
  filter->SetPosition(20.0, 12.0, 30.0);
  filter->SetFocalPoint(6.5, -0.25, 4.0);
  for (int mode : { 1, 5 })
  {
    for (int traversal = 0; traversal < 3; ++traversal)
    {
      filter->SetMode(mode);
      filter->SetTraversal(traversal);
      const Image a = Render(filter, zero);
      const Image b = Render(filter, shifted);
      ASSERT_TRUE(a.Ok && b.Ok);
      EXPECT_LT(MaxAbsDifference(a.Intensity, b.Intensity), 1e-6);
      EXPECT_GT(*std::max_element(a.Intensity.begin(), a.Intensity.end()), 0.5f);
    }
  }
}

// Hard cameras and volumes: nothing is NaN or infinite, nothing hangs or reads out of bounds
// (run under AddressSanitizer), and where the answer is known it is right.
TEST(ConfocalRayCastRobustness, HardCameras)
{
  auto check = [](const Image& image)
  {
    EXPECT_TRUE(image.Ok);
    EXPECT_TRUE(AllFinite(image.Intensity));
    EXPECT_TRUE(AllFinite(image.Rgba));
    EXPECT_TRUE(AllFinite(image.Depth));
  };
  const int dims[3] = { 8, 6, 5 };
  const double unit[3] = { 1.0, 1.0, 1.0 };
  // Decreasing along x: from inside, the first voxel in front is the largest ahead.
  auto ramp = MakeVolume<unsigned char>(
    dims, unit, Zero, 1, [](int i, int j, int k, int) { return 10.0 * (8 - i) + j + k; });
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 100.0);
  filter->ComputeDepthOn();
  for (int traversal = 0; traversal < 3; ++traversal)
  {
    filter->SetTraversal(traversal);
    for (int mode = 0; mode <= 5; ++mode)
    {
      filter->SetMode(mode);
      filter->SetShade(mode >= 4);
      // Rays parallel to z through voxel corners and edges (pixel centres on x, y = i + 1/2).
      filter->ParallelProjectionOn();
      filter->SetOutputSize(7, 5);
      filter->SetParallelScale(2.5);
      filter->SetFocalPoint(3.5, 2.5, 2.0);
      filter->SetPosition(3.5, 2.5, 50.0);
      filter->SetViewUp(0.0, 1.0, 0.0);
      check(Render(filter, ramp));
      // Along the face x = -1/2 (one pixel, on the eye): the face belongs to the volume.
      filter->SetOutputSize(1, 1);
      filter->SetFocalPoint(-0.5, 2.0, 2.0);
      filter->SetPosition(-0.5, 2.0, 50.0);
      Image face = Render(filter, ramp);
      check(face);
      if (mode == 1)
      {
        EXPECT_FLOAT_EQ(face.I(0, 0), 0.86f); // column x = 0, y = 2: 80 + 2 + 4
      }
      // Grazing the box along an edge (x = -1/2, y = -1/2): a single line, no crash.
      filter->SetFocalPoint(-0.5, -0.5, 2.0);
      filter->SetPosition(-0.5, -0.5, 50.0);
      check(Render(filter, ramp));
      // Just outside: the ray misses.
      filter->SetFocalPoint(-0.5000001, 2.0, 2.0);
      filter->SetPosition(-0.5000001, 2.0, 50.0);
      Image miss = Render(filter, ramp);
      check(miss);
      EXPECT_EQ(miss.D(0, 0), -1.0f);
      // Camera exactly on the face z = 4.5 looking down: the whole column.
      filter->SetFocalPoint(3.0, 2.0, 0.0);
      filter->SetPosition(3.0, 2.0, 4.5);
      Image onFace = Render(filter, ramp);
      check(onFace);
      if (mode == 1)
      {
        EXPECT_FLOAT_EQ(onFace.I(0, 0), 0.56f); // 50 + 2 + 4
      }
      // Inside, looking +x (parallel and central): what lies in front.
      for (const bool parallel : { true, false })
      {
        filter->SetParallelProjection(parallel);
        filter->SetPosition(3.2, 2.0, 2.0);
        filter->SetFocalPoint(10.0, 2.0, 2.0);
        Image inside = Render(filter, ramp);
        check(inside);
        if (mode == 1 && traversal != 2)
        {
          EXPECT_FLOAT_EQ(inside.I(0, 0), 0.54f); // voxel x = 3: 50 + 2 + 2
        }
        if (mode == 1 && traversal == 2)
        {
          EXPECT_NEAR(
            inside.I(0, 0), 0.47, 1e-6); // the first sample, x = 3.2 + 1/2: 10 (8 - 3.7) + 4
        }
        // Behind the volume looking away: empty.
        filter->SetPosition(12.0, 2.0, 2.0);
        filter->SetFocalPoint(20.0, 2.0, 2.0);
        filter->SetOutputSize(9, 9);
        filter->SetViewAngle(60.0);
        Image behind = Render(filter, ramp);
        check(behind);
        for (std::size_t p = 0; p < 81; ++p)
        {
          EXPECT_EQ(behind.Intensity[p], 0.0f);
          EXPECT_EQ(behind.Depth[p], -1.0f);
          EXPECT_EQ(behind.Rgba[4 * p + 3], mode >= 4 ? 0.0f : 1.0f);
        }
        filter->SetOutputSize(1, 1);
      }
    }
  }
}

TEST(ConfocalRayCastRobustness, DegenerateVolumes)
{
  auto check = [](const Image& image)
  {
    EXPECT_TRUE(image.Ok);
    EXPECT_TRUE(AllFinite(image.Intensity));
    EXPECT_TRUE(AllFinite(image.Rgba));
    EXPECT_TRUE(AllFinite(image.Depth));
  };
  const double unit[3] = { 1.0, 1.0, 1.0 };
  const int slice[3] = { 6, 5, 1 }, voxel[3] = { 1, 1, 1 }, line[3] = { 1, 7, 1 };
  const int tall[3] = { 6, 6, 6 }, rod[3] = { 100, 2, 2 };
  const double stretched[3] = { 1.0, 1.0, 50.0 };
  auto one =
    MakeVolume<float>(slice, unit, Zero, 1, [](int i, int j, int, int) { return 1.0 + i + j; });
  auto single = MakeVolume<short>(voxel, unit, Zero, 1, [](int, int, int, int) { return 7; });
  auto thin = MakeVolume<double>(line, unit, Zero, 1, [](int, int j, int, int) { return j; });
  auto aniso = MakeVolume<unsigned short>(
    tall, stretched, Zero, 1, [](int i, int j, int k, int) { return 100 * k + 10 * i + j; });
  auto longRay =
    MakeVolume<unsigned char>(rod, unit, Zero, 1, [](int, int, int, int) { return 100; });
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->ComputeDepthOn();
  filter->SetThreshold(0.01);
  filter->AutomaticCameraOn();
  for (int traversal = 0; traversal < 3; ++traversal)
  {
    filter->SetTraversal(traversal);
    for (int mode = 0; mode <= 5; ++mode)
    {
      filter->SetMode(mode);
      filter->SetShade(mode >= 4);
      for (const double t : { 0.0, 1.0, 0.5 })
      {
        filter->SetTransparency(t);
        filter->SetOutputSize(9, 7);
        for (vtkImageData* volume : { one.Get(), single.Get(), thin.Get(), aniso.Get() })
        {
          check(Render(filter, volume));
        }
        // The automatic view looks down z: a 1-slice MIP is the slice itself.
        if (mode == 1 && t == 0.5)
        {
          AlignedColumnCamera(filter, one);
          filter->AutomaticCameraOff();
          Image image = Render(filter, one);
          filter->AutomaticCameraOn();
          check(image);
          EXPECT_FLOAT_EQ(image.I(2, 3), 5.0f / 9.0f); // (1 + 2 + 3 - 1) / (10 - 1): range [1, 10]
        }
      }
    }
  }
  // 10^4 trilinear samples per ray along the rod: AIP is the constant, FtB the series.
  filter->AutomaticCameraOff();
  filter->SetTraversalToTrilinear();
  filter->SetSampleDistance(0.01);
  filter->ParallelProjectionOn();
  filter->SetParallelScale(1.0);
  filter->SetOutputSize(2, 2);
  filter->SetFocalPoint(49.5, 0.5, 0.5);
  filter->SetPosition(-10.0, 0.5, 0.5);
  filter->SetViewUp(0.0, 0.0, 1.0);
  filter->SetValueRange(0.0, 200.0);
  filter->SetModeToAverageIntensity();
  Image aip = Render(filter, longRay);
  check(aip);
  EXPECT_NEAR(aip.I(0, 0), 0.5, 1e-6);
  filter->SetModeToFrontToBack();
  filter->SetShade(false);
  filter->SetTransparency(0.9999);
  filter->SetThreshold(0.1);
  filter->EarlyRayTerminationOff();
  Image ftb = Render(filter, longRay);
  check(ftb);
  const double t = static_cast<double>(0.9999f); // the transparency is used in float
  const double tn = std::pow(t, 10000);
  EXPECT_NEAR(ftb.I(1, 1), 0.5 * (1.0 - tn) / (1.0 - t), 1e-6 * 3160.0);
}

// Bad parameters: a clear error, failure, an empty output, no crash.
TEST(ConfocalRayCastRobustness, BadParametersAreClearErrors)
{
  const int dims[3] = { 4, 4, 4 };
  const double unit[3] = { 1.0, 1.0, 1.0 };
  auto volume =
    MakeVolume<unsigned char>(dims, unit, Zero, 1, [](int i, int, int, int) { return i; });
  struct Case
  {
    const char* Expected;
    std::function<void(vtkConfocalRayCastFilter*)> Set;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
    { "view angle", [](vtkConfocalRayCastFilter* f) { f->SetViewAngle(0.0); } },
    { "view angle", [](vtkConfocalRayCastFilter* f) { f->SetViewAngle(180.0); } },
    { "sample distance", [](vtkConfocalRayCastFilter* f) { f->SetSampleDistance(0.0); } },
    { "sample distance", [nan](vtkConfocalRayCastFilter* f) { f->SetSampleDistance(nan); } },
    { "output size", [](vtkConfocalRayCastFilter* f) { f->SetOutputSize(0, 10); } },
    { "output size", [](vtkConfocalRayCastFilter* f) { f->SetOutputSize(10, -3); } },
    { "not finite", [nan](vtkConfocalRayCastFilter* f) { f->SetPosition(nan, 0.0, 10.0); } },
    { "not finite",
      [](vtkConfocalRayCastFilter* f)
      { f->SetFocalPoint(std::numeric_limits<double>::infinity(), 0.0, 0.0); } },
    { "parallel to the view direction",
      [](vtkConfocalRayCastFilter* f) { f->SetViewUp(0.0, 0.0, 1.0); } },
    { "coincide", [](vtkConfocalRayCastFilter* f) { f->SetFocalPoint(1.5, 1.5, 10.0); } },
    { "parallel scale",
      [](vtkConfocalRayCastFilter* f)
      {
        f->ParallelProjectionOn();
        f->SetParallelScale(0.0);
      } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkConfocalRayCastFilter> filter;
    filter->SetPosition(1.5, 1.5, 10.0);
    filter->SetFocalPoint(1.5, 1.5, 0.0);
    filter->SetOutputSize(8, 8);
    ASSERT_TRUE(Render(filter, volume).Ok);
    c.Set(filter);
    ErrorCatcher errors(filter);
    const Image image = Render(filter, volume);
    EXPECT_FALSE(image.Ok) << c.Expected;
    EXPECT_NE(errors.Messages.find(c.Expected), std::string::npos) << errors.Messages;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << c.Expected;
  }
  // A vtkCamera with the view-up along the view direction is as bad.
  vtkNew<vtkConfocalRayCastFilter> filter;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(1.5, 1.5, 10.0);
  camera->SetFocalPoint(1.5, 1.5, 0.0);
  camera->SetViewUp(0.0, 0.0, -1.0);
  filter->SetCamera(camera);
  ErrorCatcher errors(filter);
  EXPECT_FALSE(Render(filter, volume).Ok);
  EXPECT_NE(errors.Messages.find("parallel to the view direction"), std::string::npos);
  // No scalars, too many channels.
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(3, 3, 3);
  vtkNew<vtkConfocalRayCastFilter> other;
  ErrorCatcher otherErrors(other);
  EXPECT_FALSE(Render(other, empty).Ok);
  EXPECT_NE(otherErrors.Messages.find("no point scalars"), std::string::npos);
  auto nine = MakeVolume<unsigned char>(dims, unit, Zero, 9, [](int, int, int, int) { return 1; });
  EXPECT_FALSE(Render(other, nine).Ok);
  EXPECT_NE(otherErrors.Messages.find("9 components"), std::string::npos);
}

// Progress is reported while rendering; aborting gives a failure and no image.
TEST(ConfocalRayCastRobustness, ProgressAndAbort)
{
  auto volume = Cell();
  vtkNew<vtkConfocalRayCastFilter> filter;
  Oblique(filter, 0.0, 0.2, 1.0, 64);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&progress);
  observer->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      static_cast<std::vector<double>*>(client)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, observer);
  ASSERT_TRUE(Render(filter, volume).Ok);
  ASSERT_GE(progress.size(), 4u);
  for (std::size_t k = 1; k < progress.size(); ++k)
  {
    EXPECT_GE(progress[k], progress[k - 1]);
  }
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  filter->RemoveObserver(tag);
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      if (algorithm->GetProgress() > 0.2 && algorithm->GetProgress() < 1.0)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  const Image aborted = Render(filter, volume);
  EXPECT_FALSE(aborted.Ok);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

// The pipeline re-executes when the camera or a transfer function changes (GetMTime), a
// vtkCamera and the plain properties give the same picture, ResetCamera frames the volume.
TEST(ConfocalRayCastRobustness, CameraObjectsAndModificationTimes)
{
  auto volume = Cell();
  vtkNew<vtkConfocalRayCastFilter> filter;
  Oblique(filter, 0.3, 0.1, 1.0, 20);
  filter->SetInputData(volume);
  const Image plain = Render(filter, volume);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(filter->GetPosition());
  camera->SetFocalPoint(filter->GetFocalPoint());
  camera->SetViewUp(filter->GetViewUp());
  camera->SetViewAngle(filter->GetViewAngle());
  filter->SetCamera(camera);
  const Image withCamera = Render(filter, volume);
  ASSERT_TRUE(plain.Ok && withCamera.Ok);
  ASSERT_FALSE(plain.Intensity.empty());
  EXPECT_GT(*std::max_element(plain.Intensity.begin(), plain.Intensity.end()), 0.1f);
  EXPECT_TRUE(plain == withCamera);
  filter->Update();
  const vtkMTimeType before = filter->GetOutput()->GetMTime();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetMTime(), before); // nothing changed: no re-execution
  camera->Azimuth(10.0);
  filter->Update();
  EXPECT_GT(filter->GetOutput()->GetMTime(), before);
  const vtkMTimeType moved = filter->GetOutput()->GetMTime();
  filter->SetModeToFrontToBack();
  filter->SetOpacityModelToTransferFunction();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.1);
  filter->SetOpacityTransferFunction(0, opacity);
  filter->Update();
  const vtkMTimeType tf = filter->GetOutput()->GetMTime();
  EXPECT_GT(tf, moved);
  opacity->AddPoint(1.0, 0.9);
  filter->Update();
  EXPECT_GT(filter->GetOutput()->GetMTime(), tf);
  // ResetCamera on the camera object: the whole cell is in view (the image border is empty).
  EXPECT_TRUE(filter->ResetCamera(volume));
  EXPECT_NEAR(camera->GetDirectionOfProjection()[2], -1.0, 1e-12);
  filter->SetModeToMaximumIntensity();
  const Image framed = Render(filter, volume);
  double border = 0.0, centre = 0.0;
  for (int i = 0; i < 20; ++i)
  {
    border =
      std::max({ border, static_cast<double>(framed.I(i, 0)), static_cast<double>(framed.I(i, 19)),
        static_cast<double>(framed.I(0, i)), static_cast<double>(framed.I(19, i)) });
    centre = std::max(centre, static_cast<double>(framed.I(i, 10)));
  }
  EXPECT_EQ(border, 0.0);
  EXPECT_GT(centre, 0.5);
  // The same framing with the plain properties or AutomaticCamera.
  filter->SetCamera(nullptr);
  filter->ResetCamera(volume);
  EXPECT_TRUE(Render(filter, volume) == framed);
  filter->SetPosition(0.0, 0.0, 1.0);
  filter->AutomaticCameraOn();
  EXPECT_TRUE(Render(filter, volume) == framed);
}

TEST(ConfocalRayCastRobustness, PrintSelfShowsEveryParameter)
{
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->AddPositionalLight(1.0, 2.0, 3.0, 0.5);
  filter->SetChannelColor(1, 0.0, 1.0, 1.0);
  std::ostringstream os;
  filter->Print(os);
  for (const char* name : { "Camera", "Position", "FocalPoint", "ViewUp", "ViewAngle",
         "ParallelScale", "ParallelProjection", "AutomaticCamera", "OutputSize", "Mode: MIP",
         "Traversal: Bresenham", "SampleDistance", "ValueRange", "Threshold", "Transparency",
         "BackgroundIntensity", "OpacityModel", "EmissionModel", "ChannelColor 1", "Shade",
         "AmbientLightIntensity", "Ambient", "Diffuse", "Specular", "SpecularPower",
         "TwoSidedLighting", "Lights: 1", "positional", "ComputeDepth", "TerminationTolerance",
         "EarlyRayTermination", "EmptySpaceSkipping" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
  double rgb[3];
  EXPECT_TRUE(filter->GetChannelColor(1, rgb));
  EXPECT_FALSE(filter->GetChannelColor(0, rgb));
}

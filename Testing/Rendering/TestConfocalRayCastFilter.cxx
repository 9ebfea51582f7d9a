// Tests of vtkConfocalRayCastFilter against closed forms and brute force: geometric series of
// the transparency model, the column projections of Fig. 6, Bresenham and exact traversals
// along any direction, the uniform medium and the sphere of the transfer-function model
// (with the convergence order), Phong on a linear ramp, channels, scalar types, depth.
#include "RayCastTestUtilities.h"

#include "confocalRayBox.h"
#include "confocalRayCaster.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>

using namespace raycasttest;

namespace
{
const double Unit[3] = { 1.0, 1.0, 1.0 };
const double Zero[3] = { 0.0, 0.0, 0.0 };

/// The IndexRay the filter casts for pixel (i, j): the kernel's own ray set-up, so that tests
/// can enumerate the voxels a traversal visits.
template <typename T>
bool KernelRay(vtkImageData* image, vtkConfocalRayCastFilter* filter, int i, int j,
  confocal::rendering::IndexRay& ray, confocal::Vec3* worldDirection = nullptr)
{
  int dims[3];
  image->GetDimensions(dims);
  confocal::rendering::VolumeGeometry geometry;
  EXPECT_TRUE(confocal::rendering::VolumeGeometry::Make(
    dims, image->GetOrigin(), image->GetSpacing(), nullptr, geometry)
                .empty());
  confocal::rendering::ViewParameters view;
  view.Position = confocal::Vec3(filter->GetPosition());
  view.FocalPoint = confocal::Vec3(filter->GetFocalPoint());
  view.ViewUp = confocal::Vec3(filter->GetViewUp());
  view.ViewAngle = filter->GetViewAngle();
  view.ParallelScale = filter->GetParallelScale();
  view.ParallelProjection = filter->GetParallelProjection() != 0;
  const confocal::rendering::RayCamera camera(
    view, filter->GetOutputSize()[0], filter->GetOutputSize()[1]);
  confocal::rendering::VolumeView<T> volume;
  confocal::rendering::RenderSettings settings;
  const confocal::rendering::RayCaster<T> caster(volume, geometry, camera, settings, nullptr);
  confocal::Vec3 origin, direction;
  const bool hit = caster.PixelRay(i, j, origin, direction, ray);
  if (worldDirection)
  {
    *worldDirection = direction;
  }
  return hit;
}

/// Records the first voxel of a walk.
struct FirstVoxel
{
  confocal::Vec3 Voxel;
  bool CanSkipBlock(int) { return false; }
  bool CanSkipRegion(int) { return false; }
  int SkipReach(int) { return 0; }
  bool Visit(const confocal::rendering::VoxelSample& s)
  {
    this->Voxel = confocal::Vec3(s.Index[0], s.Index[1], s.Index[2]);
    return false;
  }
};

/// An oblique central camera looking at the centre of the volume from (dx, dy, dz) * distance.
void ObliqueCamera(vtkConfocalRayCastFilter* filter, vtkImageData* image, double dx, double dy,
  double dz, double distance, int size)
{
  double b[6];
  image->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  filter->SetOutputSize(size, size);
  filter->ParallelProjectionOff();
  filter->SetViewAngle(40.0);
  filter->SetFocalPoint(c[0], c[1], c[2]);
  filter->SetPosition(c[0] + distance * dx / n, c[1] + distance * dy / n, c[2] + distance * dz / n);
  filter->SetViewUp(dz, 0.3, -dx); // not parallel to the view direction for the cases used
}
} // namespace

// Eq. 5/6 along columns of a constant cube: I = I0 t^n + v (1 - t^n) / (1 - t), n samples.
TEST(ConfocalRayCastFilter, ConstantCubeIsAGeometricSeries)
{
  const int dims[3] = { 6, 5, 7 };
  for (const bool anisotropic : { false, true })
  {
    const double spacing[3] = { anisotropic ? 0.5 : 1.0, anisotropic ? 0.5 : 1.0,
      anisotropic ? 2.5 : 1.0 };
    auto volume =
      MakeVolume<unsigned char>(dims, spacing, Zero, 1, [](int, int, int, int) { return 200; });
    const double v = 200.0 / 255.0, i0 = 0.2;
    vtkNew<vtkConfocalRayCastFilter> filter;
    AlignedColumnCamera(filter, volume);
    filter->SetValueRange(0.0, 255.0);
    filter->SetThreshold(0.1);
    filter->SetBackgroundIntensity(i0);
    filter->ComputeDepthOn();
    filter->EarlyRayTerminationOff(); // the closed form to rounding (termination: see Robustness)
    for (const int traversal : { vtkConfocalRayCastFilter::BRESENHAM,
           vtkConfocalRayCastFilter::EXACT, vtkConfocalRayCastFilter::TRILINEAR })
    {
      filter->SetTraversal(traversal);
      // Trilinear steps are one smallest spacing: 5 samples per voxel along z when anisotropic.
      const int n =
        traversal == vtkConfocalRayCastFilter::TRILINEAR && anisotropic ? 5 * dims[2] : dims[2];
      for (const int mode :
        { vtkConfocalRayCastFilter::BACK_TO_FRONT, vtkConfocalRayCastFilter::FRONT_TO_BACK })
      {
        filter->SetMode(mode);
        for (const double t : { 0.0, 0.5, 0.85, 1.0 })
        {
          filter->SetTransparency(t);
          const Image image = Render(filter, volume);
          ASSERT_TRUE(image.Ok);
          const double tn = std::pow(t, n);
          const double expected = t < 1.0 ? i0 * tn + v * (1.0 - tn) / (1.0 - t) : i0 + n * v;
          // The top of the stack is at z = (nz - 1/2) sz; the camera 100 above the box.
          const double top = dims[2] * spacing[2] + 100.0 + 0.5 * (dims[2] - 1) * spacing[2];
          const double entry = top - (dims[2] - 0.5) * spacing[2];
          const double depth = traversal == vtkConfocalRayCastFilter::BRESENHAM
            ? entry + 0.5 * spacing[2]
            : traversal == vtkConfocalRayCastFilter::EXACT
            ? entry
            : entry + 0.5 * (anisotropic ? 0.5 : 1.0);
          for (int j = 0; j < dims[1]; ++j)
          {
            for (int i = 0; i < dims[0]; ++i)
            {
              EXPECT_NEAR(image.I(i, j), expected, 2e-6 * expected)
                << "traversal " << traversal << " mode " << mode << " t " << t;
              EXPECT_NEAR(image.A(i, j), 1.0 - tn, 1e-6);
              EXPECT_NEAR(image.D(i, j), depth, 1e-4);
            }
          }
        }
      }
    }
  }
}

// The column projections of Fig. 6: an axis-aligned ray with Bresenham or the exact walk gives
// the column's max (MIP), mean (AIP), sum times the spacing (SIP) and first value above the
// threshold (FIP), from above and from below.
TEST(ConfocalRayCastFilter, AxisAlignedRaysAreTheColumnProjections)
{
  const int dims[3] = { 9, 7, 11 };
  const double spacing[3] = { 0.7, 0.7, 3.1 }, origin[3] = { -2.0, 5.0, 1.0 };
  std::mt19937 rng(11);
  std::vector<int> raw(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (int& r : raw)
  {
    r = static_cast<int>(rng() % 4000) + 100;
  }
  auto at = [&](int i, int j, int k)
  { return raw[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))]; };
  auto volume = MakeVolume<unsigned short>(
    dims, spacing, origin, 1, [&](int i, int j, int k, int) { return at(i, j, k); });
  // Automatic range: the data's own [min, max].
  const double lo = *std::min_element(raw.begin(), raw.end());
  const double hi = *std::max_element(raw.begin(), raw.end());
  auto norm = [&](int r) { return (r - lo) / (hi - lo); };
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetThreshold(0.5);
  for (const bool below : { false, true })
  {
    AlignedColumnCamera(filter, volume, below);
    for (const int traversal :
      { vtkConfocalRayCastFilter::BRESENHAM, vtkConfocalRayCastFilter::EXACT })
    {
      filter->SetTraversal(traversal);
      Image images[4];
      for (int mode = 0; mode < 4; ++mode)
      {
        filter->SetMode(mode);
        images[mode] = Render(filter, volume);
        ASSERT_TRUE(images[mode].Ok);
      }
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int p = 0; p < dims[0]; ++p)
        {
          const int i = below ? dims[0] - 1 - p : p;
          double mx = 0.0, sum = 0.0, first = 0.0;
          bool found = false;
          for (int s = 0; s < dims[2]; ++s)
          {
            const int k = below ? s : dims[2] - 1 - s; // front to back
            const double v = norm(at(i, j, k));
            mx = std::max(mx, v);
            sum += v;
            if (!found && v > 0.5)
            {
              first = v;
              found = true;
            }
          }
          EXPECT_NEAR(images[0].I(p, j), first, 1e-6);
          EXPECT_NEAR(images[1].I(p, j), mx, 1e-6);
          EXPECT_NEAR(images[2].I(p, j), sum * spacing[2], 1e-5 * sum * spacing[2]);
          EXPECT_NEAR(images[3].I(p, j), sum / dims[2], 1e-6);
          EXPECT_EQ(images[1].A(p, j), 1.0f); // projections are opaque
        }
      }
    }
  }
}

// Bresenham MIP along oblique central rays equals the brute-force maximum over the voxels the
// Bresenham kernel visits (its validity as a 3D line is tested in TestRayCastTraversal); the
// exact walk's MIP equals the maximum over the voxels with a chord, found by clipping the ray
// to every voxel.
TEST(ConfocalRayCastFilter, ObliqueMipIsTheMaximumOverTheTraversedVoxels)
{
  const int dims[3] = { 17, 13, 11 };
  const double spacing[3] = { 1.0, 1.5, 4.0 }, origin[3] = { 3.0, -1.0, 2.0 };
  std::mt19937 rng(12);
  std::vector<int> raw(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (int& r : raw)
  {
    r = static_cast<int>(rng() % 256);
  }
  auto at = [&](int i, int j, int k)
  { return raw[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))]; };
  auto volume = MakeVolume<unsigned char>(
    dims, spacing, origin, 1, [&](int i, int j, int k, int) { return at(i, j, k); });
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 255.0);
  filter->SetModeToMaximumIntensity();
  ObliqueCamera(filter, volume, 1.0, -0.7, 0.45, 80.0, 24);
  filter->SetTraversalToBresenham();
  const Image bresenham = Render(filter, volume);
  filter->SetTraversalToExact();
  const Image exact = Render(filter, volume);
  ASSERT_TRUE(bresenham.Ok && exact.Ok);
  int hits = 0;
  for (int j = 0; j < 24; ++j)
  {
    for (int i = 0; i < 24; ++i)
    {
      confocal::rendering::IndexRay ray;
      if (!KernelRay<unsigned char>(volume, filter, i, j, ray))
      {
        EXPECT_EQ(bresenham.I(i, j), 0.0f);
        EXPECT_EQ(exact.I(i, j), 0.0f);
        continue;
      }
      ++hits;
      confocal::rendering::BresenhamTraversal walk;
      walk.Setup(ray, dims);
      int mx = 0;
      for (std::int64_t k = 0; k < walk.GetSteps(); ++k)
      {
        int v[3];
        walk.Voxel(k, v);
        mx = std::max(mx, at(v[0], v[1], v[2]));
      }
      // The same normalisation as the filter's, so that equality is exact.
      EXPECT_EQ(bresenham.I(i, j),
        confocal::rendering::ValueScale::FromRange(0.0, 255.0)(static_cast<float>(mx)))
        << i << " " << j;
      // Brute force for the exact walk: the chord of the ray in every voxel.
      int strict = 0, loose = 0;
      const confocal::Vec3 start = ray.Entry - ray.T0 * ray.Direction;
      for (int z = 0; z < dims[2]; ++z)
      {
        for (int y = 0; y < dims[1]; ++y)
        {
          for (int x = 0; x < dims[0]; ++x)
          {
            const double blo[3] = { x - 0.5, y - 0.5, z - 0.5 },
                         bhi[3] = { x + 0.5, y + 0.5, z + 0.5 };
            double t0 = ray.T0, t1 = ray.T1;
            if (confocal::rendering::ClipRayToBox(start.V, ray.Direction.V, blo, bhi, t0, t1))
            {
              loose = std::max(loose, at(x, y, z));
              if (t1 - t0 > 1e-6)
              {
                strict = std::max(strict, at(x, y, z));
              }
            }
          }
        }
      }
      const float e = exact.I(i, j) * 255.0f;
      EXPECT_GE(e, static_cast<float>(strict) - 1e-3f) << i << " " << j;
      EXPECT_LE(e, static_cast<float>(loose) + 1e-3f) << i << " " << j;
    }
  }
  EXPECT_GE(hits, 200);
}

// The transfer-function model in a uniform medium: I = I0 e^{-τL} + S (1 - e^{-τL}) with
// τ = -ln(1 - α_tf) and L the length of the ray in the volume, for every traversal and any
// direction (length correction α = 1 - (1 - α_tf)^ℓ, the short last step included).
TEST(ConfocalRayCastFilter, UniformMediumClosedForm)
{
  const int dims[3] = { 10, 8, 6 };
  const double spacing[3] = { 0.8, 1.0, 2.0 }, origin[3] = { 1.0, 2.0, 3.0 };
  auto volume = MakeVolume<float>(dims, spacing, origin, 1, [](int, int, int, int) { return 0.6; });
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.2);
  opacity->AddPoint(1.0, 0.2);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.2, 0.5, 0.9);
  colour->AddRGBPoint(1.0, 0.2, 0.5, 0.9);
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 1.0);
  filter->SetModeToFrontToBack();
  filter->SetOpacityModelToTransferFunction();
  filter->SetOpacityTransferFunction(0, opacity);
  filter->SetBackgroundIntensity(0.3);
  filter->SetSampleDistance(0.7);
  ObliqueCamera(filter, volume, 0.6, 0.8, -0.9, 40.0, 20);
  const double tau = -std::log(1.0 - 0.2);
  for (const int emission :
    { vtkConfocalRayCastFilter::VALUE_EMISSION, vtkConfocalRayCastFilter::UNIT_EMISSION })
  {
    filter->SetEmissionModel(emission);
    const double source = emission == vtkConfocalRayCastFilter::VALUE_EMISSION ? 0.6 : 1.0;
    for (const int traversal : { 0, 1, 2 })
    {
      filter->SetTraversal(traversal);
      for (const bool coloured : { false, true })
      {
        filter->SetColorTransferFunction(0, coloured ? colour.Get() : nullptr);
        const Image image = Render(filter, volume);
        ASSERT_TRUE(image.Ok);
        int hits = 0;
        for (int j = 0; j < 20; ++j)
        {
          for (int i = 0; i < 20; ++i)
          {
            confocal::rendering::IndexRay ray;
            const bool hit = KernelRay<float>(volume, filter, i, j, ray);
            const double length = hit ? ray.T1 - ray.T0 : 0.0;
            hits += hit;
            const double transmittance = std::exp(-tau * length);
            const double expected = 0.3 * transmittance + source * (1.0 - transmittance);
            EXPECT_NEAR(image.I(i, j), expected, 2e-6) << traversal;
            EXPECT_NEAR(image.A(i, j), 1.0 - transmittance, 2e-6);
            const float* rgba = &image.Rgba[static_cast<std::size_t>(4 * (j * 20 + i))];
            if (coloured)
            {
              EXPECT_NEAR(rgba[0], 0.2 * (1.0 - transmittance) + 0.3 * transmittance, 2e-6);
              EXPECT_NEAR(rgba[2], 0.9 * (1.0 - transmittance) + 0.3 * transmittance, 2e-6);
            }
            else
            {
              EXPECT_NEAR(rgba[1], expected, 2e-6); // one channel: grey
            }
          }
        }
        EXPECT_GT(hits, 50);
      }
    }
  }
}

// A sphere of constant value in an empty volume under trilinear sampling, with the
// transfer-function model, α_tf(v) = a v and unit emission: along a voxel column the sampled
// field is piecewise linear, so the optical depth D = ∫ -ln(1 - a v(z)) dz has a closed form
// and I = I0 e^{-D} + (1 - e^{-D}) (eq. 3 with g / τ = 1). The error falls as the step shrinks;
// the test measures the order (midpoint rule: 2).
TEST(ConfocalRayCastFilter, SphereConvergesAtSecondOrder)
{
  const int n = 33;
  const int dims[3] = { n, n, n };
  const double radius = 10.3, c = 16.0, a = 0.3, i0 = 0.25;
  auto inside = [&](int i, int j, int k)
  {
    return (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c) <= radius * radius ? 1.0 : 0.0;
  };
  auto volume = MakeVolume<float>(
    dims, Unit, Zero, 1, [&](int i, int j, int k, int) { return inside(i, j, k); });
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, a);
  vtkNew<vtkConfocalRayCastFilter> filter;
  AlignedColumnCamera(filter, volume);
  filter->SetValueRange(0.0, 1.0);
  filter->SetModeToFrontToBack();
  filter->SetOpacityModelToTransferFunction();
  filter->SetEmissionModel(vtkConfocalRayCastFilter::UNIT_EMISSION);
  filter->SetOpacityTransferFunction(0, opacity);
  filter->SetBackgroundIntensity(i0);
  filter->SetTraversalToTrilinear();
  filter->EarlyRayTerminationOff();
  // ∫_0^1 κ(u) du for κ(u) = -ln(1 - a u), and the column's optical depth.
  const double ramp = ((1.0 - a) * std::log(1.0 - a) + a) / a;
  const double full = -std::log(1.0 - a);
  auto expected = [&](int i, int j)
  {
    double depth = 0.0;
    for (int k = 0; k + 1 < n; ++k)
    {
      const double v0 = inside(i, j, k), v1 = inside(i, j, k + 1);
      depth += v0 == v1 ? v0 * full : ramp;
    }
    depth += 0.5 * (inside(i, j, 0) + inside(i, j, n - 1)) * full; // clamped half voxels
    return i0 * std::exp(-depth) + (1.0 - std::exp(-depth));
  };
  std::vector<double> errors, steps;
  std::ostringstream report;
  for (int level = 0; level < 6; ++level)
  {
    const double step = 1.1 / (1 << level);
    filter->SetSampleDistance(step);
    const Image image = Render(filter, volume);
    ASSERT_TRUE(image.Ok);
    double squares = 0.0, largest = 0.0;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double e = static_cast<double>(image.I(i, j)) - expected(i, j);
        squares += e * e;
        largest = std::max(largest, std::abs(e));
      }
    }
    const double error = std::sqrt(squares / (n * n));
    errors.push_back(error);
    steps.push_back(step);
    report << "step " << step << ": rms error " << error << ", max " << largest;
    if (level > 0)
    {
      report << ", order " << std::log2(errors[static_cast<std::size_t>(level - 1)] / error);
    }
    report << "\n";
  }
  // Least-squares slope of log(error) against log(step): the order of convergence.
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < errors.size(); ++k)
  {
    mx += std::log(steps[k]) / errors.size();
    my += std::log(errors[k]) / errors.size();
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < errors.size(); ++k)
  {
    sxy += (std::log(steps[k]) - mx) * (std::log(errors[k]) - my);
    sxx += (std::log(steps[k]) - mx) * (std::log(steps[k]) - mx);
  }
  const double order = sxy / sxx;
  report << "fitted order of convergence: " << order << "\n";
  std::cout << report.str();
  EXPECT_GT(order, 1.7) << report.str();
  EXPECT_LT(errors.back(), 2e-5) << report.str();
}

// Phong (eq. 1) on a linear ramp: the gradient is known, so is I_P. With t = 0 the pixel is the
// first voxel's value times I_P.
TEST(ConfocalRayCastFilter, PhongOnALinearRamp)
{
  const int dims[3] = { 12, 10, 8 };
  const double spacing[3] = { 1.0, 2.0, 0.5 };
  // raw = 1000 + 20 i + 10 j + 40 k: per µm (20, 5, 80); normalised by [0, 4000].
  auto raw = [](int i, int j, int k) { return 1000.0 + 20 * i + 10 * j + 40 * k; };
  auto volume = MakeVolume<unsigned short>(
    dims, spacing, Zero, 1, [&](int i, int j, int k, int) { return raw(i, j, k); });
  const confocal::Vec3 g = confocal::Normalized(confocal::Vec3(20.0, 5.0, 80.0));
  const confocal::Vec3 l1 = confocal::Normalized(confocal::Vec3(1.0, 1.0, 2.0));
  const confocal::Vec3 l2 = confocal::Normalized(confocal::Vec3(-1.0, 0.5, 3.0));
  const double ia = 0.3, ka = 0.2, kd = 0.5, ks = 0.3, h = 6.0, i1 = 0.8, i2 = 0.4;
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 4000.0);
  filter->SetModeToFrontToBack();
  filter->SetTransparency(0.0);
  filter->ShadeOn();
  filter->SetAmbientLightIntensity(ia);
  filter->SetAmbient(ka);
  filter->SetDiffuse(kd);
  filter->SetSpecular(ks);
  filter->SetSpecularPower(h);
  filter->AddDirectionalLight(l1[0], l1[1], l1[2], i1);
  filter->AddDirectionalLight(l2[0], l2[1], l2[2], i2);
  for (const bool central : { false, true })
  {
    AlignedColumnCamera(filter, volume);
    if (central)
    {
      filter->ParallelProjectionOff();
      filter->SetViewAngle(30.0);
    }
    for (const int traversal : { 0, 1, 2 })
    {
      filter->SetTraversal(traversal);
      for (const bool twoSided : { true, false })
      {
        filter->SetTwoSidedLighting(twoSided);
        const Image image = Render(filter, volume);
        ASSERT_TRUE(image.Ok);
        int checked = 0;
        for (int j = 0; j < dims[1]; ++j)
        {
          for (int i = 0; i < dims[0]; ++i)
          {
            confocal::rendering::IndexRay ray;
            confocal::Vec3 d;
            if (!KernelRay<unsigned short>(volume, filter, i, j, ray, &d) || ray.T0 <= 0.0 ||
              std::abs(ray.Entry[2] - (dims[2] - 0.5)) > 1e-9)
            {
              continue; // only rays entering through the top face
            }
            // The first sample: Bresenham and exact on the entry voxel, trilinear half a step
            // (one index unit in z at spacing 0.5) further, which is on the voxel's centre plane.
            // (Which voxel a traversal starts in is tested in TestRayCastTraversal.)
            confocal::Vec3 p = ray.Entry + 0.25 * ray.Direction;
            if (traversal != 2)
            {
              FirstVoxel first;
              if (traversal == 0)
              {
                confocal::rendering::BresenhamTraversal walk;
                walk.Setup(ray, dims);
                walk.Walk(first, nullptr);
              }
              else
              {
                confocal::rendering::ExactTraversal walk;
                walk.Setup(ray, dims);
                walk.Walk(first, nullptr);
              }
              p = first.Voxel;
            }
            const double value = (1000.0 + 20 * p[0] + 10 * p[1] + 40 * p[2]) / 4000.0;
            // N = -grad / |grad|; V towards the eye; two-sided flips N towards V.
            confocal::Vec3 normal = -g;
            const confocal::Vec3 view = -d;
            if (twoSided && confocal::Dot(normal, view) < 0.0)
            {
              normal = g;
            }
            double ip = ka * ia;
            for (const auto& light : { std::make_pair(l1, i1), std::make_pair(l2, i2) })
            {
              const double nl = confocal::Dot(normal, light.first);
              if (nl <= 0.0)
              {
                continue;
              }
              const confocal::Vec3 r = 2.0 * nl * normal - light.first;
              const double vr = confocal::Dot(view, r);
              ip += nl * light.second * kd + (vr > 0.0 ? std::pow(vr, h) * light.second * ks : 0.0);
            }
            EXPECT_NEAR(image.I(i, j), value * ip, 2e-5)
              << "traversal " << traversal << " pixel " << i << " " << j;
            ++checked;
          }
        }
        EXPECT_GE(checked, central ? 8 : 60); // pixels are sy apart: every other x column
      }
    }
  }
}

// Shading is off for the projections, and a vanishing gradient leaves the ambient term.
TEST(ConfocalRayCastFilter, ShadingOnlyWhereItApplies)
{
  const int dims[3] = { 5, 5, 5 };
  auto volume =
    MakeVolume<unsigned char>(dims, Unit, Zero, 1, [](int, int, int, int) { return 100; });
  vtkNew<vtkConfocalRayCastFilter> filter;
  AlignedColumnCamera(filter, volume);
  filter->SetValueRange(0.0, 200.0);
  filter->ShadeOn();
  filter->SetModeToMaximumIntensity();
  Image image = Render(filter, volume);
  EXPECT_FLOAT_EQ(image.I(2, 2), 0.5f);
  filter->SetModeToFrontToBack();
  filter->SetTransparency(0.0);
  image = Render(filter, volume);
  EXPECT_FLOAT_EQ(image.I(2, 2), static_cast<float>(0.5 * 0.2 * 0.2)); // v a Ia
}

// Channels are composited independently; RGBA mixes them with the channel colours.
TEST(ConfocalRayCastFilter, ChannelsAreIndependent)
{
  const int dims[3] = { 12, 10, 9 };
  const double spacing[3] = { 1.0, 1.0, 2.0 };
  auto f0 = [](int i, int j, int k)
  { return (i > 3 && i < 9 && j > 2 && k > 3) ? 180.0 + 5 * k : 10.0; };
  auto f1 = [](int i, int j, int k) { return (i + j + k) % 5 == 0 ? 250.0 : 3.0 * j; };
  auto two = MakeVolume<unsigned char>(dims, spacing, Zero, 2,
    [&](int i, int j, int k, int c) { return c ? f1(i, j, k) : f0(i, j, k); });
  auto one0 = MakeVolume<unsigned char>(
    dims, spacing, Zero, 1, [&](int i, int j, int k, int) { return f0(i, j, k); });
  auto one1 = MakeVolume<unsigned char>(
    dims, spacing, Zero, 1, [&](int i, int j, int k, int) { return f1(i, j, k); });
  vtkNew<vtkConfocalRayCastFilter> filter;
  ObliqueCamera(filter, two, 0.3, -0.5, 1.0, 60.0, 16);
  filter->SetThreshold(0.2);
  filter->SetBackgroundIntensity(0.1);
  for (const int mode : { 1, 4, 5 })
  {
    filter->SetMode(mode);
    for (const int traversal : { 0, 1, 2 })
    {
      filter->SetTraversal(traversal);
      const Image both = Render(filter, two);
      const Image a = Render(filter, one0);
      const Image b = Render(filter, one1);
      ASSERT_TRUE(both.Ok && a.Ok && b.Ok);
      ASSERT_EQ(both.Channels, 2);
      for (int j = 0; j < 16; ++j)
      {
        for (int i = 0; i < 16; ++i)
        {
          EXPECT_NEAR(both.I(i, j, 0), a.I(i, j), 1e-6);
          EXPECT_NEAR(both.I(i, j, 1), b.I(i, j), 1e-6);
          const float* rgba = &both.Rgba[static_cast<std::size_t>(4 * (16 * j + i))];
          EXPECT_NEAR(rgba[0], a.I(i, j), 1e-6); // channel 0 red, channel 1 green
          EXPECT_NEAR(rgba[1], b.I(i, j), 1e-6);
          EXPECT_EQ(rgba[2], 0.0f);
          const double alpha = mode == 1
            ? 1.0
            : 1.0 - (1.0 - static_cast<double>(a.A(i, j))) * (1.0 - static_cast<double>(b.A(i, j)));
          EXPECT_NEAR(rgba[3], alpha, 1e-6);
        }
      }
    }
  }
  filter->SetChannelColor(1, 0.0, 0.5, 1.0);
  filter->SetModeToMaximumIntensity();
  const Image coloured = Render(filter, two);
  const Image b = Render(filter, one1);
  EXPECT_NEAR(coloured.Rgba[4 * 100 + 2], b.I(100 % 16, 100 / 16), 1e-6);
  EXPECT_NEAR(coloured.Rgba[4 * 100 + 1], 0.5f * b.I(100 % 16, 100 / 16), 1e-6);
}

// The voxels of 8- and 16-bit, float and double volumes are read in place through typed views,
// the other types from a copy as double: every scalar type gives the same picture.
TEST(ConfocalRayCastFilter, AllScalarTypesGiveTheSameImage)
{
  const int dims[3] = { 9, 8, 7 };
  const double spacing[3] = { 1.0, 1.2, 3.0 };
  auto f = [](int i, int j, int k, int) { return ((i * 7 + j * 3 + k * 11) % 17) * 7.0; };
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 120.0);
  filter->SetThreshold(0.3);
  ObliqueCamera(filter, MakeVolume<float>(dims, spacing, Zero, 1, f), 0.2, 0.6, 1.0, 50.0, 12);
  for (const int mode : { 0, 1, 3, 5 })
  {
    filter->SetMode(mode);
    filter->SetTraversal(mode == 5 ? 2 : 0);
    const Image reference = Render(filter, MakeVolume<double>(dims, spacing, Zero, 1, f));
    const Image images[] = { Render(filter, MakeVolume<unsigned char>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<unsigned short>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<short>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<float>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<char>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<signed char>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<int>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<unsigned int>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<long>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<unsigned long>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<long long>(dims, spacing, Zero, 1, f)),
      Render(filter, MakeVolume<unsigned long long>(dims, spacing, Zero, 1, f)) };
    for (const Image& image : images)
    {
      ASSERT_TRUE(image.Ok);
      EXPECT_LT(MaxAbsDifference(image.Intensity, reference.Intensity), 1e-6);
    }
  }
}

// The copy of a volume of another type follows its voxels: changed in place and marked
// modified, the picture is the one of the new values.
TEST(ConfocalRayCastFilter, ConvertedVolumeFollowsItsVoxels)
{
  const int dims[3] = { 9, 8, 7 };
  auto f = [](int i, int j, int k, int) { return ((i * 7 + j * 3 + k * 11) % 17) * 7.0; };
  auto g = [](int i, int j, int k, int) { return ((i * 5 + j * 13 + k * 3) % 11) * 9.0; };
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 120.0);
  filter->SetMode(1);
  ObliqueCamera(filter, MakeVolume<float>(dims, Unit, Zero, 1, f), 0.2, 0.6, 1.0, 50.0, 12);
  const Image before = Render(filter, MakeVolume<float>(dims, Unit, Zero, 1, f));
  const Image after = Render(filter, MakeVolume<float>(dims, Unit, Zero, 1, g));
  ASSERT_TRUE(before.Ok && after.Ok);
  ASSERT_GT(MaxAbsDifference(before.Intensity, after.Intensity), 0.1);
  vtkSmartPointer<vtkImageData> volume = MakeVolume<int>(dims, Unit, Zero, 1, f);
  filter->SetInputData(volume);
  const Image first = Render(filter, volume);
  int* voxels = static_cast<int*>(volume->GetScalarPointer());
  for (int k = 0, n = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++n)
      {
        voxels[n] = static_cast<int>(g(i, j, k, 0));
      }
    }
  }
  volume->GetPointData()->GetScalars()->Modified();
  const Image second = Render(filter, volume);
  ASSERT_TRUE(first.Ok && second.Ok);
  EXPECT_LT(MaxAbsDifference(first.Intensity, before.Intensity), 1e-6);
  EXPECT_LT(MaxAbsDifference(second.Intensity, after.Intensity), 1e-6);
}

// Sum and average along oblique rays: AIP of a constant is the constant, SIP is it times the
// length in the volume.
TEST(ConfocalRayCastFilter, SumAndAverageAlongObliqueRays)
{
  const int dims[3] = { 10, 9, 8 };
  const double spacing[3] = { 1.0, 1.0, 5.0 };
  auto volume =
    MakeVolume<unsigned char>(dims, spacing, Zero, 1, [](int, int, int, int) { return 51; });
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 255.0);
  ObliqueCamera(filter, volume, 0.5, 0.4, 1.0, 90.0, 16);
  for (const int traversal : { 0, 1, 2 })
  {
    filter->SetTraversal(traversal);
    filter->SetModeToAverageIntensity();
    const Image aip = Render(filter, volume);
    filter->SetModeToSumIntensity();
    const Image sip = Render(filter, volume);
    for (int j = 0; j < 16; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        confocal::rendering::IndexRay ray;
        if (KernelRay<unsigned char>(volume, filter, i, j, ray))
        {
          EXPECT_NEAR(aip.I(i, j), 0.2, 1e-6);
          EXPECT_NEAR(sip.I(i, j), 0.2 * (ray.T1 - ray.T0), 1e-5);
        }
        else
        {
          EXPECT_EQ(aip.I(i, j), 0.0f);
        }
      }
    }
  }
}

// FIP returns the first voxel above the threshold along oblique rays (brute force over the
// Bresenham kernel's voxels), and Depth is where that voxel is.
TEST(ConfocalRayCastFilter, FirstIntensityAndDepthAlongObliqueRays)
{
  const int dims[3] = { 15, 12, 10 };
  const double spacing[3] = { 1.0, 1.0, 2.0 };
  std::mt19937 rng(13);
  std::vector<int> raw(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (int& r : raw)
  {
    r = rng() % 10 == 0 ? 128 + static_cast<int>(rng() % 128) : static_cast<int>(rng() % 100);
  }
  auto at = [&](int i, int j, int k)
  { return raw[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))]; };
  auto volume = MakeVolume<unsigned char>(
    dims, spacing, Zero, 1, [&](int i, int j, int k, int) { return at(i, j, k); });
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetValueRange(0.0, 255.0);
  filter->SetThreshold(0.5);
  filter->SetModeToFirstIntensity();
  filter->ComputeDepthOn();
  ObliqueCamera(filter, volume, -0.4, 0.3, 1.0, 70.0, 20);
  const Image image = Render(filter, volume);
  ASSERT_TRUE(image.Ok);
  for (int j = 0; j < 20; ++j)
  {
    for (int i = 0; i < 20; ++i)
    {
      confocal::rendering::IndexRay ray;
      float expected = 0.0f, depth = -1.0f;
      if (KernelRay<unsigned char>(volume, filter, i, j, ray))
      {
        confocal::rendering::BresenhamTraversal walk;
        walk.Setup(ray, dims);
        for (std::int64_t k = 0; k < walk.GetSteps(); ++k)
        {
          int v[3];
          walk.Voxel(k, v);
          const float value = confocal::rendering::ValueScale::FromRange(0.0, 255.0)(
            static_cast<float>(at(v[0], v[1], v[2])));
          if (value > 0.5f)
          {
            expected = value;
            depth = static_cast<float>(walk.Distance(k));
            break;
          }
        }
      }
      EXPECT_EQ(image.I(i, j), expected);
      EXPECT_NEAR(image.D(i, j), depth, 1e-4);
    }
  }
}

// The output arrays are written again when no one else holds them (no fresh pages per picture),
// and never under someone who does: a held picture stays as it was. Every pixel is written
// again: the pictures equal those of a new filter.
TEST(ConfocalRayCastFilter, OutputArraysAreReusedOnlyWhenNotHeld)
{
  const int dims[3] = { 12, 10, 8 };
  auto f = [](int i, int j, int k, int) { return ((i * 7 + j * 3 + k * 11) % 17) * 12.0; };
  auto volume = MakeVolume<unsigned char>(dims, Unit, Zero, 1, f);
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetMode(vtkConfocalRayCastFilter::BACK_TO_FRONT);
  filter->SetThreshold(0.2);
  filter->ComputeDepthOn();
  ObliqueCamera(filter, volume, 0.2, 0.6, 1.0, 50.0, 16);
  auto rgba = [&filter]()
  { return vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA")); };
  const Image first = Render(filter, volume);
  ASSERT_TRUE(first.Ok);
  vtkFloatArray* unheld = rgba();
  // Another camera: the same arrays, every pixel of the new picture.
  ObliqueCamera(filter, volume, -0.5, 0.3, 1.0, 50.0, 16);
  const Image second = Render(filter, volume);
  ASSERT_TRUE(second.Ok);
  EXPECT_EQ(rgba(), unheld);
  vtkNew<vtkConfocalRayCastFilter> fresh;
  fresh->SetMode(vtkConfocalRayCastFilter::BACK_TO_FRONT);
  fresh->SetThreshold(0.2);
  fresh->ComputeDepthOn();
  ObliqueCamera(fresh, volume, -0.5, 0.3, 1.0, 50.0, 16);
  const Image reference = Render(fresh, volume);
  ASSERT_TRUE(reference.Ok);
  EXPECT_EQ(second.Intensity, reference.Intensity);
  EXPECT_EQ(second.Rgba, reference.Rgba);
  EXPECT_EQ(second.Depth, reference.Depth);
  ASSERT_GT(MaxAbsDifference(first.Rgba, second.Rgba), 0.01);
  // Held by someone else (a shallow copy downstream): a new array, the held one unchanged.
  vtkNew<vtkImageData> held;
  held->ShallowCopy(filter->GetOutput());
  ObliqueCamera(filter, volume, 0.2, 0.6, 1.0, 50.0, 16);
  const Image third = Render(filter, volume);
  ASSERT_TRUE(third.Ok);
  EXPECT_NE(rgba(), vtkFloatArray::SafeDownCast(held->GetPointData()->GetArray("RGBA")));
  EXPECT_EQ(Copy(held->GetPointData()->GetArray("RGBA")), second.Rgba);
  EXPECT_EQ(third.Rgba, first.Rgba);
}

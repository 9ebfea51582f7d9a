// The ray caster's Hanning neighbourhood filter (eq. 14-16): the exact path against eq. 14-16
// evaluated by brute force in this file (distances by projection, not by the kernel's cross
// product; eq. 13 written out), at single samples and along whole rays, parallel and central,
// anisotropic spacing and a rotated direction matrix; the fast path against the exact path
// (parallel: rounding; central: within its error bound) and against vtkHanningLineFilter's
// volume rendered unfiltered (bit for bit); constant volumes, zero radius, threads, skipping,
// the cache, what is stored, the properties.
#include "RayCastTestUtilities.h"

#include "confocalRayCaster.h"
#include "vtkHanningLineFilter.h"

#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <vector>

using namespace raycasttest;

namespace
{
constexpr double Pi = 3.14159265358979323846;
const double Zero[3] = { 0.0, 0.0, 0.0 };
const double Rotation[9] = { 0.8, -0.6, 0.0, 0.36, 0.48, -0.8, 0.48, 0.64, 0.6 };
const double Identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

/// Blobs in noise, two channels, a thin anisotropic stack (so the faces matter).
vtkSmartPointer<vtkImageData> NoisyCells(int nc = 2, const int* size = nullptr)
{
  const int dims[3] = { size ? size[0] : 30, size ? size[1] : 26, size ? size[2] : 12 };
  const double spacing[3] = { 0.5, 0.5, 1.25 };
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0.0, 20.0);
  std::vector<double> n(static_cast<std::size_t>(dims[0] * dims[1] * dims[2] * nc));
  for (double& v : n)
  {
    v = noise(random);
  }
  return MakeVolume<unsigned char>(dims, spacing, Zero, nc,
    [&](int i, int j, int k, int c)
    {
      auto blob = [&](double x, double y, double z, double r, double peak)
      {
        const double d2 =
          ((i - x) * (i - x) + (j - y) * (j - y) + 6.0 * (k - z) * (k - z)) / (r * r);
        return d2 < 1.0 ? peak * (1.0 - d2) : 0.0;
      };
      const double v = blob(10, 10, 5, 8, 220) + blob(20, 17, 7, 6, 150 + 50 * c) + 30.0 +
        n[static_cast<std::size_t>(((k * dims[1] + j) * dims[0] + i) * nc + c)];
      return std::min(255.0, std::max(0.0, v));
    });
}

/// Eq. 14-16 by brute force on a normalised volume. M maps index offsets to the space the
/// distances are measured in (the index-to-world matrix for physical units, the identity for
/// voxel units), Line() a world direction to that space.
struct Brute
{
  const confocal::rendering::VolumeView<unsigned char>* View = nullptr;
  double M[3][3];
  double FromWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  int N = 0;
  double R = 0.0;

  /// Distances in world units (m the index-to-world matrix) or between indices.
  void Units(const double m[3][3], bool voxel)
  {
    double inverse[3][3];
    vtkMatrix3x3::Invert(&m[0][0], &inverse[0][0]);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->M[r][c] = voxel ? (r == c ? 1.0 : 0.0) : m[r][c];
        this->FromWorld[r][c] = voxel ? inverse[r][c] : (r == c ? 1.0 : 0.0);
      }
    }
  }
  confocal::Vec3 Line(const confocal::Vec3& d) const
  {
    confocal::Vec3 q;
    for (int r = 0; r < 3; ++r)
    {
      q[r] =
        this->FromWorld[r][0] * d[0] + this->FromWorld[r][1] * d[1] + this->FromWorld[r][2] * d[2];
    }
    return q;
  }

  double F(int i, int j, int k, int c) const
  {
    const double raw = this->View->Data[this->View->Offset(i, j, k) + c];
    const confocal::rendering::ValueScale& s = this->View->Scales[c];
    return std::min(
      std::max((raw - static_cast<double>(s.Low)) * static_cast<double>(s.Scale), 0.0), 1.0);
  }
  bool Inside(int i, int j, int k) const
  {
    return i >= 0 && i < this->View->Dims[0] && j >= 0 && j < this->View->Dims[1] && k >= 0 &&
      k < this->View->Dims[2];
  }
  double Weight(const confocal::Vec3& p, int i, int j, int k) const
  {
    const confocal::Vec3 u = confocal::Normalized(p);
    double vv = 0.0, vp = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      const double v = this->M[r][0] * i + this->M[r][1] * j + this->M[r][2] * k;
      vv += v * v;
      vp += v * u[r];
    }
    const double d = std::sqrt(std::max(vv - vp * vp, 0.0));
    return d < this->R ? 0.5 * (1.0 + std::cos(Pi * d / this->R)) : 0.0;
  }
  // Eq. 13 of the normalised values, index units.
  double Difference(int i, int j, int k, int c, int a) const
  {
    const int n = this->View->Dims[a];
    if (n < 2)
    {
      return 0.0;
    }
    int lo[3] = { i, j, k }, hi[3] = { i, j, k };
    const int at = a == 0 ? i : a == 1 ? j : k;
    lo[a] = std::max(at - 1, 0);
    hi[a] = std::min(at + 1, n - 1);
    return (this->F(hi[0], hi[1], hi[2], c) - this->F(lo[0], lo[1], lo[2], c)) / (hi[a] - lo[a]);
  }
  /// Value (a = -1) or gradient component a at voxel P for direction p.
  double Filtered(const confocal::Vec3& p, const int P[3], int c, int a = -1) const
  {
    double sum = 0.0, weights = 0.0;
    for (int k = -this->N; k <= this->N; ++k)
    {
      for (int j = -this->N; j <= this->N; ++j)
      {
        for (int i = -this->N; i <= this->N; ++i)
        {
          const int q[3] = { P[0] + i, P[1] + j, P[2] + k };
          if (!this->Inside(q[0], q[1], q[2]))
          {
            continue;
          }
          const double w = this->Weight(p, i, j, k);
          sum +=
            w * (a < 0 ? this->F(q[0], q[1], q[2], c) : this->Difference(q[0], q[1], q[2], c, a));
          weights += w;
        }
      }
    }
    return sum / weights;
  }
};

/// The typed view and geometry of a test volume, as the filter builds them.
struct TestVolume
{
  confocal::rendering::VolumeView<unsigned char> View;
  confocal::rendering::VolumeGeometry Geometry;

  TestVolume(vtkImageData* image, double low, double high)
  {
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    this->View.Data = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
    this->View.Channels = scalars->GetNumberOfComponents();
    for (int a = 0; a < 3; ++a)
    {
      this->View.Dims[a] = dims[a];
    }
    this->View.Inc[0] = this->View.Channels;
    this->View.Inc[1] = this->View.Inc[0] * dims[0];
    this->View.Inc[2] = this->View.Inc[1] * dims[1];
    for (int c = 0; c < this->View.Channels; ++c)
    {
      this->View.Scales[c] = confocal::rendering::ValueScale::FromRange(low, high);
    }
    confocal::rendering::VolumeGeometry::Make(dims, image->GetOrigin(), image->GetSpacing(),
      image->GetDirectionMatrix()->GetData(), this->Geometry);
  }
};

void Camera(vtkConfocalRayCastFilter* filter, vtkImageData* volume, double dx, double dy, double dz,
  bool parallel, double distance = 4.0, int size = 24)
{
  double bounds[6];
  volume->GetBounds(bounds);
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double extent =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  filter->SetOutputSize(size, size);
  filter->SetFocalPoint(c[0], c[1], c[2]);
  filter->SetPosition(c[0] + distance * extent * dx / n, c[1] + distance * extent * dy / n,
    c[2] + distance * extent * dz / n);
  filter->SetViewUp(0.0, 1.0, 0.0);
  filter->SetViewAngle(20.0);
  filter->SetParallelScale(0.6 * extent);
  filter->SetParallelProjection(parallel);
}

struct Config
{
  int Mode, Traversal;
  bool Shade;
  int Opacity;
};

const Config Configs[] = {
  { vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, 0, false, 0 },
  { vtkConfocalRayCastFilter::SUM_INTENSITY, 1, false, 0 },
  { vtkConfocalRayCastFilter::AVERAGE_INTENSITY, 2, false, 0 },
  { vtkConfocalRayCastFilter::FIRST_INTENSITY, 0, false, 0 },
  { vtkConfocalRayCastFilter::FRONT_TO_BACK, 0, false, 0 },
  { vtkConfocalRayCastFilter::BACK_TO_FRONT, 1, true, 0 },
  { vtkConfocalRayCastFilter::FRONT_TO_BACK, 0, true, 0 },
  { vtkConfocalRayCastFilter::FRONT_TO_BACK, 2, true, 1 },
  { vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, 2, false, 0 },
  { vtkConfocalRayCastFilter::FIRST_INTENSITY, 1, false, 0 },
};

void Apply(vtkConfocalRayCastFilter* filter, const Config& c)
{
  filter->SetMode(c.Mode);
  filter->SetTraversal(c.Traversal);
  filter->SetShade(c.Shade);
  filter->SetOpacityModel(c.Opacity);
  filter->SetThreshold(c.Mode == vtkConfocalRayCastFilter::FIRST_INTENSITY ? 0.45 : 0.2);
  filter->SetValueRange(0.0, 255.0);
}

/// Largest |a - b| relative to max(1, max |b|).
double RelativeError(const std::vector<float>& a, const std::vector<float>& b)
{
  double largest = 1.0;
  for (float x : b)
  {
    largest = std::max(largest, static_cast<double>(std::abs(x)));
  }
  return MaxAbsDifference(a, b) / largest;
}

/// Samples of a traversal, in order.
struct Collector
{
  std::vector<confocal::rendering::VoxelSample> Samples;
  bool CanSkipBlock(int) const { return false; }
  bool CanSkipRegion(int) const { return false; }
  int SkipReach(int) const { return 0; }
  bool Visit(const confocal::rendering::VoxelSample& s)
  {
    this->Samples.push_back(s);
    return true;
  }
};
} // namespace

// The exact path's sample functions at single samples: every corner, face and interior voxel
// of two volumes (axis-aligned and rotated, anisotropic), random directions, n = 1..3, both
// units (voxel: the brute force measures distances between indices from the line M^-1 p).
TEST(ConfocalRayCastHanning, ExactSamplesMatchBruteForce)
{
  std::mt19937 random(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto volume = NoisyCells();
  for (const bool voxel : { false, true })
  {
    for (const double* rotation : { static_cast<const double*>(nullptr), Rotation })
    {
      volume->SetDirectionMatrix(rotation ? rotation : Identity);
      TestVolume setup(volume, 10.0, 240.0);
      Brute brute;
      brute.View = &setup.View;
      brute.Units(setup.Geometry.IndexToWorld, voxel);
      const confocal::filters::HanningMetric metric = confocal::filters::HanningMetric::Make(
        voxel ? confocal::filters::HanningUnits::Voxel : confocal::filters::HanningUnits::Physical,
        setup.Geometry.IndexToWorld, setup.Geometry.WorldToIndex);
      int interior = 0; // samples whose taps and their neighbours are all inside (no face tests)
      for (int trial = 0; trial < 30; ++trial)
      {
        const int n = 1 + trial % 3;
        brute.N = n;
        brute.R = (0.7 + 0.6 * n) * (voxel ? 1.0 : setup.Geometry.VoxelUnit);
        const confocal::Vec3 world(u(random), u(random), u(random));
        const confocal::Vec3 p = brute.Line(world);
        const int side = 2 * n + 1;
        std::vector<double> w(static_cast<std::size_t>(side * side * side));
        confocal::filters::HanningWindow(n, brute.R, metric, world.V, w.data());
        confocal::rendering::HanningTaps taps;
        taps.Build(n, w.data(), setup.View.Inc);
        const int* d = setup.View.Dims;
        const int P[3] = { trial % 3 == 0 ? 0
                                          : static_cast<int>((u(random) + 1) * 0.5 * (d[0] - 1)),
          trial % 4 == 0 ? d[1] - 1 : static_cast<int>((u(random) + 1) * 0.5 * (d[1] - 1)),
          trial % 5 < 2 ? trial % 2 * (d[2] - 1)
                        : static_cast<int>((u(random) + 1) * 0.5 * (d[2] - 1)) };
        interior += taps.Inside(d, P, 1);
        float values[confocal::rendering::MaxChannels];
        confocal::rendering::HanningVoxelValues(setup.View, taps, P, values);
        for (int c = 0; c < 2; ++c)
        {
          EXPECT_NEAR(values[c], brute.Filtered(p, P, c), 1e-6);
          const confocal::Vec3 g =
            confocal::rendering::HanningVoxelGradient(setup.View, taps, P, c);
          for (int a = 0; a < 3; ++a)
          {
            EXPECT_NEAR(g[a], brute.Filtered(p, P, c, a), 1e-6); // eq. 13 in float, as unfiltered
          }
        }
        // A trilinear sample: the blend of the eight filtered corners.
        const double position[3] = { P[0] * 0.9 + 0.3, P[1] * 0.8 + 0.45, P[2] * 0.7 + 0.2 };
        const confocal::rendering::TrilinearCell cell =
          confocal::rendering::LocateCell(d, position);
        confocal::rendering::HanningTrilinearValues(setup.View, taps, cell, values);
        for (int c = 0; c < 2; ++c)
        {
          double expected = 0.0;
          confocal::Vec3 gradient;
          for (int corner = 0; corner < 8; ++corner)
          {
            double weight = 1.0;
            int q[3];
            for (int a = 0; a < 3; ++a)
            {
              const bool high = corner >> a & 1;
              q[a] = high ? cell.I1[a] : cell.I0[a];
              weight *=
                high ? static_cast<double>(cell.W[a]) : 1.0 - static_cast<double>(cell.W[a]);
            }
            expected += weight * brute.Filtered(p, q, c);
            for (int a = 0; a < 3; ++a)
            {
              gradient[a] += weight * brute.Filtered(p, q, c, a);
            }
          }
          EXPECT_NEAR(values[c], expected, 2e-6);
          const confocal::Vec3 g =
            confocal::rendering::HanningTrilinearGradient(setup.View, taps, cell, c);
          for (int a = 0; a < 3; ++a)
          {
            EXPECT_NEAR(g[a], gradient[a], 1e-6);
          }
        }
      }
      // Both ways of summing were checked: the one without face tests and the other.
      EXPECT_GT(interior, 0);
      EXPECT_LT(interior, 30);
    }
  }
}

// Whole rays: SIP is the sum of the filtered samples times their lengths; each sample is eq.
// 14-16 with the ray's own direction (different per ray in central projection), in both units.
// With FilterInterpolation (the default) a voxel sample reads the filtered field at the ray's
// point nearest the voxel's centre (index space) along the coarse axis z (the stack's slices):
// the linear blend of the two filtered voxels around it; without, at the voxel itself. The
// rays' index-space points come from vtkImageData's own world-to-index transform.
TEST(ConfocalRayCastHanning, ExactRaysMatchBruteForce)
{
  auto volume = NoisyCells();
  volume->SetDirectionMatrix(Rotation);
  TestVolume setup(volume, 0.0, 255.0);
  Brute brute;
  brute.View = &setup.View;
  brute.N = 2;
  const int nz = setup.View.Dims[2];
  for (const bool voxel : { false, true })
  {
    brute.Units(setup.Geometry.IndexToWorld, voxel);
    brute.R = 2.5 * (voxel ? 1.0 : setup.Geometry.VoxelUnit);
    for (const bool interpolate : { true, false })
    {
      for (const bool parallel : { true, false })
      {
        for (const int traversal : { 0, 1 })
        {
          vtkNew<vtkConfocalRayCastFilter> filter;
          Camera(filter, volume, 0.3, -0.5, 1.0, parallel, 3.0, 9);
          filter->SetModeToSumIntensity();
          filter->SetTraversal(traversal);
          filter->SetValueRange(0.0, 255.0);
          filter->SetNeighbourhoodSize(2);
          filter->SetActivityRadius(2.5);
          filter->SetFilterUnits(voxel ? vtkConfocalRayCastFilter::VOXEL_UNITS
                                       : vtkConfocalRayCastFilter::PHYSICAL_UNITS);
          filter->SetFilterInterpolation(interpolate);
          filter->SetFilterMethodToExact();
          const Image image = Render(filter, volume);
          ASSERT_TRUE(image.Ok);
          // The rays, as the filter makes them.
          confocal::rendering::ViewParameters view;
          view.Position = confocal::Vec3(filter->GetPosition());
          view.FocalPoint = confocal::Vec3(filter->GetFocalPoint());
          view.ViewUp = confocal::Vec3(filter->GetViewUp());
          view.ViewAngle = filter->GetViewAngle();
          view.ParallelScale = filter->GetParallelScale();
          view.ParallelProjection = parallel;
          const confocal::rendering::RayCamera camera(view, 9, 9);
          confocal::rendering::RenderSettings settings;
          const confocal::rendering::RayCaster<unsigned char> caster(
            setup.View, setup.Geometry, camera, settings, nullptr);
          int rays = 0;
          for (int j = 0; j < 9; ++j)
          {
            for (int i = 0; i < 9; ++i)
            {
              confocal::Vec3 origin, direction;
              confocal::rendering::IndexRay ray;
              Collector samples;
              if (caster.PixelRay(i, j, origin, direction, ray))
              {
                if (traversal == 0)
                {
                  confocal::rendering::BresenhamTraversal t;
                  t.Setup(ray, setup.View.Dims);
                  t.Walk(samples, nullptr);
                }
                else
                {
                  confocal::rendering::ExactTraversal t;
                  t.Setup(ray, setup.View.Dims);
                  t.Walk(samples, nullptr);
                }
              }
              // The ray in index space.
              double o[3], e[3],
                x[3] = { origin[0] + direction[0], origin[1] + direction[1],
                  origin[2] + direction[2] };
              volume->TransformPhysicalPointToContinuousIndex(origin.V, o);
              volume->TransformPhysicalPointToContinuousIndex(x, e);
              const double d[3] = { e[0] - o[0], e[1] - o[1], e[2] - o[2] };
              const confocal::Vec3 line = brute.Line(direction);
              for (int c = 0; c < 2; ++c)
              {
                double expected = 0.0;
                for (const confocal::rendering::VoxelSample& s : samples.Samples)
                {
                  double value = brute.Filtered(line, s.Index, c);
                  if (interpolate)
                  {
                    const double t = ((s.Index[0] - o[0]) * d[0] + (s.Index[1] - o[1]) * d[1] +
                                       (s.Index[2] - o[2]) * d[2]) /
                      (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    const double z = std::min(std::max(o[2] + t * d[2], 0.0), nz - 1.0);
                    const int k0 = std::min(static_cast<int>(std::floor(z)), nz - 1);
                    const int k1 = std::min(k0 + 1, nz - 1);
                    const int p0[3] = { s.Index[0], s.Index[1], k0 },
                              p1[3] = { s.Index[0], s.Index[1], k1 };
                    value = (1.0 - (z - k0)) * brute.Filtered(line, p0, c) +
                      (z - k0) * brute.Filtered(line, p1, c);
                  }
                  expected += value * s.Length;
                }
                EXPECT_NEAR(image.I(i, j, c), expected, 1e-5 * std::max(1.0, expected))
                  << "voxel " << voxel << " interpolate " << interpolate << " parallel " << parallel
                  << " traversal " << traversal;
              }
              rays += !samples.Samples.empty();
            }
          }
          EXPECT_GT(rays, 20);
        }
      }
    }
  }
}

// Parallel projection: the fast path is the exact path up to float rounding, for every
// traversal, the modes, shading (normals: central differences of F inside, the filtered shell
// components within n of the faces), two channels, anisotropic spacing, a rotated volume, both
// units, voxel samples read at the ray's points (the default FilterInterpolation).
TEST(ConfocalRayCastHanning, FastEqualsExactInParallel)
{
  auto volume = NoisyCells();
  const double views[3][3] = { { 0.4, -0.3, 1.0 }, { 0.0, 0.0, 1.0 }, { -1.0, 0.2, 0.1 } };
  int index = 0;
  for (const double* rotation : { static_cast<const double*>(nullptr), Rotation })
  {
    if (rotation)
    {
      volume->SetDirectionMatrix(rotation);
    }
    for (const auto& v : views)
    {
      if (rotation && v[2] != 1.0)
      {
        continue; // the rotated volume from one oblique view
      }
      for (const Config& config : Configs)
      {
        const int n = ++index % 2 || config.Traversal == 2 ? 1 : 3; // trilinear exact: 8 corners
        vtkNew<vtkConfocalRayCastFilter> filter;
        Camera(filter, volume, v[0], v[1], v[2], true);
        Apply(filter, config);
        filter->SetNeighbourhoodSize(n);
        filter->SetActivityRadius(n + 0.5);
        filter->SetFilterUnits(index % 4 < 2 ? vtkConfocalRayCastFilter::PHYSICAL_UNITS
                                             : vtkConfocalRayCastFilter::VOXEL_UNITS);
        filter->SetFilterMethodToExact();
        const Image exact = Render(filter, volume);
        filter->SetFilterMethodToFast();
        const Image fast = Render(filter, volume);
        ASSERT_TRUE(exact.Ok && fast.Ok);
        const double tolerance = config.Shade ? 2e-4 : 2e-5;
        EXPECT_LT(RelativeError(fast.Intensity, exact.Intensity), tolerance)
          << "mode " << config.Mode << " traversal " << config.Traversal << " shade "
          << config.Shade << " n " << n << " units " << filter->GetFilterUnitsAsString() << " view "
          << v[0] << " " << v[1] << " " << v[2];
        EXPECT_LT(RelativeError(fast.Rgba, exact.Rgba), tolerance);
        EXPECT_EQ(filter->GetFastErrorBound(), 0.0);
      }
    }
  }
}

// The fast path renders exactly vtkHanningLineFilter's volume: filtering with the standalone
// filter along the view direction, then rendering unfiltered, gives the same bits, in both
// units (voxel samples read at the voxels, FilterInterpolation off: what a pre-filtered volume
// rendered unfiltered does; trilinear samples interpolate either way).
TEST(ConfocalRayCastHanning, FastPathIsTheLineFilterVolume)
{
  auto volume = NoisyCells();
  volume->SetDirectionMatrix(Rotation);
  const double v[3] = { 0.4, -0.3, 1.0 };
  for (const int units :
    { vtkConfocalRayCastFilter::PHYSICAL_UNITS, vtkConfocalRayCastFilter::VOXEL_UNITS })
  {
    for (const Config& config : Configs)
    {
      if (config.Shade)
      {
        continue; // normals differ within n of the faces (by design: eq. 16 there)
      }
      vtkNew<vtkConfocalRayCastFilter> filter;
      Camera(filter, volume, v[0], v[1], v[2], true);
      Apply(filter, config);
      filter->SetFilterMethodToFast(); // (the automatic choice would sum exactly at 24 x 24)
      filter->SetNeighbourhoodSize(3);
      filter->SetActivityRadius(3.0);
      filter->SetFilterUnits(units);
      filter->FilterInterpolationOff();
      const Image fast = Render(filter, volume);

      vtkNew<vtkHanningLineFilter> line;
      const double* eye = filter->GetPosition();
      const double* focus = filter->GetFocalPoint();
      line->SetDirection(focus[0] - eye[0], focus[1] - eye[1], focus[2] - eye[2]);
      line->SetNeighbourhoodSize(3);
      line->SetActivityRadius(3.0);
      line->SetUnits(units);
      line->SetValueRange(0.0, 255.0);
      line->SetInputData(volume);
      line->Update();
      vtkNew<vtkConfocalRayCastFilter> plain;
      Camera(plain, volume, v[0], v[1], v[2], true);
      Apply(plain, config);
      plain->SetValueRange(0.0, 1.0);
      const Image reference = Render(plain, line->GetOutput());
      ASSERT_TRUE(fast.Ok && reference.Ok);
      EXPECT_TRUE(fast == reference)
        << "mode " << config.Mode << " traversal " << config.Traversal << " units " << units << ": "
        << MaxAbsDifference(fast.Intensity, reference.Intensity);
    }
  }
}

// Central projection: bricks filtered with the direction from the eye to their centre; the
// error stays within the bound the filter reports (MIP and AIP are means and maxima of samples,
// so a bound on the samples bounds them). With the camera inside the volume the bound is
// vacuous next to the eye, and the error is held to what was measured.
TEST(ConfocalRayCastHanning, FastCentralWithinItsBound)
{
  auto volume = NoisyCells();
  // Far: whole bricks; near: sub-bricks and exact bricks; near with a tolerance that no 2^3
  // sub-brick meets: the loose boxes down to single voxels (BoxPasses), where the exact path
  // used to be; inside: exact bricks within two voxel diagonals of the eye, loose boxes beyond.
  const double distances[4][2] = { { 10.0, 2.0 }, { 3.0, 5.0 }, { 3.0, 0.1 }, { 0.0, 15.0 } };
  int approximated = 0;
  for (const auto& setting : distances)
  {
    const double distance = setting[0];
    for (const int mode :
      { vtkConfocalRayCastFilter::MAXIMUM_INTENSITY, vtkConfocalRayCastFilter::AVERAGE_INTENSITY })
    {
      for (const int traversal : { 0, 2 })
      {
        vtkNew<vtkConfocalRayCastFilter> filter;
        Camera(filter, volume, 0.3, 0.2, 1.0, false, distance);
        if (distance == 0.0)
        {
          filter->SetPosition(6.0, 5.0, 4.0); // inside, looking at the centre
          filter->SetViewAngle(70.0);
        }
        filter->SetMode(mode);
        filter->SetTraversal(traversal);
        filter->SetValueRange(0.0, 255.0);
        filter->SetNeighbourhoodSize(3);
        filter->SetActivityRadius(3.0);
        // Voxel units for AIP: the bound then widens the angle by the metric's stretch.
        filter->SetFilterUnits(mode == vtkConfocalRayCastFilter::AVERAGE_INTENSITY
            ? vtkConfocalRayCastFilter::VOXEL_UNITS
            : vtkConfocalRayCastFilter::PHYSICAL_UNITS);
        filter->SetFastAngularTolerance(setting[1]);
        filter->SetFilterMethodToExact();
        const Image exact = Render(filter, volume);
        filter->SetFilterMethodToFast();
        const Image fast = Render(filter, volume);
        ASSERT_TRUE(exact.Ok && fast.Ok);
        // Bricks either approximated (bound > 0) or all exact (bound 0: rounding only).
        const double bound = filter->GetFastErrorBound();
        EXPECT_LE(bound, 1.0);
        approximated += bound > 0.0;
        const double error = MaxAbsDifference(fast.Intensity, exact.Intensity);
        EXPECT_LE(error, bound + 1e-5)
          << "distance " << distance << " mode " << mode << " traversal " << traversal;
        // The bound is a worst case over all data in [0, 1] (HanningDirectionErrorBound, tight
        // within 8x on the worst data: HanningKernel.DirectionErrorBoundHolds). On these noisy
        // cells the error is far below it (measured: bound / error 80-120 for MIP, 110-840 for
        // AIP): the test holds it to 1500x, so that a bound grown vacuous, or an approximation
        // that no longer errs at all, fails.
        if (bound > 0.0)
        {
          EXPECT_GT(error, 0.0) << "approximated bricks, yet the exact image";
          EXPECT_LE(bound, 1500.0 * error)
            << "distance " << distance << " mode " << mode << " traversal " << traversal;
        }
        EXPECT_EQ(filter->GetFilterMethodUsed(), vtkConfocalRayCastFilter::FAST_FILTER);
        if (distance == 0.0)
        {
          // The eye inside: next to it the rays through a voxel spread over more than the
          // worst case can bear (the bound is 1, vacuous). Measured: RMS 0.26-0.65 % of the
          // exact image's, the largest 0.007-0.03 of the value range.
          EXPECT_LE(RelativeRms(fast.Intensity, exact.Intensity), 0.01)
            << "mode " << mode << " traversal " << traversal;
          EXPECT_LE(error, 0.05) << "mode " << mode << " traversal " << traversal;
        }
        if (setting[1] < 1.0)
        {
          // (The eye is 3 volume sizes away: no voxel is within Reach of it, no brick exact.)
          EXPECT_GT(bound, 0.0);
          EXPECT_GT(filter->GetNumberOfFilteredBricks(), 0);
        }
      }
    }
  }
  EXPECT_GE(approximated, 8);
}

// The eye inside, the pictures that classify samples by a threshold (compositing with the
// transparency model, FIP) and shade them with a light away from the eye (two-sided lighting):
// the fast path's small errors next to the eye would move samples across the threshold and
// turn normals round; the samples near the threshold and the normals near the silhouette or
// the eye take the exact path, so the pictures stay close to the exact ones (measured: RMS
// 0.005 % FIP, 0.14 % BtF, 0.21 % FtB, 0.02 % with a transfer function, of the exact
// picture's; FIP 4.2 % with a fixed margin of 1/255 around the threshold), and do not depend on
// the number of threads.
TEST(ConfocalRayCastHanning, FastInsideFollowsExact)
{
  auto volume = NoisyCells();
  for (const int index : { 3, 5, 6, 7 })
  {
    vtkNew<vtkConfocalRayCastFilter> filter;
    Camera(filter, volume, 0.3, 0.2, 1.0, false, 0.0, 40);
    filter->SetPosition(6.0, 5.0, 4.0); // inside, looking at the centre
    filter->SetViewAngle(70.0);
    Apply(filter, Configs[index]);
    if (index == 3)
    {
      filter->SetThreshold(0.6); // (FIP: beyond the exact bricks around the eye)
    }
    filter->AddDirectionalLight(1.0, 1.0, 1.0, 1.0);
    filter->SetNeighbourhoodSize(3);
    filter->SetActivityRadius(3.0);
    filter->SetFilterMethodToExact();
    const Image exact = Render(filter, volume);
    filter->SetFilterMethodToFast();
    Image fast[2];
    const int threads[2] = { 1, 2 };
    for (int t = 0; t < 2; ++t)
    {
      filter->ReleaseFilteredVolume();
      vtkSMPTools::LocalScope(
        vtkSMPTools::Config{ threads[t] }, [&]() { fast[t] = Render(filter, volume); });
    }
    ASSERT_TRUE(exact.Ok && fast[0].Ok && fast[1].Ok);
    EXPECT_GT(filter->GetNumberOfFilteredBricks(), 0);
    const double rms = RelativeRms(fast[0].Intensity, exact.Intensity);
    std::cout << "the eye inside, config " << index << ": RMS " << rms << " of exact\n";
    EXPECT_GT(rms, 0.0) << "config " << index;
    EXPECT_LE(rms, 0.004) << "config " << index;
    EXPECT_TRUE(fast[0] == fast[1]) << "config " << index;
  }
}

// AUTOMATIC_FILTER takes the exact path where its estimate says the exact sums cost less than
// filtering the blocks the rays reach (a small picture), the fast one otherwise (a large one, or
// a filtered volume that serves as it is), says which (GetFilterMethodUsed) and gives that
// method's picture bit for bit.
TEST(ConfocalRayCastHanning, AutomaticTakesTheCheaperPathAndSaysWhich)
{
  auto volume = NoisyCells();
  vtkNew<vtkConfocalRayCastFilter> filter;
  Apply(filter, Configs[5]); // (BtF, exact traversal, shaded)
  filter->SetNeighbourhoodSize(3);
  filter->SetActivityRadius(3.0);
  struct Case
  {
    int Size;
    int Expected;
  };
  for (const Case k : { Case{ 12, vtkConfocalRayCastFilter::EXACT_FILTER },
         Case{ 160, vtkConfocalRayCastFilter::FAST_FILTER } })
  {
    Camera(filter, volume, 0.3, 0.2, 1.0, false, 2.5, k.Size);
    filter->ReleaseFilteredVolume();
    filter->SetFilterMethodToAutomatic();
    const Image automatic = Render(filter, volume);
    double samples = 0.0, voxels = 0.0;
    filter->GetLastFilterWork(samples, voxels);
    EXPECT_EQ(filter->GetFilterMethodUsed(), k.Expected) << k.Size;
    EXPECT_GT(samples, 0.0);
    EXPECT_GT(voxels, 0.0);
    std::cout << k.Size << " x " << k.Size << ": " << samples << " samples, " << voxels
              << " voxels: " << filter->GetFilterMethodUsed() << "\n";
    filter->ReleaseFilteredVolume();
    filter->SetFilterMethod(k.Expected);
    const Image chosen = Render(filter, volume);
    ASSERT_TRUE(automatic.Ok && chosen.Ok);
    EXPECT_TRUE(automatic == chosen) << k.Size << ": the picture of the method used";
  }
  // The filtered volume of the large picture serves the small one at the same camera: fast,
  // with nothing weighed.
  filter->SetFilterMethodToAutomatic();
  Camera(filter, volume, 0.3, 0.2, 1.0, false, 2.5, 12);
  const Image kept = Render(filter, volume);
  ASSERT_TRUE(kept.Ok);
  double samples = 1.0, voxels = 1.0;
  filter->GetLastFilterWork(samples, voxels);
  EXPECT_EQ(filter->GetFilterMethodUsed(), vtkConfocalRayCastFilter::FAST_FILTER);
  EXPECT_EQ(samples, 0.0);
  EXPECT_EQ(voxels, 0.0);
}

TEST(ConfocalRayCastHanning, ConstantVolumeIsUnchanged)
{
  const int dims[3] = { 20, 18, 9 };
  const double spacing[3] = { 1.0, 1.0, 2.0 };
  auto volume =
    MakeVolume<unsigned char>(dims, spacing, Zero, 1, [](int, int, int, int) { return 100; });
  for (const bool parallel : { true, false })
  {
    for (const int mode : { vtkConfocalRayCastFilter::MAXIMUM_INTENSITY,
           vtkConfocalRayCastFilter::AVERAGE_INTENSITY, vtkConfocalRayCastFilter::FRONT_TO_BACK })
    {
      for (const int traversal : { 0, 1, 2 })
      {
        vtkNew<vtkConfocalRayCastFilter> filter;
        Camera(filter, volume, 0.5, 0.4, 1.0, parallel);
        filter->SetMode(mode);
        filter->SetTraversal(traversal);
        filter->SetValueRange(0.0, 255.0);
        const Image plain = Render(filter, volume);
        filter->SetNeighbourhoodSize(3);
        for (const int method : { 0, 1 })
        {
          filter->SetFilterMethod(method);
          const Image filtered = Render(filter, volume);
          ASSERT_TRUE(plain.Ok && filtered.Ok);
          EXPECT_LT(MaxAbsDifference(filtered.Intensity, plain.Intensity), 1e-5)
            << parallel << " " << mode << " " << traversal << " " << method;
        }
      }
    }
  }
}

// r_max = 0: every weight vanishes; the result is defined as the unfiltered sample (no NaN).
TEST(ConfocalRayCastHanning, ZeroRadiusIsUnfiltered)
{
  auto volume = NoisyCells();
  for (const Config& config : Configs)
  {
    vtkNew<vtkConfocalRayCastFilter> filter;
    Camera(filter, volume, 0.4, -0.3, 1.0, config.Traversal != 1);
    Apply(filter, config);
    const Image plain = Render(filter, volume);
    ASSERT_TRUE(plain.Ok);
    filter->SetNeighbourhoodSize(3);
    filter->SetActivityRadius(0.0);
    for (const int method : { 0, 1 })
    {
      filter->SetFilterMethod(method);
      const Image filtered = Render(filter, volume);
      ASSERT_TRUE(filtered.Ok);
      EXPECT_TRUE(AllFinite(filtered.Intensity) && AllFinite(filtered.Rgba));
      EXPECT_TRUE(filtered == plain);
    }
  }
  // The kernel on its own: zero weights give the voxel's own values and gradient.
  TestVolume setup(volume, 0.0, 255.0);
  std::vector<double> w(343, 0.0);
  confocal::rendering::HanningTaps taps;
  taps.Build(3, w.data(), setup.View.Inc);
  EXPECT_TRUE(taps.Taps.empty());
  const int P[3] = { 3, 4, 5 };
  float filtered[confocal::rendering::MaxChannels], plain[confocal::rendering::MaxChannels];
  confocal::rendering::HanningVoxelValues(setup.View, taps, P, filtered);
  confocal::rendering::VoxelValues(setup.View, P, plain);
  EXPECT_EQ(filtered[0], plain[0]);
  EXPECT_EQ(filtered[1], plain[1]);
  const confocal::Vec3 g = confocal::rendering::HanningVoxelGradient(setup.View, taps, P, 1);
  const confocal::Vec3 h = confocal::rendering::VoxelGradient(setup.View, 3, 4, 5, 1);
  EXPECT_TRUE(g[0] == h[0] && g[1] == h[1] && g[2] == h[2]);
}

TEST(ConfocalRayCastHanning, ThreadsDoNotChangeTheImage)
{
  auto volume = NoisyCells();
  for (const bool parallel : { true, false })
  {
    for (const int method : { 0, 1 })
    {
      vtkNew<vtkConfocalRayCastFilter> filter;
      Camera(filter, volume, 0.4, -0.3, 1.0, parallel, 3.0, 40);
      Apply(filter, Configs[6]); // shaded front to back
      filter->SetNeighbourhoodSize(2);
      filter->SetFilterMethod(method);
      Image images[3];
      const int threads[3] = { 1, 2, 8 };
      for (int t = 0; t < 3; ++t)
      {
        filter->ReleaseFilteredVolume();
        vtkSMPTools::LocalScope(
          vtkSMPTools::Config{ threads[t] }, [&]() { images[t] = Render(filter, volume); });
        ASSERT_TRUE(images[t].Ok);
      }
      EXPECT_TRUE(images[0] == images[1]);
      EXPECT_TRUE(images[0] == images[2]);
    }
  }
}

// Empty-space skipping over blocks widened by n (and by the rounding margin) changes nothing:
// isolated bright voxels next to block boundaries, whose filtered values spill into blocks
// that are empty on their own.
TEST(ConfocalRayCastHanning, SkippingChangesNothing)
{
  const int dims[3] = { 33, 30, 20 };
  const double spacing[3] = { 1.0, 1.0, 1.5 };
  auto volume = MakeVolume<unsigned char>(dims, spacing, Zero, 1,
    [](int i, int j, int k, int)
    {
      const bool spot = (i == 7 && j == 8 && k == 8) || (i == 16 && j == 15 && k == 7) ||
        (i == 24 && j == 23 && k == 16) || (i == 8 && j == 24 && k == 15);
      return spot ? 255 : 0;
    });
  for (const bool parallel : { true, false })
  {
    for (const Config& config : Configs)
    {
      for (const int method : { 0, 1 })
      {
        if (!parallel && method == 0 && config.Traversal != 0)
        {
          continue; // the exact path in central projection: Bresenham is enough
        }
        vtkNew<vtkConfocalRayCastFilter> filter;
        Camera(filter, volume, 0.4, -0.3, 1.0, parallel, 3.0, 24);
        Apply(filter, config);
        filter->SetThreshold(0.01);
        filter->SetNeighbourhoodSize(3);
        filter->SetFilterMethod(method);
        const Image skipped = Render(filter, volume);
        filter->EmptySpaceSkippingOff();
        const Image full = Render(filter, volume);
        ASSERT_TRUE(skipped.Ok && full.Ok);
        EXPECT_TRUE(skipped == full)
          << parallel << " " << config.Mode << " " << config.Traversal << " " << method;
        double largest = 0.0;
        for (float x : full.Intensity)
        {
          largest = std::max(largest, static_cast<double>(x));
        }
        EXPECT_GT(largest, 0.0);
        if (parallel && method == 1 && !config.Shade && config.Traversal != 2)
        {
          // Only what the scene needs: read at the voxels, the blocks within n of a spot (at
          // most 8 per spot), not the 60 of the volume; read at the ray's points (blocks
          // within n + 1), also the bricks of the slices next to the visited voxels along z
          // (at most twice as many).
          filter->EmptySpaceSkippingOn();
          filter->FilterInterpolationOff();
          filter->ReleaseFilteredVolume();
          Render(filter, volume);
          EXPECT_LE(filter->GetNumberOfFilteredBricks(), 32);
          EXPECT_GT(filter->GetNumberOfFilteredBricks(), 0);
          filter->FilterInterpolationOn();
          filter->ReleaseFilteredVolume();
          Render(filter, volume);
          EXPECT_LE(filter->GetNumberOfFilteredBricks(), 64);
          EXPECT_GT(filter->GetNumberOfFilteredBricks(), 0);
        }
      }
    }
  }
}

// The cache: the filtered volume follows the direction, the input and the value range; a
// re-rendering reuses it; it holds only the shown channels and normal components only when
// shading.
TEST(ConfocalRayCastHanning, CacheFollowsWhatItDependsOn)
{
  auto volume = NoisyCells();
  auto fresh = [&](vtkConfocalRayCastFilter* like)
  {
    vtkNew<vtkConfocalRayCastFilter> other;
    other->SetOutputSize(like->GetOutputSize());
    other->SetPosition(like->GetPosition());
    other->SetFocalPoint(like->GetFocalPoint());
    other->SetViewUp(like->GetViewUp());
    other->SetParallelScale(like->GetParallelScale());
    other->SetParallelProjection(like->GetParallelProjection());
    other->SetViewAngle(like->GetViewAngle());
    other->SetMode(like->GetMode());
    other->SetShade(like->GetShade());
    other->SetThreshold(like->GetThreshold());
    other->SetValueRange(like->GetValueRange());
    other->SetNeighbourhoodSize(like->GetNeighbourhoodSize());
    other->SetActivityRadius(like->GetActivityRadius());
    other->SetFilterMethod(like->GetFilterMethod());
    return Render(other, volume);
  };
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetFilterMethodToFast(); // (the cache under test is the fast path's)
  Camera(filter, volume, 0.4, -0.3, 1.0, true);
  filter->SetModeToFrontToBack();
  filter->SetThreshold(0.3);
  filter->SetNeighbourhoodSize(2);
  EXPECT_EQ(filter->GetFilteredVolumeBytes(), 0);
  const Image first = Render(filter, volume);
  const vtkIdType bytes = filter->GetFilteredVolumeBytes();
  const int bricks = filter->GetNumberOfFilteredBricks();
  EXPECT_GT(bricks, 0);
  EXPECT_TRUE(Render(filter, volume) == first);
  EXPECT_EQ(filter->GetFilteredVolumeBytes(), bytes);

  filter->ShadeOn(); // adds shell components to the same bricks (and their neighbours)
  EXPECT_TRUE(Render(filter, volume) == fresh(filter));
  EXPECT_GT(filter->GetFilteredVolumeBytes(), bytes);

  Camera(filter, volume, -0.2, 0.5, 1.0, true);
  EXPECT_TRUE(Render(filter, volume) == fresh(filter));
  filter->SetValueRange(0.0, 200.0);
  EXPECT_TRUE(Render(filter, volume) == fresh(filter));
  filter->SetActivityRadius(1.5);
  EXPECT_TRUE(Render(filter, volume) == fresh(filter));
  auto* voxels =
    static_cast<unsigned char*>(volume->GetPointData()->GetScalars()->GetVoidPointer(0));
  for (int i = 0; i < 3000; ++i)
  {
    voxels[i] = 255;
  }
  volume->GetPointData()->GetScalars()->Modified();
  EXPECT_TRUE(Render(filter, volume) == fresh(filter));

  filter->ReleaseFilteredVolume();
  EXPECT_EQ(filter->GetFilteredVolumeBytes(), 0);
  EXPECT_EQ(filter->GetNumberOfFilteredBricks(), 0);

  // A channel that cannot contribute (dark everywhere) is not stored, and reading it
  // unfiltered changes nothing.
  const int dims[3] = { 30, 26, 12 };
  auto twoChannels = NoisyCells(2, dims);
  auto* v2 =
    static_cast<unsigned char*>(twoChannels->GetPointData()->GetScalars()->GetVoidPointer(0));
  for (int i = 1; i < dims[0] * dims[1] * dims[2] * 2; i += 2)
  {
    v2[i] = static_cast<unsigned char>(v2[i] / 8);
  }
  vtkNew<vtkConfocalRayCastFilter> shown;
  shown->SetFilterMethodToFast();
  Camera(shown, twoChannels, 0.4, -0.3, 1.0, true);
  shown->SetModeToFrontToBack();
  shown->SetValueRange(0.0, 255.0);
  shown->SetThreshold(0.5);
  shown->SetNeighbourhoodSize(2);
  const Image fast = Render(shown, twoChannels);
  const vtkIdType oneChannel = shown->GetFilteredVolumeBytes();
  const int shownBricks = shown->GetNumberOfFilteredBricks();
  EXPECT_GT(shownBricks, 0);
  const int blocks = 4 * 4 * 2;
  EXPECT_LE(oneChannel,
    static_cast<vtkIdType>(shownBricks) * 512 * 4 +
      blocks * static_cast<vtkIdType>(4 * sizeof(void*) + 2));
  shown->SetFilterMethodToExact();
  const Image exact = Render(shown, twoChannels);
  EXPECT_LT(MaxAbsDifference(fast.Intensity, exact.Intensity), 2e-5);
}

// A memory limit smaller than the bricks the rays reach frees bricks between bands of rows and
// filters them again when a later band needs them: the same bits as without a limit (any
// number of threads, parallel and central, shaded), and at most the limit held afterwards.
TEST(ConfocalRayCastHanning, MemoryLimitFreesBricksNotPixels)
{
  const int dims[3] = { 64, 56, 20 };
  auto volume = NoisyCells(2, dims);
  const vtkIdType bookkeeping = 8 * 7 * 3 * static_cast<vtkIdType>(4 * sizeof(void*) + 2);
  for (const bool parallel : { true, false })
  {
    vtkNew<vtkConfocalRayCastFilter> filter;
    filter->SetFilterMethodToFast();
    Camera(filter, volume, 0.4, -0.7, 1.0, parallel, 3.0, 64); // 4 bands of 16 rows
    Apply(filter, Configs[6]);                                 // shaded front to back
    filter->SetNeighbourhoodSize(2);
    filter->SetFilteredVolumeMemoryLimit(0.0);
    const Image unlimited = Render(filter, volume);
    ASSERT_TRUE(unlimited.Ok);
    const vtkIdType all = filter->GetFilteredVolumeBytes() - bookkeeping;
    EXPECT_EQ(filter->GetNumberOfFreedFilteredBricks(), 0);
    ASSERT_GT(all, 4 * 2 * 512 * 4 * 8); // more than a few bricks: the limit has work to do

    const double limit = static_cast<double>(all) / 4.0; // bytes
    filter->SetFilteredVolumeMemoryLimit(limit / 1048576.0);
    for (const int threads : { 1, 2, 8 })
    {
      filter->ReleaseFilteredVolume();
      Image limited;
      vtkSMPTools::LocalScope(
        vtkSMPTools::Config{ threads }, [&]() { limited = Render(filter, volume); });
      EXPECT_TRUE(limited == unlimited) << "parallel " << parallel << ", threads " << threads;
      EXPECT_GT(filter->GetNumberOfFreedFilteredBricks(), 0);
      EXPECT_LE(filter->GetFilteredVolumeBytes() - bookkeeping, static_cast<vtkIdType>(limit));
    }
    // Again with what the last rendering kept, and once more with no limit.
    EXPECT_TRUE(Render(filter, volume) == unlimited);
    filter->SetFilteredVolumeMemoryLimit(0.0);
    EXPECT_TRUE(Render(filter, volume) == unlimited);
    EXPECT_EQ(filter->GetFilteredVolumeBytes() - bookkeeping, all);
  }
}

TEST(ConfocalRayCastHanning, PropertiesAndPrintSelf)
{
  vtkNew<vtkConfocalRayCastFilter> filter;
  EXPECT_EQ(filter->GetNeighbourhoodSize(), 0);
  EXPECT_EQ(filter->GetActivityRadius(), 3.0);
  EXPECT_EQ(filter->GetFilterMethod(), vtkConfocalRayCastFilter::AUTOMATIC_FILTER);
  EXPECT_STREQ(filter->GetFilterMethodAsString(), "Automatic");
  filter->SetFilterMethodToFast();
  EXPECT_STREQ(filter->GetFilterMethodAsString(), "Fast");
  filter->SetFilterMethodToExact();
  EXPECT_STREQ(filter->GetFilterMethodAsString(), "Exact");
  filter->SetFilterMethod(7);
  EXPECT_EQ(filter->GetFilterMethod(), vtkConfocalRayCastFilter::AUTOMATIC_FILTER);
  filter->SetFilterMethodToExact();
  filter->SetNeighbourhoodSize(20);
  EXPECT_EQ(filter->GetNeighbourhoodSize(), 8);
  filter->SetActivityRadius(-1.0);
  EXPECT_EQ(filter->GetActivityRadius(), 0.0);
  EXPECT_EQ(filter->GetFastAngularTolerance(), 0.5);
  filter->SetFastAngularTolerance(90.0);
  EXPECT_EQ(filter->GetFastAngularTolerance(), 45.0);
  EXPECT_EQ(filter->GetFilterUnits(), vtkConfocalRayCastFilter::PHYSICAL_UNITS);
  EXPECT_STREQ(filter->GetFilterUnitsAsString(), "Physical");
  filter->SetFilterUnitsToVoxel();
  EXPECT_STREQ(filter->GetFilterUnitsAsString(), "Voxel");
  filter->SetFilterUnits(-3);
  EXPECT_EQ(filter->GetFilterUnits(), vtkConfocalRayCastFilter::PHYSICAL_UNITS);
  filter->SetFilterUnits(5);
  EXPECT_EQ(filter->GetFilterUnits(), vtkConfocalRayCastFilter::VOXEL_UNITS);
  EXPECT_EQ(filter->GetFilterInterpolation(), 1);
  filter->FilterInterpolationOff();
  EXPECT_EQ(filter->GetFilteredVolumeMemoryLimit(), 256.0);
  filter->SetFilteredVolumeMemoryLimit(-1.0);
  EXPECT_EQ(filter->GetFilteredVolumeMemoryLimit(), 0.0);
  std::ostringstream os;
  filter->Print(os);
  for (const char* name :
    { "NeighbourhoodSize", "ActivityRadius", "FilterMethod: Exact", "FastAngularTolerance",
      "FilterUnits: Voxel", "FilterInterpolation: 0", "FilteredVolumeMemoryLimit: 0 MiB" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

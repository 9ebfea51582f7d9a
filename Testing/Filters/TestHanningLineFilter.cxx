// vtkHanningLineFilter and its kernel (confocalHanningFilter.h) against eq. 14-16 evaluated by
// brute force in this file: the distance of a neighbour from the line by projection
// (d^2 = |v|^2 - (v . p)^2, not the cross product of the kernel), the Hanning window written
// out, the weighted mean over the neighbours inside the volume in double.
#include "confocalHanningFilter.h"
#include "vtkHanningLineFilter.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// A volume of dims points, spacing, direction matrix (row-major, may be null), nc channels
/// of type T with value f(i, j, k, c).
template <typename T>
vtkSmartPointer<vtkImageData> MakeVolume(const int dims[3], const double spacing[3],
  const double* direction, int nc, const std::function<double(int, int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(1.0, -2.0, 3.0);
  if (direction)
  {
    image->SetDirectionMatrix(direction);
  }
  auto scalars = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  scalars->SetName("Intensity");
  scalars->SetNumberOfComponents(nc);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  T* p = scalars->GetPointer(0);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        for (int c = 0; c < nc; ++c)
        {
          *p++ = static_cast<T>(f(i, j, k, c));
        }
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// The brute force of eq. 14-16 on a volume given by its (mapped) values.
struct BruteForce
{
  int Dims[3];
  double M[3][3]; // index to world
  double P[3];    // unit line direction, world
  double R;       // radius, world
  int N;
  std::function<double(int, int, int)> F;

  double Weight(int i, int j, int k) const
  {
    double v[3], vv = 0.0, vp = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      v[r] = this->M[r][0] * i + this->M[r][1] * j + this->M[r][2] * k;
      vv += v[r] * v[r];
      vp += v[r] * this->P[r];
    }
    const double d = std::sqrt(std::max(vv - vp * vp, 0.0));
    return d < this->R ? 0.5 * (1.0 + std::cos(Pi * d / this->R)) : 0.0;
  }
  double Value(int x, int y, int z) const
  {
    double sum = 0.0, weights = 0.0;
    for (int k = -this->N; k <= this->N; ++k)
    {
      for (int j = -this->N; j <= this->N; ++j)
      {
        for (int i = -this->N; i <= this->N; ++i)
        {
          const int q[3] = { x + i, y + j, z + k };
          bool inside = true;
          for (int a = 0; a < 3; ++a)
          {
            inside = inside && q[a] >= 0 && q[a] < this->Dims[a];
          }
          if (!inside)
          {
            continue;
          }
          const double w = this->Weight(i, j, k);
          sum += w * this->F(q[0], q[1], q[2]);
          weights += w;
        }
      }
    }
    return weights > 0.0 ? sum / weights : this->F(x, y, z);
  }
};

void Matrix(const double spacing[3], const double* direction, double m[3][3])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = (direction ? direction[3 * r + c] : (r == c ? 1.0 : 0.0)) * spacing[c];
    }
  }
}

std::vector<float> Output(vtkHanningLineFilter* filter, vtkImageData* input)
{
  filter->SetInputData(input);
  filter->Modified();
  filter->Update();
  auto* out = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetScalars());
  if (!out)
  {
    return {};
  }
  return std::vector<float>(out->GetPointer(0), out->GetPointer(0) + out->GetNumberOfValues());
}

// A rotation about a tilted axis (row-major), for direction matrices.
const double Rotation[9] = { 0.8, -0.6, 0.0, 0.36, 0.48, -0.8, 0.48, 0.64, 0.6 };
} // namespace

TEST(HanningKernel, WindowIsEquations14And15)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double spacing[3] = { 0.4, 0.4, 2.5 };
  for (const double* direction : { static_cast<const double*>(nullptr), Rotation })
  {
    double m[3][3];
    Matrix(spacing, direction, m);
    for (int trial = 0; trial < 20; ++trial)
    {
      double p[3] = { u(random), u(random), u(random) };
      const int n = 1 + trial % 3;
      const double r = 0.3 + 2.0 * (u(random) + 1.0);
      std::vector<double> window(static_cast<std::size_t>((2 * n + 1) * (2 * n + 1) * (2 * n + 1)));
      // Any length of p: the kernel divides by |p| (eq. 14).
      confocal::filters::HanningWindow(n, r, p, m, window.data());
      const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      BruteForce brute{ { 1, 1, 1 }, {}, { p[0] / length, p[1] / length, p[2] / length }, r, n,
        nullptr };
      std::copy(&m[0][0], &m[0][0] + 9, &brute.M[0][0]);
      for (int k = -n; k <= n; ++k)
      {
        for (int j = -n; j <= n; ++j)
        {
          for (int i = -n; i <= n; ++i)
          {
            EXPECT_NEAR(
              window[static_cast<std::size_t>(confocal::filters::HanningWindowIndex(n, i, j, k))],
              brute.Weight(i, j, k), 1e-12);
          }
        }
      }
      // The centre is on the line.
      EXPECT_EQ(
        window[static_cast<std::size_t>(confocal::filters::HanningWindowIndex(n, 0, 0, 0))], 1.0);
    }
  }
  EXPECT_EQ(confocal::filters::HanningWeight(0.0, 0.0), 0.0);
  EXPECT_EQ(confocal::filters::HanningWeight(3.0, 3.0), 0.0);
  EXPECT_NEAR(confocal::filters::HanningWeight(1.5, 3.0), 0.5, 1e-15);
}

TEST(HanningKernel, SeparableOnlyAlongTheLine)
{
  const double spacing[3] = { 1.0, 1.0, 3.0 };
  double m[3][3];
  Matrix(spacing, nullptr, m);
  const int n = 2;
  std::vector<double> window(125);
  const double axes[3][3] = { { 1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 } };
  for (int a = 0; a < 3; ++a)
  {
    confocal::filters::HanningWindow(n, 2.5, axes[a], m, window.data());
    confocal::filters::HanningKernel kernel;
    kernel.Build(n, window.data());
    EXPECT_EQ(kernel.SeparableAxis, a);
    // The plane's taps: the disc of radius 2.5 (world) perpendicular to the axis.
    float sum = 0.0f;
    for (float w : kernel.W)
    {
      sum += w * 5.0f;
    }
    EXPECT_EQ(kernel.InteriorWeightSum, sum);
  }
  const double oblique[3] = { 1.0, 0.5, 0.25 };
  confocal::filters::HanningWindow(n, 2.5, oblique, m, window.data());
  confocal::filters::HanningKernel kernel;
  kernel.Build(n, window.data());
  EXPECT_EQ(kernel.SeparableAxis, -1);
  std::size_t nonZero = 0;
  double total = 0.0;
  for (double w : window)
  {
    nonZero += w > 0.0;
    total += w;
  }
  EXPECT_EQ(kernel.W.size(), nonZero);
  EXPECT_NEAR(kernel.InteriorWeightSum, total, 1e-5 * total);
}

// The taps' reach is the extent of the window's non-zero weights (all of [-n, n] along a
// separable axis): a line oblique to 1 x 1 x 6 voxels reaches fewer slices than the cube has.
TEST(HanningKernel, ReachIsTheExtentOfTheTaps)
{
  const double spacing[3] = { 1.0, 1.0, 6.0 };
  double m[3][3];
  Matrix(spacing, nullptr, m);
  const int n = 3;
  const int side = 2 * n + 1;
  std::vector<double> window(side * side * side);
  const double lines[3][3] = { { 1.0, 0.5, 0.25 }, { 0.0, 0.0, 1.0 }, { 0.6, -0.8, 0.0 } };
  for (const auto& line : lines)
  {
    confocal::filters::HanningWindow(n, 3.0, line, m, window.data());
    confocal::filters::HanningKernel kernel;
    kernel.Build(n, window.data());
    int lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    for (int k = -n; k <= n; ++k)
    {
      for (int j = -n; j <= n; ++j)
      {
        for (int i = -n; i <= n; ++i)
        {
          if (static_cast<float>(window[confocal::filters::HanningWindowIndex(n, i, j, k)]) > 0.0f)
          {
            const int o[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              lo[a] = std::min(lo[a], o[a]);
              hi[a] = std::max(hi[a], o[a]);
            }
          }
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      const bool separable = a == kernel.SeparableAxis;
      EXPECT_EQ(kernel.Reach[a][0], separable ? -n : lo[a]) << a;
      EXPECT_EQ(kernel.Reach[a][1], separable ? n : hi[a]) << a;
    }
  }
  confocal::filters::HanningWindow(n, 3.0, lines[0], m, window.data());
  confocal::filters::HanningKernel oblique;
  oblique.Build(n, window.data());
  EXPECT_LT(oblique.Reach[2][1] - oblique.Reach[2][0], 2 * n);
  confocal::filters::HanningKernel again;
  again.Build(n, window.data());
  EXPECT_NE(again.Id, oblique.Id);
}

// The central projection's kernels come from HanningWindowAndBound (one pass, half the window
// mirrored): the window of HanningWindow bit for bit, and HanningDirectionErrorBound's bound (to
// the rounding of the sums' order), in both units, for random directions and angles.
TEST(HanningKernel, WindowAndBoundInOnePass)
{
  std::mt19937 random(17);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double spacing[3] = { 0.25, 0.3, 1.5 };
  double m[3][3], inverse[3][3] = {};
  Matrix(spacing, Rotation, m);
  // m = R diag(s): m^-1 = diag(1/s) R^T
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      inverse[r][c] = Rotation[3 * c + r] / spacing[r];
    }
  }
  for (const auto units :
    { confocal::filters::HanningUnits::Physical, confocal::filters::HanningUnits::Voxel })
  {
    const auto metric = confocal::filters::HanningMetric::Make(units, m, inverse);
    const double radius = units == confocal::filters::HanningUnits::Physical ? 0.75 : 3.0;
    for (int n = 1; n <= 3; ++n)
    {
      const int side = 2 * n + 1;
      std::vector<double> window(side * side * side), reference(window.size());
      for (int trial = 0; trial < 20; ++trial)
      {
        double p[3] = { uniform(random), uniform(random), uniform(random) };
        const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (double& x : p)
        {
          x /= norm;
        }
        const double angle = trial % 4 == 0 ? 0.0 : 0.001 * trial;
        const double bound =
          confocal::filters::HanningWindowAndBound(n, radius, metric, p, angle, window.data());
        confocal::filters::HanningWindow(n, radius, metric, p, reference.data());
        ASSERT_EQ(window, reference) << "n " << n << " trial " << trial;
        const double expected =
          confocal::filters::HanningDirectionErrorBound(n, radius, metric, p, angle);
        EXPECT_NEAR(bound, expected, 1e-12 * expected) << "n " << n << " trial " << trial;
        if (angle > 0.0)
        {
          EXPECT_GT(bound, 0.0);
        }
      }
    }
  }
}

// The weight sums near the faces (the clipped neighbourhoods, renormalised in eq. 16) are the
// sums of the taps inside the volume, for every brick and sub-box of a volume whose sizes are
// not multiples of 8; asked again, with other kernels in between, they are the same bits.
TEST(HanningBrickFilter, WeightSumsAreTheTapsInsideTheVolume)
{
  const double spacing[3] = { 1.0, 1.0, 3.0 };
  double m[3][3];
  Matrix(spacing, nullptr, m);
  const int n = 2, side = 2 * n + 1;
  const int dims[3] = { 13, 10, 9 };
  const double lines[2][3] = { { 1.0, 0.5, 0.25 }, { 0.0, 1.0, 0.0 } };
  std::vector<std::vector<double>> windows;
  std::vector<confocal::filters::HanningKernel> kernels(2);
  for (int l = 0; l < 2; ++l)
  {
    windows.emplace_back(side * side * side);
    confocal::filters::HanningWindow(n, 2.5, lines[l], m, windows[l].data());
    kernels[l].Build(n, windows[l].data());
  }
  ASSERT_EQ(kernels[1].SeparableAxis, 1);
  confocal::filters::HanningBrickFilter filter;
  filter.Configure(dims, n);
  // The brute force: the sum of kernel l's (float) weights over the neighbours of p inside.
  const auto insideSum = [&](int l, const int p[3])
  {
    double sum = 0.0;
    for (int k = -n; k <= n; ++k)
    {
      for (int j = -n; j <= n; ++j)
      {
        for (int i = -n; i <= n; ++i)
        {
          const int q[3] = { p[0] + i, p[1] + j, p[2] + k };
          if (q[0] >= 0 && q[0] < dims[0] && q[1] >= 0 && q[1] < dims[1] && q[2] >= 0 &&
            q[2] < dims[2])
          {
            sum += static_cast<double>(
              static_cast<float>(windows[l][confocal::filters::HanningWindowIndex(n, i, j, k)]));
          }
        }
      }
    }
    return sum;
  };
  const int boxes[2][2][3] = { { { 0, 0, 0 }, { 8, 8, 8 } }, { { 1, 2, 0 }, { 5, 8, 3 } } };
  std::map<std::vector<int>, std::vector<float>> first;
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int brick = 0; brick < 8; ++brick) // the 2 x 2 x 2 bricks
    {
      const int origin[3] = { 8 * (brick & 1), 8 * (brick >> 1 & 1), 8 * (brick >> 2) };
      for (int l = 0; l < 2; ++l)
      {
        for (const auto& box : boxes)
        {
          int b1[3];
          for (int a = 0; a < 3; ++a)
          {
            b1[a] = std::min(box[1][a], dims[a] - origin[a]);
          }
          std::vector<float> sums(confocal::filters::HanningBrickVoxels, -1.0f);
          filter.WeightSums(kernels[l], origin, box[0], b1, sums.data());
          for (int z = box[0][2]; z < b1[2]; ++z)
          {
            for (int y = box[0][1]; y < b1[1]; ++y)
            {
              for (int x = box[0][0]; x < b1[0]; ++x)
              {
                const int p[3] = { origin[0] + x, origin[1] + y, origin[2] + z };
                const double expected = insideSum(l, p);
                const float got = sums[(z * 8 + y) * 8 + x];
                ASSERT_NEAR(static_cast<double>(got), expected, 1e-5 * expected)
                  << "brick " << brick << " kernel " << l << " voxel " << x << y << z;
              }
            }
          }
          const std::vector<int> key = { brick, l, box[0][0], box[1][0] };
          if (pass == 0)
          {
            first[key] = sums;
          }
          else
          {
            EXPECT_EQ(first[key], sums);
          }
        }
      }
    }
  }
}

// The direction error bound holds: for lines p turned from u by up to the angle, and values
// chosen to make F_u - F_p as large as possible (1 where u weighs more, 0 elsewhere, and the
// reverse), |F_u - F_p| stays below the bound; and the bound is tight: for p turned by the whole
// angle, the worst of those errors is at least 1/8 of it.
TEST(HanningKernel, DirectionErrorBoundHolds)
{
  std::mt19937 random(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double spacing[3] = { 0.4, 0.4, 1.2 };
  double m[3][3];
  Matrix(spacing, Rotation, m);
  for (int trial = 0; trial < 60; ++trial)
  {
    const int n = 1 + trial % 3;
    const double radius = (1.0 + n) * 0.4;
    const double angle = (trial % 4 + 1) * 0.01; // radians
    double a[3] = { u(random), u(random), u(random) };
    const double bound = confocal::filters::HanningDirectionErrorBound(n, radius, a, m, angle);
    EXPECT_LT(bound, 1.0);
    const int side = 2 * n + 1;
    std::vector<double> wu(static_cast<std::size_t>(side * side * side)), wp(wu.size());
    confocal::filters::HanningWindow(n, radius, a, m, wu.data());
    // p: a turned by `angle` (or less) about an axis perpendicular to it.
    double axis[3] = { u(random), u(random), u(random) };
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    double dot = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      a[r] /= la;
      dot += axis[r] * a[r];
    }
    double ln = 0.0;
    for (double& x : axis)
    {
      x -= dot * a[&x - axis];
      ln += x * x;
    }
    const double turn = angle * (trial % 2 ? 1.0 : 0.5);
    double p[3];
    for (int r = 0; r < 3; ++r)
    {
      p[r] = std::cos(turn) * a[r] + std::sin(turn) * axis[r] / std::sqrt(ln);
    }
    confocal::filters::HanningWindow(n, radius, p, m, wp.data());
    double worst = 0.0;
    for (const double sign : { 1.0, -1.0 })
    {
      double su = 0.0, sp = 0.0, fu = 0.0, fp = 0.0;
      for (std::size_t o = 0; o < wu.size(); ++o)
      {
        const double f = sign * (wu[o] - wp[o]) > 0.0 ? 1.0 : 0.0;
        su += wu[o];
        sp += wp[o];
        fu += wu[o] * f;
        fp += wp[o] * f;
      }
      const double error = std::abs(fu / su - fp / sp);
      EXPECT_LE(error, bound + 1e-12) << "trial " << trial;
      worst = std::max(worst, error);
    }
    // Tight: turned by the whole angle, the worst data come within a factor 8 of the bound
    // (measured: bound / error 2.1 to 6.4 over these trials).
    if (turn == angle)
    {
      EXPECT_LE(bound, 8.0 * worst) << "trial " << trial << ": the bound is loose";
    }
  }
}

// Every voxel of small volumes (so every border case) against the brute force: raw and
// normalised values, anisotropic spacing, a rotated direction matrix, separable and oblique
// directions, n = 1, 2, 3, two channels, both units. Voxel units: the brute force measures
// distances between indices (M = identity) from the line of direction M_world^-1 p.
TEST(HanningLineFilter, EveryVoxelMatchesBruteForce)
{
  std::mt19937 random(11);
  std::uniform_int_distribution<int> bytes(0, 255);
  const int dims[3] = { 13, 11, 9 };
  const double spacing[3] = { 0.5, 0.5, 1.5 };
  std::vector<int> voxels(static_cast<std::size_t>(dims[0] * dims[1] * dims[2] * 2));
  for (int& v : voxels)
  {
    v = bytes(random);
  }
  auto f = [&](int i, int j, int k, int c)
  { return voxels[static_cast<std::size_t>(((k * dims[1] + j) * dims[0] + i) * 2 + c)]; };
  const double directions[4][3] = { { 0, 0, 1 }, { 0.3, -0.2, 1.0 }, { 1.0, 1.0, 0.2 },
    { -1, 0, 0 } };
  int count = 0;
  for (const int units :
    { vtkHanningLineFilter::PHYSICAL_UNITS, vtkHanningLineFilter::VOXEL_UNITS })
  {
    const bool voxel = units == vtkHanningLineFilter::VOXEL_UNITS;
    for (const double* rotation : { static_cast<const double*>(nullptr), Rotation })
    {
      auto volume = MakeVolume<unsigned char>(dims, spacing, rotation, 2, f);
      double m[3][3], inverse[3][3];
      Matrix(spacing, rotation, m);
      vtkMatrix3x3::Invert(&m[0][0], &inverse[0][0]);
      for (const auto& world : directions)
      {
        // The line's direction in the space the distances are measured in.
        double p[3];
        for (int r = 0; r < 3; ++r)
        {
          p[r] = voxel
            ? inverse[r][0] * world[0] + inverse[r][1] * world[1] + inverse[r][2] * world[2]
            : world[r];
        }
        for (int n = 1; n <= 3; ++n)
        {
          const bool normalise = (count++ % 2) == 1;
          const double radius = 0.5 + 0.7 * n; // voxels (or units of the smallest spacing)
          vtkNew<vtkHanningLineFilter> filter;
          filter->SetDirection(world[0], world[1], world[2]);
          filter->SetNeighbourhoodSize(n);
          filter->SetActivityRadius(radius);
          filter->SetUnits(units);
          if (normalise)
          {
            filter->SetValueRange(20.0, 220.0);
          }
          const std::vector<float> out = Output(filter, volume);
          ASSERT_EQ(out.size(), voxels.size());
          const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
          for (int c = 0; c < 2; ++c)
          {
            BruteForce brute{ { dims[0], dims[1], dims[2] }, {},
              { p[0] / length, p[1] / length, p[2] / length }, voxel ? radius : radius * 0.5, n,
              [&, c](int i, int j, int k)
              {
                const double raw = f(i, j, k, c);
                return normalise ? std::min(std::max((raw - 20.0) / 200.0, 0.0), 1.0) : raw;
              } };
            for (int r = 0; r < 3; ++r)
            {
              for (int q = 0; q < 3; ++q)
              {
                brute.M[r][q] = voxel ? (r == q ? 1.0 : 0.0) : m[r][q];
              }
            }
            double worst = 0.0;
            for (int k = 0; k < dims[2]; ++k)
            {
              for (int j = 0; j < dims[1]; ++j)
              {
                for (int i = 0; i < dims[0]; ++i)
                {
                  const double expected = brute.Value(i, j, k);
                  const double got =
                    out[static_cast<std::size_t>(((k * dims[1] + j) * dims[0] + i) * 2 + c)];
                  worst = std::max(worst, std::abs(got - expected) / (normalise ? 1.0 : 255.0));
                }
              }
            }
            EXPECT_LT(worst, 2e-6)
              << "units " << units << " n " << n << " direction " << world[0] << " " << world[1]
              << " " << world[2] << " normalised " << normalise;
          }
        }
      }
    }
  }
}

// The two units differ on an anisotropic stack and agree on a cubic one (spacing 1): a neighbour
// one slice away along x is 1 voxel but 3 units of the smallest spacing away.
TEST(HanningLineFilter, UnitsDifferOnlyForAnisotropicVoxels)
{
  const int dims[3] = { 9, 9, 9 };
  auto impulse = [](int i, int j, int k, int) { return i == 4 && j == 4 && k == 4 ? 255 : 0; };
  const double cubic[3] = { 1.0, 1.0, 1.0 }, slabs[3] = { 1.0, 1.0, 3.0 };
  std::vector<float> out[2][2];
  for (int s = 0; s < 2; ++s)
  {
    auto volume = MakeVolume<unsigned char>(dims, s ? slabs : cubic, nullptr, 1, impulse);
    for (const int units : { 0, 1 })
    {
      vtkNew<vtkHanningLineFilter> filter;
      filter->SetDirection(1.0, 0.0, 0.0);
      filter->SetNeighbourhoodSize(2);
      filter->SetActivityRadius(2.0);
      filter->SetUnits(units);
      out[s][units] = Output(filter, volume);
    }
  }
  EXPECT_EQ(out[0][0], out[0][1]);
  EXPECT_NE(out[1][0], out[1][1]);
  // The line along x through the voxel one slice above the impulse: physical, 3 units away
  // (outside r = 2: weight 0); voxel, 1 away (weight 1/2).
  const auto at = [&](int i, int j, int k)
  { return static_cast<std::size_t>((k * 9 + j) * 9 + i); };
  EXPECT_EQ(out[1][0][at(4, 4, 5)], 0.0f);
  EXPECT_GT(out[1][1][at(4, 4, 5)], 0.0f);
  vtkNew<vtkHanningLineFilter> filter;
  EXPECT_EQ(filter->GetUnits(), vtkHanningLineFilter::PHYSICAL_UNITS);
  filter->SetUnitsToVoxel();
  EXPECT_STREQ(filter->GetUnitsAsString(), "Voxel");
  filter->SetUnits(7);
  EXPECT_EQ(filter->GetUnits(), vtkHanningLineFilter::VOXEL_UNITS);
  std::ostringstream os;
  filter->Print(os);
  EXPECT_NE(os.str().find("Units: Voxel"), std::string::npos);
}

TEST(HanningLineFilter, ConstantVolumeStaysConstant)
{
  const int dims[3] = { 17, 9, 6 };
  const double spacing[3] = { 1.0, 1.0, 4.0 };
  auto volume =
    MakeVolume<float>(dims, spacing, nullptr, 1, [](int, int, int, int) { return 0.7; });
  const double directions[2][3] = { { 0, 0, 1 }, { 0.6, 0.3, 0.2 } };
  for (const auto& p : directions)
  {
    vtkNew<vtkHanningLineFilter> filter;
    filter->SetDirection(p[0], p[1], p[2]);
    filter->SetNeighbourhoodSize(3);
    filter->SetActivityRadius(3.0);
    for (float v : Output(filter, volume))
    {
      EXPECT_NEAR(v, 0.7f, 1e-6f);
    }
  }
}

// A single bright voxel: the output around it is the kernel, c(-o) / sum c (interior), and at
// a corner of the volume the clipped, renormalised kernel.
TEST(HanningLineFilter, ImpulseResponseIsTheKernel)
{
  const int dims[3] = { 15, 15, 15 };
  const double spacing[3] = { 1.0, 1.0, 2.0 };
  const double p[3] = { 0.2, -0.4, 1.0 };
  const int n = 3;
  const double radius = 2.5;
  double m[3][3];
  Matrix(spacing, nullptr, m);
  const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  BruteForce brute{ { dims[0], dims[1], dims[2] }, {},
    { p[0] / length, p[1] / length, p[2] / length }, radius, n, nullptr };
  std::copy(&m[0][0], &m[0][0] + 9, &brute.M[0][0]);
  for (const int q : { 7, 0 })
  {
    auto volume = MakeVolume<float>(dims, spacing, nullptr, 1,
      [q](int i, int j, int k, int) { return i == q && j == q && k == q; });
    vtkNew<vtkHanningLineFilter> filter;
    filter->SetDirection(p[0], p[1], p[2]);
    filter->SetNeighbourhoodSize(n);
    filter->SetActivityRadius(radius);
    const std::vector<float> out = Output(filter, volume);
    double interior = 0.0;
    for (int k = -n; k <= n; ++k)
    {
      for (int j = -n; j <= n; ++j)
      {
        for (int i = -n; i <= n; ++i)
        {
          interior += brute.Weight(i, j, k);
        }
      }
    }
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const int o[3] = { q - i, q - j, q - k }; // the impulse seen from voxel (i, j, k)
          double expected = 0.0;
          if (std::abs(o[0]) <= n && std::abs(o[1]) <= n && std::abs(o[2]) <= n)
          {
            // The clipped sum of the weights of voxel (i, j, k).
            double weights = 0.0;
            for (int c = -n; c <= n; ++c)
            {
              for (int b = -n; b <= n; ++b)
              {
                for (int a = -n; a <= n; ++a)
                {
                  if (i + a >= 0 && i + a < dims[0] && j + b >= 0 && j + b < dims[1] &&
                    k + c >= 0 && k + c < dims[2])
                  {
                    weights += brute.Weight(a, b, c);
                  }
                }
              }
            }
            if (q == 7)
            {
              EXPECT_NEAR(weights, interior, 1e-9); // no clipping around the centre
            }
            expected = brute.Weight(o[0], o[1], o[2]) / weights;
          }
          EXPECT_NEAR(
            out[static_cast<std::size_t>((k * dims[1] + j) * dims[0] + i)], expected, 1e-6);
        }
      }
    }
  }
}

TEST(HanningLineFilter, ZeroRadiusIsTheIdentity)
{
  const int dims[3] = { 10, 7, 5 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  auto volume = MakeVolume<unsigned short>(
    dims, spacing, nullptr, 3, [](int i, int j, int k, int c) { return 37 * i + 11 * j + k + c; });
  vtkNew<vtkHanningLineFilter> filter;
  filter->SetActivityRadius(0.0);
  filter->SetNeighbourhoodSize(3);
  const std::vector<float> out = Output(filter, volume);
  vtkDataArray* in = volume->GetPointData()->GetScalars();
  ASSERT_EQ(out.size(), static_cast<std::size_t>(in->GetNumberOfValues()));
  for (vtkIdType i = 0; i < in->GetNumberOfValues(); ++i)
  {
    EXPECT_EQ(
      out[static_cast<std::size_t>(i)], static_cast<float>(in->GetVariantValue(i).ToDouble()));
  }
}

TEST(HanningLineFilter, ThreadsDoNotChangeTheOutput)
{
  const int dims[3] = { 37, 29, 21 };
  const double spacing[3] = { 0.3, 0.3, 1.0 };
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> values(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (double& v : values)
  {
    v = u(random);
  }
  auto volume = MakeVolume<double>(dims, spacing, nullptr, 1,
    [&](int i, int j, int k, int)
    { return values[static_cast<std::size_t>((k * dims[1] + j) * dims[0] + i)]; });
  vtkNew<vtkHanningLineFilter> filter;
  filter->SetDirection(0.3, 0.7, 0.5);
  std::vector<float> outputs[3];
  const int threads[3] = { 1, 2, 8 };
  for (int t = 0; t < 3; ++t)
  {
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config{ threads[t] }, [&]() { outputs[t] = Output(filter, volume); });
  }
  EXPECT_TRUE(outputs[0] == outputs[1]);
  EXPECT_TRUE(outputs[0] == outputs[2]);
}

TEST(HanningLineFilter, OutputLayoutAndErrors)
{
  const int dims[3] = { 6, 5, 4 };
  const double spacing[3] = { 0.5, 0.5, 2.0 };
  auto volume = MakeVolume<unsigned char>(
    dims, spacing, Rotation, 2, [](int i, int, int, int c) { return i * 10 + c; });
  volume->GetPointData()->GetScalars()->SetComponentName(0, "nucleus");
  vtkNew<vtkHanningLineFilter> filter;
  filter->SetInputData(volume);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  int outDims[3];
  out->GetDimensions(outDims);
  EXPECT_TRUE(std::equal(dims, dims + 3, outDims));
  EXPECT_EQ(out->GetSpacing()[2], 2.0);
  EXPECT_EQ(out->GetOrigin()[1], -2.0);
  EXPECT_EQ(out->GetDirectionMatrix()->GetElement(0, 1), -0.6);
  vtkDataArray* scalars = out->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(scalars->GetNumberOfComponents(), 2);
  EXPECT_STREQ(scalars->GetName(), "Intensity");
  EXPECT_STREQ(scalars->GetComponentName(0), "nucleus");

  std::string messages;
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(&messages);
  command->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
    { *static_cast<std::string*>(client) += static_cast<const char*>(call); });
  filter->AddObserver(vtkCommand::ErrorEvent, command);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, command);
  filter->SetDirection(0.0, 0.0, 0.0);
  filter->Update();
  EXPECT_NE(messages.find("direction is zero"), std::string::npos) << messages;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  filter->SetNeighbourhoodSize(99);
  EXPECT_EQ(filter->GetNeighbourhoodSize(), 8);
  std::ostringstream os;
  filter->Print(os);
  for (const char* name : { "Direction", "NeighbourhoodSize", "ActivityRadius", "ValueRange" })
  {
    EXPECT_NE(os.str().find(name), std::string::npos) << name;
  }
}

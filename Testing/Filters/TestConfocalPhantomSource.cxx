// Tests of the phantom: vtkConfocalPhantomSource and its VTK-free model. Every expected number
// comes from an independent oracle: the closed-form definitions of docs/phantom.md, brute-force
// sampling of the model's point functions, the C library's erf/lgamma, or moments of the
// noise model.
#include "confocalPhantomGeometry.h"
#include "confocalPhantomModel.h"
#include "confocalRandom.h"
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using confocal::Vec3;

// Counts error events of an object (and of its executive) instead of printing them.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

template <typename T>
std::vector<T> Values(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const T* p = static_cast<const T*>(scalars->GetVoidPointer(0));
  return std::vector<T>(p, p + scalars->GetNumberOfValues());
}

std::vector<unsigned char> Bytes(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const unsigned char* p = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  return std::vector<unsigned char>(
    p, p + scalars->GetNumberOfValues() * scalars->GetDataTypeSize());
}

// CDF of the standard normal truncated to [-4, 4], from erfc (the oracle for the z blur).
double TruncatedCdf(double t)
{
  if (t <= -4)
  {
    return 0;
  }
  if (t >= 4)
  {
    return 1;
  }
  const double low = 0.5 * std::erfc(4 / std::sqrt(2.0));
  return (0.5 * std::erfc(-t / std::sqrt(2.0)) - low) / (1 - 2 * low);
}

// Sampled Gaussian of sigma voxels, truncated at ceil(4 sigma), normalised.
std::map<int, double> SampledGaussian(double sigma)
{
  std::map<int, double> g;
  const int r = static_cast<int>(std::ceil(4 * sigma));
  double sum = 0;
  for (int t = -r; t <= r; ++t)
  {
    g[t] = std::exp(-0.5 * t * t / (sigma * sigma));
    sum += g[t];
  }
  for (auto& entry : g)
  {
    entry.second /= sum;
  }
  return g;
}

// Brute-force distance from p to an ellipsoid's surface: a dense parametric grid, then finer
// grids around the best sample.
double BruteForceEllipsoidDistance(const confocal::filters::Shape& e, const Vec3& p)
{
  const Vec3& a = e.GetHalfSize();
  const confocal::filters::Mat3& r = e.GetRotation();
  const Vec3& c = e.GetCenter();
  auto distance = [&](double theta, double phi)
  {
    const Vec3 local = { a[0] * std::sin(theta) * std::cos(phi),
      a[1] * std::sin(theta) * std::sin(phi), a[2] * std::cos(theta) };
    double d2 = 0;
    for (size_t i = 0; i < 3; ++i)
    {
      const double w =
        c[i] + r[3 * i] * local[0] + r[3 * i + 1] * local[1] + r[3 * i + 2] * local[2] - p[i];
      d2 += w * w;
    }
    return std::sqrt(d2);
  };
  const double pi = 3.14159265358979323846;
  double bestTheta = 0, bestPhi = 0, best = 1e300;
  const int n = 300;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j < 2 * n; ++j)
    {
      const double theta = pi * i / n, phi = pi * j / n;
      const double d = distance(theta, phi);
      if (d < best)
      {
        best = d;
        bestTheta = theta;
        bestPhi = phi;
      }
    }
  }
  double step = pi / n;
  for (int round = 0; round < 12; ++round)
  {
    const double t0 = bestTheta, p0 = bestPhi;
    for (int i = -10; i <= 10; ++i)
    {
      for (int j = -10; j <= 10; ++j)
      {
        const double theta = t0 + step * i / 5.0, phi = p0 + step * j / 5.0;
        const double d = distance(theta, phi);
        if (d < best)
        {
          best = d;
          bestTheta = theta;
          bestPhi = phi;
        }
      }
    }
    step /= 4;
  }
  return best;
}

confocal::filters::PhantomParameters SmallCellParameters()
{
  confocal::filters::PhantomParameters p;
  p.Dimensions = { 48, 40, 12 };
  p.Spacing = { 0.5, 0.5, 1.5 };
  p.NumberOfChannels = 3;
  p.SampleType = confocal::filters::PhantomParameters::Float32;
  p.Scene = confocal::filters::PhantomParameters::Cells;
  p.NumberOfCells = 1;
  p.Arrangement = confocal::filters::PhantomParameters::Pair; // one centred cell
  p.CellSemiAxesMinimum = { 10, 7, 5 };
  p.CellSemiAxesMaximum = { 10, 7, 5 };
  p.MembraneThickness = 1.0;
  p.VacuolesPerCell = 8;
  p.FilamentsPerCell = 6;
  p.FilamentRadius = 0.4;
  p.PsfSigmaXY = 0;
  p.PsfSigmaZ = 0;
  p.Subsamples = { 2, 3, 4 };
  p.Background = 0;
  p.Signal = 1;
  p.Noise = false;
  p.Seed = 7;
  return p;
}

template <typename T>
std::vector<T> GenerateWithModel(const confocal::filters::PhantomModel& model)
{
  const auto& d = model.GetParameters().Dimensions;
  const int extent[6] = { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 };
  std::vector<T> out(static_cast<size_t>(d[0]) * d[1] * d[2] *
    static_cast<size_t>(model.GetParameters().NumberOfChannels));
  confocal::filters::PhantomModel::Workspace ws;
  model.GenerateRows(extent, 0, d[1] - 1, out.data(), ws);
  return out;
}

struct Moments
{
  double Mean = 0, Variance = 0, Skewness = 0;
  size_t Count = 0;
};

Moments ComputeMoments(const std::vector<double>& v)
{
  Moments m;
  m.Count = v.size();
  for (double x : v)
  {
    m.Mean += x;
  }
  m.Mean /= static_cast<double>(v.size());
  double m2 = 0, m3 = 0;
  for (double x : v)
  {
    m2 += (x - m.Mean) * (x - m.Mean);
    m3 += (x - m.Mean) * (x - m.Mean) * (x - m.Mean);
  }
  m.Variance = m2 / static_cast<double>(v.size() - 1);
  m.Skewness = (m3 / static_cast<double>(v.size())) / std::pow(m.Variance, 1.5);
  return m;
}

} // namespace

//------------------------------------------------------------------------------------------------
// Random numbers

TEST(PhantomRandom, UniformAndNormalMoments)
{
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  int below = 0;
  for (int i = 0; i < n; ++i)
  {
    confocal::filters::CounterRandom random(
      confocal::filters::StreamKey(12345, static_cast<std::uint64_t>(i)));
    const double u = random.Uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = random.Normal();
    sn += z;
    sn2 += z * z;
    below += z < -1.959963984540054 ? 1 : 0;
  }
  EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sn / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sn2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(below / static_cast<double>(n), 0.025, 5 * std::sqrt(0.025 * 0.975 / n));
  // The normal CDF (erfc) at several points, tails included (ziggurat layers and tail).
  const int m = 400000;
  const double points[] = { -3.7, -3.0, -2.0, -1.0, -0.3, 0.0, 0.3, 1.0, 2.0, 3.0, 3.7 };
  int counts[11] = {};
  for (int i = 0; i < m; ++i)
  {
    confocal::filters::CounterRandom random(
      confocal::filters::StreamKey(54321, static_cast<std::uint64_t>(i)));
    const double z = random.Normal();
    for (int p = 0; p < 11; ++p)
    {
      counts[p] += z < points[p] ? 1 : 0;
    }
  }
  for (int p = 0; p < 11; ++p)
  {
    const double expected = 0.5 * std::erfc(-points[p] / std::sqrt(2.0));
    EXPECT_NEAR(counts[p] / static_cast<double>(m), expected,
      5 * std::sqrt(expected * (1 - expected) / m) + 1e-6)
      << points[p];
  }
}

TEST(PhantomRandom, LogFactorialMatchesLgamma)
{
  for (long long k = 0; k < 3000; k += (k < 200 ? 1 : 37))
  {
    const double expected = std::lgamma(static_cast<double>(k) + 1.0);
    EXPECT_NEAR(confocal::filters::LogFactorial(k), expected, 1e-12 * std::max(1.0, expected)) << k;
  }
}

TEST(PhantomRandom, PoissonMatchesPmf)
{
  // Both samplers (inversion below 10, PTRS above): mean, variance and a chi-square test
  // against the pmf exp(k ln(l) - l - lgamma(k + 1)).
  for (double lambda : { 0.7, 3.0, 9.5, 10.0, 40.0, 300.0 })
  {
    const int n = 100000;
    std::map<long long, int> histogram;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i)
    {
      confocal::filters::CounterRandom random(
        confocal::filters::StreamKey(777, static_cast<std::uint64_t>(i)));
      const long long k = random.Poisson(lambda);
      ASSERT_GE(k, 0);
      histogram[k]++;
      sum += static_cast<double>(k);
      sum2 += static_cast<double>(k) * static_cast<double>(k);
    }
    const double mean = sum / n;
    const double variance = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, lambda, 5 * std::sqrt(lambda / n)) << lambda;
    EXPECT_NEAR(variance / lambda, 1.0, 0.03) << lambda;
    // Chi-square over bins with expected count >= 20 (tails pooled).
    double chi2 = 0, pooledExpected = 0, pooledObserved = 0;
    int bins = 0;
    const long long top = static_cast<long long>(lambda + 10 * std::sqrt(lambda) + 10);
    for (long long k = 0; k <= top; ++k)
    {
      const double expected = n *
        std::exp(static_cast<double>(k) * std::log(lambda) - lambda -
          std::lgamma(static_cast<double>(k) + 1.0));
      const double observed = histogram.count(k) ? histogram[k] : 0;
      if (expected >= 20)
      {
        chi2 += (observed - expected) * (observed - expected) / expected;
        ++bins;
      }
      else
      {
        pooledExpected += expected;
        pooledObserved += observed;
      }
    }
    if (pooledExpected >= 20)
    {
      chi2 +=
        (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
      ++bins;
    }
    const double df = bins - 1;
    EXPECT_LT(chi2, df + 5 * std::sqrt(2 * df)) << "lambda " << lambda << " bins " << bins;
  }
}

//------------------------------------------------------------------------------------------------
// Geometry

TEST(PhantomGeometry, EllipsoidSignedDistanceMatchesBruteForce)
{
  const confocal::filters::Shape e = confocal::filters::Shape::MakeEllipsoid(
    { 1, 2, 3 }, { 5, 3, 1.5 }, confocal::filters::RotationFromAngles(0.3, 0.5, -0.7));
  std::mt19937_64 engine(99);
  std::uniform_real_distribution<double> coordinate(-7, 7);
  int inside = 0;
  for (int n = 0; n < 40; ++n)
  {
    const Vec3 p = { 1 + coordinate(engine), 2 + coordinate(engine) * 0.6,
      3 + coordinate(engine) * 0.4 };
    const Vec3 l = e.ToLocal(p);
    const bool in =
      (l[0] / 5) * (l[0] / 5) + (l[1] / 3) * (l[1] / 3) + (l[2] / 1.5) * (l[2] / 1.5) <= 1;
    inside += in ? 1 : 0;
    EXPECT_EQ(e.Contains(p), in);
    const double expected = (in ? -1 : 1) * BruteForceEllipsoidDistance(e, p);
    EXPECT_NEAR(e.SignedDistance(p), expected, 1e-6) << n;
  }
  EXPECT_GT(inside, 3);
  EXPECT_LT(inside, 37);
  // Points on the axes: distances along the axes.
  EXPECT_NEAR(e.SignedDistance(e.GetCenter()), -1.5, 1e-12);
}

TEST(PhantomGeometry, BoxAndCapsuleDistances)
{
  const confocal::filters::Shape box = confocal::filters::Shape::MakeBox(
    { 0, 0, 0 }, { 2, 1, 0.5 }, confocal::filters::IdentityMatrix);
  EXPECT_NEAR(box.SignedDistance({ 3, 0, 0 }), 1.0, 1e-12);
  EXPECT_NEAR(box.SignedDistance({ 0, 0, 0 }), -0.5, 1e-12);
  EXPECT_NEAR(box.SignedDistance({ 3, 2, 0 }), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(box.SignedDistance({ 1.9, 0, 0.1 }), -0.1, 1e-12);
  const confocal::filters::Shape capsule =
    confocal::filters::Shape::MakeCapsule({ 0, 0, 0 }, { 2, 0, 0 }, 0.5);
  EXPECT_NEAR(capsule.SignedDistance({ 1, 1, 0 }), 0.5, 1e-12);
  EXPECT_NEAR(capsule.SignedDistance({ -1, 0, 0 }), 0.5, 1e-12);
  EXPECT_NEAR(capsule.SignedDistance({ 1, 0, 0 }), -0.5, 1e-12);
  EXPECT_NEAR(capsule.SignedDistance({ 3, 3, 4 }), std::sqrt(1.0 + 25.0) - 0.5, 1e-12);
}

TEST(PhantomGeometry, LineIntervalsAgreeWithContains)
{
  const confocal::filters::Mat3 r = confocal::filters::RotationFromAngles(0.4, -0.3, 1.1);
  const std::vector<confocal::filters::Shape> shapes = {
    confocal::filters::Shape::MakeEllipsoid({ 0.5, -0.2, 0.1 }, { 3, 2, 1 }, r),
    confocal::filters::Shape::MakeBox({ 0.1, 0.2, -0.3 }, { 2, 1.5, 0.7 }, r),
    confocal::filters::Shape::MakeBox(
      { 0, 0, 0 }, { 2, 1.5, 0.7 }, confocal::filters::IdentityMatrix),
    confocal::filters::Shape::MakeCapsule({ -2, -1, 0.5 }, { 2, 1.5, -0.5 }, 0.8),
    confocal::filters::Shape::MakeCapsule({ -2, 0.3, 0.2 }, { 2, 0.3, 0.2 }, 0.8), // parallel to x
    confocal::filters::Shape::MakeCapsule({ 0.2, 0.3, -2 }, { 0.2, 0.3, 2 }, 0.8), // parallel to z
  };
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> coordinate(-3.5, 3.5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (size_t s = 0; s < shapes.size(); ++s)
  {
    int hits = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int line = 0; line < 150; ++line)
      {
        Vec3 point = { coordinate(engine), coordinate(engine), coordinate(engine) };
        double t0 = 0, t1 = 0;
        const bool hit = shapes[s].IntersectLine(axis, point, t0, t1);
        hits += hit ? 1 : 0;
        for (int sample = 0; sample < 40; ++sample)
        {
          const double t = -4 + 8 * unit(engine);
          point[static_cast<size_t>(axis)] = t;
          const bool inside = hit && t >= t0 && t <= t1;
          const double margin = std::min(std::fabs(t - t0), std::fabs(t - t1));
          if (margin > 1e-9 || !hit)
          {
            EXPECT_EQ(shapes[s].Contains(point), inside)
              << "shape " << s << " axis " << axis << " t " << t << " [" << t0 << ", " << t1 << "]";
          }
        }
      }
    }
    EXPECT_GT(hits, 20) << s;
  }
}

//------------------------------------------------------------------------------------------------
// Analytic presets

TEST(PhantomSource, SpherePresetIsTheDocumentedBall)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("sphere");
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 64);
  ASSERT_EQ(dims[1], 64);
  ASSERT_EQ(dims[2], 64);
  EXPECT_EQ(image->GetScalarType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(image->GetNumberOfScalarComponents(), 1);
  double spacing[3];
  image->GetSpacing(spacing);
  EXPECT_EQ(spacing[0], 1.0);
  EXPECT_EQ(spacing[2], 1.0);
  const std::vector<unsigned char> v = Values<unsigned char>(image);
  // Voxel (i, j, k) is inside iff (i - 31.5)^2 + (j - 31.5)^2 + (k - 31.5)^2 <= 24^2.
  int inside = 0, mismatches = 0;
  for (int k = 0; k < 64; ++k)
  {
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        const double r2 =
          (i - 31.5) * (i - 31.5) + (j - 31.5) * (j - 31.5) + (k - 31.5) * (k - 31.5);
        const unsigned char expected = r2 <= 576 ? 200 : 0;
        inside += expected ? 1 : 0;
        mismatches += v[static_cast<size_t>((k * 64 + j) * 64 + i)] != expected ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(inside, 57856); // the count above, also given by numpy (docs/phantom.md)
  // Ground truth: the ball's signed distance.
  EXPECT_NEAR(source->EvaluateSignedDistance(31.5, 31.5, 31.5), -24.0, 1e-12);
  EXPECT_NEAR(source->EvaluateSignedDistance(31.5 + 30, 31.5, 31.5), 6.0, 1e-12);
  EXPECT_NEAR(source->EvaluateSignedDistance(40, 35, 20),
    std::sqrt(8.5 * 8.5 + 3.5 * 3.5 + 11.5 * 11.5) - 24, 1e-12);
  EXPECT_EQ(source->EvaluateCleanIntensity(0, 31.5, 31.5, 31.5), 200.0);
  EXPECT_EQ(source->EvaluateCleanIntensity(0, 0, 0, 0), 0.0);
}

TEST(PhantomSource, CubePresetIsTheDocumentedCube)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("cube");
  source->Update();
  const std::vector<unsigned char> v = Values<unsigned char>(source->GetOutput());
  ASSERT_EQ(v.size(), 64u * 64u * 64u);
  int inside = 0, mismatches = 0;
  for (int k = 0; k < 64; ++k)
  {
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        const bool in = i >= 16 && i <= 47 && j >= 16 && j <= 47 && k >= 16 && k <= 47;
        inside += in ? 1 : 0;
        mismatches += v[static_cast<size_t>((k * 64 + j) * 64 + i)] != (in ? 200 : 0) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(inside, 32 * 32 * 32);
  EXPECT_NEAR(source->EvaluateSignedDistance(31.5, 31.5, 31.5), -16.0, 1e-12);
  EXPECT_NEAR(source->EvaluateSignedDistance(31.5, 31.5, 50.5), 3.0, 1e-12);
}

//------------------------------------------------------------------------------------------------
// Pipeline information, types, channels, metadata

TEST(PhantomSource, InformationBeforeDataAndMetadata)
{
  const int types[3] = { VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT, VTK_FLOAT };
  const int bits[3] = { 8, 16, 0 };
  for (int t = 0; t < 3; ++t)
  {
    for (int channels = 1; channels <= 3; ++channels)
    {
      vtkNew<vtkConfocalPhantomSource> source;
      source->SetPreset("paramecium-18");
      source->SetDimensions(40, 30, 6);
      source->SetSpacing(0.3, 0.35, 1.2);
      source->SetOrigin(1, 2, 3);
      source->SetNumberOfChannels(channels);
      source->SetOutputScalarType(types[t]);
      source->UpdateInformation();
      vtkInformation* info = source->GetOutputInformation(0);
      int whole[6];
      info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      EXPECT_EQ(whole[1], 39);
      EXPECT_EQ(whole[3], 29);
      EXPECT_EQ(whole[5], 5);
      double spacing[3], origin[3];
      info->Get(vtkDataObject::SPACING(), spacing);
      info->Get(vtkDataObject::ORIGIN(), origin);
      EXPECT_EQ(spacing[1], 0.35);
      EXPECT_EQ(spacing[2], 1.2);
      EXPECT_EQ(origin[2], 3.0);
      vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
        info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
      ASSERT_NE(scalars, nullptr);
      EXPECT_EQ(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()), types[t]);
      EXPECT_EQ(scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()), channels);
      // No voxels yet.
      EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);

      source->Update();
      vtkImageData* image = source->GetOutput();
      vtkDataArray* array = image->GetPointData()->GetScalars();
      ASSERT_NE(array, nullptr);
      EXPECT_STREQ(array->GetName(), vtkConfocalStackMetadata::IntensityArrayName);
      EXPECT_EQ(array->GetDataType(), types[t]);
      EXPECT_EQ(array->GetNumberOfComponents(), channels);
      EXPECT_EQ(array->GetNumberOfTuples(), 40 * 30 * 6);
      const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(image, channels);
      const std::vector<std::string> names =
        confocal::filters::PhantomModel::ChannelNames(channels);
      ASSERT_EQ(metadata.ChannelNames.size(), static_cast<size_t>(channels));
      for (int c = 0; c < channels; ++c)
      {
        EXPECT_EQ(metadata.ChannelNames[static_cast<size_t>(c)], names[static_cast<size_t>(c)]);
        ASSERT_NE(array->GetComponentName(c), nullptr);
        EXPECT_EQ(std::string(array->GetComponentName(c)), names[static_cast<size_t>(c)]);
      }
      EXPECT_EQ(metadata.SpacingUnit, "um");
      EXPECT_EQ(metadata.SignificantBits, bits[t]);
      image->GetSpacing(spacing);
      EXPECT_EQ(spacing[0], 0.3);
    }
  }
  EXPECT_EQ(confocal::filters::PhantomModel::ChannelNames(2)[0], "nucleus");
  EXPECT_EQ(confocal::filters::PhantomModel::ChannelNames(2)[1], "structures");
}

TEST(PhantomSource, PresetsHaveTheDocumentedShapes)
{
  struct Expected
  {
    const char* Name;
    int Dimensions[3];
    int Type;
    int Channels;
  };
  const Expected table[] = { { "paramecium-18", { 490, 490, 18 }, VTK_UNSIGNED_CHAR, 1 },
    { "tobacco-100", { 800, 800, 100 }, VTK_UNSIGNED_CHAR, 3 },
    { "paramecium-56", { 1600, 1600, 56 }, VTK_UNSIGNED_CHAR, 3 },
    { "euplotes-2x27", { 450, 460, 27 }, VTK_UNSIGNED_SHORT, 2 },
    { "sphere", { 64, 64, 64 }, VTK_UNSIGNED_CHAR, 1 },
    { "cube", { 64, 64, 64 }, VTK_UNSIGNED_CHAR, 1 } };
  ASSERT_EQ(vtkConfocalPhantomSource::GetNumberOfPresets(), 6);
  for (int i = 0; i < 6; ++i)
  {
    const Expected& e = table[i];
    EXPECT_STREQ(vtkConfocalPhantomSource::GetPresetName(i), e.Name);
    vtkNew<vtkConfocalPhantomSource> source;
    source->SetPreset(e.Name);
    EXPECT_STREQ(source->GetPreset(), e.Name);
    source->UpdateInformation();
    vtkInformation* info = source->GetOutputInformation(0);
    int whole[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(whole[2 * a + 1] + 1, e.Dimensions[a]) << e.Name;
    }
    EXPECT_EQ(source->GetOutputScalarType(), e.Type) << e.Name;
    EXPECT_EQ(source->GetNumberOfChannels(), e.Channels) << e.Name;
    const double* s = source->GetSpacing();
    if (std::string(e.Name) != "sphere" && std::string(e.Name) != "cube")
    {
      EXPECT_EQ(s[0], s[1]);
      EXPECT_GE(s[0], 0.1);
      EXPECT_LE(s[0], 0.5);
      EXPECT_GE(s[2] / s[0], 3.0) << e.Name;
      EXPECT_LE(s[2] / s[0], 8.0) << e.Name;
      EXPECT_GE(source->GetPsfSigmaZ() / source->GetPsfSigmaXY(), 2.0);
      EXPECT_LE(source->GetPsfSigmaZ() / source->GetPsfSigmaXY(), 3.0);
      EXPECT_TRUE(source->GetNoise());
    }
  }
  vtkNew<vtkConfocalPhantomSource> tobacco;
  tobacco->SetPreset("tobacco-100");
  EXPECT_GE(tobacco->GetSNR(), 2.0);
  EXPECT_LE(tobacco->GetSNR(), 3.0);
  // PhantomParameters' defaults are paramecium-18 too.
  confocal::filters::PhantomParameters defaults, preset;
  ASSERT_TRUE(confocal::filters::ApplyPhantomPreset("paramecium-18", preset));
  EXPECT_EQ(defaults.Dimensions, preset.Dimensions);
  EXPECT_EQ(defaults.Spacing, preset.Spacing);
  EXPECT_EQ(defaults.CellSemiAxesMinimum, preset.CellSemiAxesMinimum);
  EXPECT_EQ(defaults.CellSemiAxesMaximum, preset.CellSemiAxesMaximum);
  EXPECT_EQ(defaults.Subsamples, preset.Subsamples);
  EXPECT_EQ(defaults.NumberOfCells, preset.NumberOfCells);
  EXPECT_EQ(defaults.MembraneThickness, preset.MembraneThickness);
  EXPECT_EQ(defaults.VacuolesPerCell, preset.VacuolesPerCell);
  EXPECT_EQ(defaults.FilamentsPerCell, preset.FilamentsPerCell);
  EXPECT_EQ(defaults.FilamentRadius, preset.FilamentRadius);
  EXPECT_EQ(defaults.MaximumTilt, preset.MaximumTilt);
  EXPECT_EQ(defaults.Background, preset.Background);
  EXPECT_EQ(defaults.ReadNoise, preset.ReadNoise);
  EXPECT_EQ(defaults.SNR, preset.SNR);
  // The default is paramecium-18; presets can be changed afterwards.
  vtkNew<vtkConfocalPhantomSource> byDefault;
  EXPECT_STREQ(byDefault->GetPreset(), "paramecium-18");
  EXPECT_EQ(byDefault->GetDimensions()[0], 490);
  byDefault->SetDimensions(100, 90, 10);
  EXPECT_EQ(byDefault->GetDimensions()[1], 90);
}

//------------------------------------------------------------------------------------------------
// Determinism

TEST(PhantomSource, DeterministicForSeedThreadsAndExtent)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("paramecium-18");
  const std::string initialBackend = vtkSMPTools::GetBackend();
  // A threaded backend if there is one (the default may be Sequential).
  const bool threaded = (initialBackend != "Sequential") || vtkSMPTools::SetBackend("STDThread") ||
    vtkSMPTools::SetBackend("TBB");
  const std::string backend = vtkSMPTools::GetBackend();
  std::vector<unsigned char> one, two, again;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, backend, true },
    [&]()
    {
      source->Modified();
      source->Update();
      one = Bytes(source->GetOutput());
    });
  int threadsUsed = 0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, backend, true },
    [&]()
    {
      threadsUsed = vtkSMPTools::GetEstimatedNumberOfThreads();
      source->Modified();
      source->Update();
      two = Bytes(source->GetOutput());
    });
  vtkSMPTools::SetBackend(initialBackend.c_str());
  if (threaded)
  {
    EXPECT_EQ(threadsUsed, 2) << backend;
  }
  ASSERT_EQ(one.size(), 490u * 490u * 18u);
  EXPECT_TRUE(one == two) << "1 vs 2 threads (" << backend << ")";
  source->Modified();
  source->Update();
  again = Bytes(source->GetOutput());
  EXPECT_TRUE(one == again);

  // A sub-extent (with blur margins inside the volume) equals the same region of the whole.
  const int sub[6] = { 100, 260, 150, 231, 4, 11 };
  source->Modified(); // else the whole volume already generated satisfies the request
  source->UpdateExtent(sub);
  vtkImageData* part = source->GetOutput();
  int extent[6];
  part->GetExtent(extent);
  for (int a = 0; a < 6; ++a)
  {
    ASSERT_EQ(extent[a], sub[a]);
  }
  const std::vector<unsigned char> slab = Bytes(part);
  size_t differences = 0, index = 0;
  for (int k = sub[4]; k <= sub[5]; ++k)
  {
    for (int j = sub[2]; j <= sub[3]; ++j)
    {
      for (int i = sub[0]; i <= sub[1]; ++i)
      {
        differences += slab[index++] != one[static_cast<size_t>((k * 490 + j) * 490 + i)] ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(differences, 0u);

  // Another seed: other geometry and noise.
  source->SetSeed(2);
  source->UpdateWholeExtent();
  const std::vector<unsigned char> other = Bytes(source->GetOutput());
  ASSERT_EQ(other.size(), one.size());
  size_t changed = 0;
  for (size_t i = 0; i < one.size(); ++i)
  {
    changed += one[i] != other[i] ? 1 : 0;
  }
  EXPECT_GT(changed, one.size() / 2);
}

TEST(PhantomSource, NoiseRealizationsShareTheCleanVolume)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("cube");
  source->SetOutputScalarTypeToFloat();
  source->SetNoise(true);
  source->SetSNR(5);
  source->SetReadNoise(3);
  source->Update();
  const std::vector<float> first = Values<float>(source->GetOutput());
  source->SetNoiseRealization(1);
  source->Update();
  const std::vector<float> second = Values<float>(source->GetOutput());
  // Inside the cube both are 200 + noise: their differences are uncorrelated.
  double sab = 0, saa = 0, sbb = 0;
  size_t n = 0;
  for (int k = 16; k < 48; ++k)
  {
    for (int j = 16; j < 48; ++j)
    {
      for (int i = 16; i < 48; ++i)
      {
        const size_t v = static_cast<size_t>((k * 64 + j) * 64 + i);
        const double a = static_cast<double>(first[v]) - 200.0;
        const double b = static_cast<double>(second[v]) - 200.0;
        sab += a * b;
        saa += a * a;
        sbb += b * b;
        ++n;
      }
    }
  }
  const double correlation = sab / std::sqrt(saa * sbb);
  EXPECT_LT(std::fabs(correlation), 5 / std::sqrt(static_cast<double>(n)));
  source->SetNoise(false);
  source->Update();
  const std::vector<float> clean1 = Values<float>(source->GetOutput());
  source->SetNoiseRealization(0);
  source->Update();
  EXPECT_TRUE(clean1 == Values<float>(source->GetOutput()));
}

//------------------------------------------------------------------------------------------------
// Noise model: the clean volume is the expectation, the variance is Poisson + Gaussian

TEST(PhantomSource, NoiseHasTheClaimedMeanVarianceAndSkewness)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("cube");
  source->SetOutputScalarTypeToFloat();
  source->SetNoise(true);
  const double snr = 5, read = 3, signal = 200;
  source->SetSNR(snr);
  source->SetReadNoise(read);
  source->Update();
  const double gain = signal / (snr * snr) - read * read / signal;
  EXPECT_NEAR(source->GetNoiseGain(), gain, 1e-12);
  const std::vector<float> v = Values<float>(source->GetOutput());
  std::vector<double> inside, outside;
  for (int k = 0; k < 64; ++k)
  {
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        const double value = v[static_cast<size_t>((k * 64 + j) * 64 + i)];
        const bool in = i >= 16 && i <= 47 && j >= 16 && j <= 47 && k >= 16 && k <= 47;
        (in ? inside : outside).push_back(value);
      }
    }
  }
  // Inside: clean = 200, noise std = Signal / SNR = 40, skewness of Gain * Poisson + Normal:
  // Gain^3 lambda / sigma^3 with lambda = Signal / Gain.
  const Moments in = ComputeMoments(inside);
  const double sigma = signal / snr;
  EXPECT_NEAR(in.Mean, 200.0, 5 * sigma / std::sqrt(static_cast<double>(in.Count)));
  EXPECT_NEAR(std::sqrt(in.Variance) / sigma, 1.0, 0.02);
  const double skewness = gain * gain * gain * (signal / gain) / (sigma * sigma * sigma);
  EXPECT_NEAR(in.Skewness, skewness, 5 * std::sqrt(6.0 / static_cast<double>(in.Count)));
  EXPECT_GT(skewness, 0.15); // distinguishable from Gaussian noise
  // Outside: clean = 0, read-out noise only.
  const Moments out = ComputeMoments(outside);
  EXPECT_NEAR(out.Mean, 0.0, 5 * read / std::sqrt(static_cast<double>(out.Count)));
  EXPECT_NEAR(std::sqrt(out.Variance) / read, 1.0, 0.02);

  // 8-bit: rounding adds 1/12 to the variance, no clipping at these levels.
  source->SetOutputScalarTypeToUnsignedChar();
  source->SetBackground(20);
  source->SetSignal(100);
  source->SetSNR(20);
  source->SetReadNoise(1);
  source->Update();
  const std::vector<unsigned char> b = Values<unsigned char>(source->GetOutput());
  std::vector<double> cube;
  for (int k = 16; k <= 47; ++k)
  {
    for (int j = 16; j <= 47; ++j)
    {
      for (int i = 16; i <= 47; ++i)
      {
        cube.push_back(b[static_cast<size_t>((k * 64 + j) * 64 + i)]);
      }
    }
  }
  const Moments bytes = ComputeMoments(cube);
  EXPECT_NEAR(bytes.Mean, 120.0, 5 * 5.0 / std::sqrt(static_cast<double>(bytes.Count)));
  EXPECT_NEAR(bytes.Variance / (25.0 + 1.0 / 12.0), 1.0, 0.04);
}

TEST(PhantomSource, MeasuredSnrOfNucleusIsTheClaimedSnr)
{
  // A realistic cell, float output: voxels of the nucleus interior (clean density 1) have
  // noise std Signal / SNR; over the whole volume the noise has mean 0.
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("paramecium-18");
  source->SetDimensions(220, 160, 56);
  source->SetSpacing(0.25, 0.25, 0.5);
  source->SetNumberOfCells(1);
  source->SetCellSemiAxesMinimum(24, 16, 12);
  source->SetCellSemiAxesMaximum(24, 16, 12);
  source->SetPsfSigmaXY(0.3);
  source->SetPsfSigmaZ(0.6);
  source->SetSubsamples(1, 1, 1);
  source->SetOutputScalarTypeToFloat();
  source->SetSNR(4);
  source->SetReadNoise(2);
  source->SetNoise(false);
  source->Update();
  const std::vector<float> clean = Values<float>(source->GetOutput());
  source->SetNoise(true);
  source->Update();
  const std::vector<float> noisy = Values<float>(source->GetOutput());
  ASSERT_EQ(clean.size(), noisy.size());
  const double background = source->GetBackground(), signal = source->GetSignal();
  std::vector<double> nucleus;
  double sum = 0;
  for (size_t i = 0; i < clean.size(); ++i)
  {
    const double difference = static_cast<double>(noisy[i]) - static_cast<double>(clean[i]);
    sum += difference;
    if (static_cast<double>(clean[i]) >= background + 0.999 * signal)
    {
      nucleus.push_back(difference);
    }
  }
  ASSERT_GT(nucleus.size(), 3000u);
  const Moments m = ComputeMoments(nucleus);
  const double sigma = signal / 4;
  EXPECT_NEAR(m.Mean, 0.0, 5 * sigma / std::sqrt(static_cast<double>(m.Count)));
  EXPECT_NEAR(signal / std::sqrt(m.Variance), 4.0, 4.0 * 0.04);
  // Mean of noisy - clean over everything: noise variance is at most sigma^2 per voxel.
  EXPECT_NEAR(sum / static_cast<double>(clean.size()), 0.0,
    5 * sigma / std::sqrt(static_cast<double>(clean.size())));
}

//------------------------------------------------------------------------------------------------
// Blur

TEST(PhantomModel, BlurOfAPointIsTheAnisotropicGaussian)
{
  confocal::filters::PhantomParameters p;
  p.Dimensions = { 41, 31, 21 };
  p.Spacing = { 0.2, 0.3, 1.0 };
  p.NumberOfChannels = 1;
  p.SampleType = confocal::filters::PhantomParameters::Float32;
  p.Scene = confocal::filters::PhantomParameters::Cells;
  p.NumberOfCells = 0;
  p.PsfSigmaXY = 0.5;
  p.PsfSigmaZ = 1.5;
  p.Subsamples = { 1, 1, 1 };
  p.Background = 0;
  p.Signal = 1;
  p.Noise = false;
  confocal::filters::PhantomModel model(p);
  // A tiny box around the centre of voxel (20, 15, 10), 2 * eps thick along z.
  const double eps = 0.005;
  const Vec3 center = model.VoxelCenter(20, 15, 10);
  confocal::filters::PhantomStructure point;
  point.Shapes.push_back(confocal::filters::Shape::MakeBox(
    center, { 0.01, 0.01, eps }, confocal::filters::IdentityMatrix));
  point.Weight = { 1, 0, 0 };
  model.SetScene({ point }, {});
  const std::vector<float> v = GenerateWithModel<float>(model);

  const std::map<int, double> gx = SampledGaussian(0.5 / 0.2), gy = SampledGaussian(0.5 / 0.3);
  double peak = 0;
  for (float value : v)
  {
    peak = std::max(peak, static_cast<double>(value));
  }
  double total = 0, mx = 0, my = 0, mz = 0;
  int checked = 0;
  for (int k = 0; k < 21; ++k)
  {
    const double dz = (k - 10) * 1.0;
    const double z = TruncatedCdf((eps - dz) / 1.5) - TruncatedCdf((-eps - dz) / 1.5);
    for (int j = 0; j < 31; ++j)
    {
      for (int i = 0; i < 41; ++i)
      {
        const double x = gx.count(i - 20) ? gx.at(i - 20) : 0.0;
        const double y = gy.count(j - 15) ? gy.at(j - 15) : 0.0;
        const double expected = x * y * z;
        const double value = v[static_cast<size_t>((k * 31 + j) * 41 + i)];
        EXPECT_NEAR(value, expected, 1e-5 * peak + 1e-4 * expected);
        checked += expected > 0 ? 1 : 0;
        total += value;
        mx += value * ((i - 20) * 0.2) * ((i - 20) * 0.2);
        my += value * ((j - 15) * 0.3) * ((j - 15) * 0.3);
        mz += value * dz * dz;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  // Second moments in micrometres^2: sigma_xy^2 along x and y despite different spacings,
  // sigma_z^2 along z (truncation at 4 sigma lowers them by 0.1 %).
  EXPECT_NEAR(mx / total, 0.25, 0.25 * 0.005);
  EXPECT_NEAR(my / total, 0.25, 0.25 * 0.005);
  EXPECT_NEAR(mz / total, 2.25, 2.25 * 0.005);
}

TEST(PhantomSource, BlurredCubeIsTheSeparableClosedForm)
{
  // The cube preset with anisotropic spacing and a PSF: 200 Bx(i) By(j) Bz(k), with Bx the
  // sampled Gaussian summed over the cube's voxels and Bz the exact Gaussian integral.
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("cube");
  source->SetSpacing(0.5, 0.5, 1.5);
  source->SetPsfSigmaXY(1.0);
  source->SetPsfSigmaZ(3.0);
  source->SetOutputScalarTypeToFloat();
  source->Update();
  const std::vector<float> v = Values<float>(source->GetOutput());
  // Cube: half side 1/4 of min(64 * 0.5, 64 * 0.5, 64 * 1.5) = 8 um, centre (15.75, 15.75, 47.25).
  const std::map<int, double> g = SampledGaussian(1.0 / 0.5);
  std::vector<double> bx(64, 0.0), bz(64, 0.0);
  for (int i = 0; i < 64; ++i)
  {
    for (int m = 0; m < 64; ++m)
    {
      if (std::fabs(m * 0.5 - 15.75) <= 8 && g.count(i - m))
      {
        bx[static_cast<size_t>(i)] += g.at(i - m);
      }
    }
    const double zk = i * 1.5;
    bz[static_cast<size_t>(i)] =
      TruncatedCdf((55.25 - zk) / 3.0) - TruncatedCdf((39.25 - zk) / 3.0);
  }
  double worst = 0;
  for (int k = 0; k < 64; ++k)
  {
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        const double expected = 200 * bx[static_cast<size_t>(i)] * bx[static_cast<size_t>(j)] *
          bz[static_cast<size_t>(k)];
        worst = std::max(worst,
          std::fabs(static_cast<double>(v[static_cast<size_t>((k * 64 + j) * 64 + i)]) - expected));
      }
    }
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(bz[31], 0.99); // the closed form is not trivially 0
}

//------------------------------------------------------------------------------------------------
// Rasterisation and cells

TEST(PhantomModel, VoxelsAreMeansOfDensityAtSubsamples)
{
  // Without PSF a voxel is the mean of the point density over its 2 x 3 x 4 sub-samples:
  // brute force with PhantomModel::Density, every voxel, every channel.
  const confocal::filters::PhantomParameters p = SmallCellParameters();
  const confocal::filters::PhantomModel model(p);
  ASSERT_EQ(model.GetCells().size(), 1u);
  const std::vector<float> v = GenerateWithModel<float>(model);
  size_t mismatches = 0, nonzero = 0;
  double worst = 0;
  const int n[3] = { 2, 3, 4 };
  for (int k = 0; k < p.Dimensions[2]; ++k)
  {
    for (int j = 0; j < p.Dimensions[1]; ++j)
    {
      for (int i = 0; i < p.Dimensions[0]; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          double sum = 0;
          for (int mz = 0; mz < n[2]; ++mz)
          {
            for (int my = 0; my < n[1]; ++my)
            {
              for (int mx = 0; mx < n[0]; ++mx)
              {
                const Vec3 q = { (i + (mx + 0.5) / n[0] - 0.5) * p.Spacing[0],
                  (j + (my + 0.5) / n[1] - 0.5) * p.Spacing[1],
                  (k + (mz + 0.5) / n[2] - 0.5) * p.Spacing[2] };
                sum += model.Density(c, q);
              }
            }
          }
          const double expected = sum / 24.0;
          const double value =
            v[static_cast<size_t>(((k * p.Dimensions[1] + j) * p.Dimensions[0] + i) * 3 + c)];
          const double error = std::fabs(value - expected);
          worst = std::max(worst, error);
          mismatches += error > 1e-6 ? 1 : 0;
          nonzero += expected > 0 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << "worst " << worst;
  EXPECT_GT(nonzero, 5000u);

  // Channel semantics at known points (3 channels: nucleus, structures, vacuoles).
  const confocal::filters::PhantomCell& cell = model.GetCells()[0];
  const Vec3 nucleus = cell.Nucleus.GetCenter();
  EXPECT_DOUBLE_EQ(model.Density(0, nucleus), 1.0);
  EXPECT_NEAR(model.Density(1, nucleus), 0.0, 1e-6); // nuclei exclude the cytoplasm stain
  EXPECT_NEAR(model.Density(2, nucleus), 0.0, 1e-6);
  ASSERT_FALSE(cell.Vacuoles.empty());
  const Vec3 vacuole = cell.Vacuoles[0].GetCenter();
  EXPECT_NEAR(model.Density(1, vacuole), 0.03, 1e-6);
  EXPECT_NEAR(model.Density(2, vacuole), 0.8, 1e-6);
  EXPECT_DOUBLE_EQ(model.Density(0, vacuole), 0.0);
  // A point of the membrane shell: inside the body, outside the interior.
  const confocal::filters::Shape& body = cell.Body;
  const Vec3 axis = { body.GetRotation()[1], body.GetRotation()[4], body.GetRotation()[7] };
  const double r = body.GetHalfSize()[1] - 0.5 * p.MembraneThickness;
  const Vec3 membrane = { body.GetCenter()[0] + r * axis[0], body.GetCenter()[1] + r * axis[1],
    body.GetCenter()[2] + r * axis[2] };
  ASSERT_TRUE(body.Contains(membrane));
  ASSERT_FALSE(cell.Interior.Contains(membrane));
  EXPECT_NEAR(model.Density(1, membrane), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(model.Density(1, { -50, -50, -50 }), 0.0);
}

TEST(PhantomModel, CellsRespectTheirInvariants)
{
  // Geometry only (no voxels): nuclei, vacuoles and filaments lie in the cytoplasm, vacuoles
  // are disjoint from nuclei and from each other, densities are >= 0, a pair overlaps.
  for (const char* name : { "paramecium-18", "tobacco-100", "paramecium-56", "euplotes-2x27" })
  {
    confocal::filters::PhantomParameters p;
    ASSERT_TRUE(confocal::filters::ApplyPhantomPreset(name, p));
    ASSERT_EQ(confocal::filters::ValidatePhantomParameters(p), "");
    const confocal::filters::PhantomModel model(p);
    ASSERT_EQ(model.GetCells().size(), static_cast<size_t>(p.NumberOfCells)) << name;
    std::mt19937_64 engine(3);
    std::uniform_real_distribution<double> unit(0, 1);
    for (const confocal::filters::PhantomCell& cell : model.GetCells())
    {
      const confocal::filters::Shape& interior = cell.Interior;
      for (int s = 0; s < 200; ++s)
      {
        // Random points of the nucleus and micronucleus surfaces are inside the interior.
        const double theta = std::acos(2 * unit(engine) - 1), phi = 6.283185307 * unit(engine);
        const Vec3 u = { std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
          std::cos(theta) };
        for (const confocal::filters::Shape* e : { &cell.Nucleus, &cell.Micronucleus })
        {
          const Vec3& h = e->GetHalfSize();
          const confocal::filters::Mat3& r = e->GetRotation();
          Vec3 q;
          for (size_t i = 0; i < 3; ++i)
          {
            q[i] = e->GetCenter()[i] + r[3 * i] * h[0] * u[0] + r[3 * i + 1] * h[1] * u[1] +
              r[3 * i + 2] * h[2] * u[2];
          }
          EXPECT_TRUE(interior.Contains(q)) << name;
        }
      }
      EXPECT_GT(cell.Nucleus.SignedDistance(cell.Micronucleus.GetCenter()), 0) << name;
      for (size_t a = 0; a < cell.Vacuoles.size(); ++a)
      {
        const confocal::filters::Shape& va = cell.Vacuoles[a];
        EXPECT_LE(interior.SignedDistance(va.GetCenter()), -va.GetRadius()) << name;
        EXPECT_GE(cell.Nucleus.SignedDistance(va.GetCenter()), va.GetRadius()) << name;
        EXPECT_GE(cell.Micronucleus.SignedDistance(va.GetCenter()), va.GetRadius()) << name;
        for (size_t b = a + 1; b < cell.Vacuoles.size(); ++b)
        {
          const confocal::filters::Shape& vb = cell.Vacuoles[b];
          double d2 = 0;
          for (size_t i = 0; i < 3; ++i)
          {
            d2 += (va.GetCenter()[i] - vb.GetCenter()[i]) * (va.GetCenter()[i] - vb.GetCenter()[i]);
          }
          EXPECT_GE(std::sqrt(d2), va.GetRadius() + vb.GetRadius()) << name;
        }
      }
      for (const std::vector<Vec3>& line : cell.Filaments)
      {
        for (const Vec3& q : line)
        {
          EXPECT_LE(interior.SignedDistance(q), -p.FilamentRadius) << name;
        }
      }
      EXPECT_GT(cell.Vacuoles.size(), static_cast<size_t>(p.VacuolesPerCell / 2)) << name;
      EXPECT_GT(cell.Filaments.size(), static_cast<size_t>(p.FilamentsPerCell / 2)) << name;
    }
    // Densities are never negative; the pair's bodies share points.
    const confocal::filters::Shape& first = model.GetCells()[0].Body;
    int shared = 0;
    for (int s = 0; s < 20000; ++s)
    {
      Vec3 q;
      for (size_t i = 0; i < 3; ++i)
      {
        q[i] = first.GetLower()[i] + (first.GetUpper()[i] - first.GetLower()[i]) * unit(engine);
      }
      for (int c = 0; c < p.NumberOfChannels; ++c)
      {
        ASSERT_GE(model.Density(c, q), 0.0) << name;
      }
      if (model.GetCells().size() >= 2)
      {
        shared += first.Contains(q) && model.GetCells()[1].Body.Contains(q) ? 1 : 0;
      }
    }
    if (p.Arrangement == confocal::filters::PhantomParameters::Pair && p.NumberOfCells >= 2)
    {
      EXPECT_GT(shared, 0) << name;
    }
  }
}

TEST(PhantomModel, SignedDistanceToCellsMatchesBruteForce)
{
  confocal::filters::PhantomParameters p;
  ASSERT_TRUE(confocal::filters::ApplyPhantomPreset("paramecium-18", p));
  const confocal::filters::PhantomModel model(p);
  ASSERT_EQ(model.GetCells().size(), 2u);
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int inside = 0;
  for (int n = 0; n < 12; ++n)
  {
    // Points near the cells.
    const confocal::filters::Shape& body = model.GetCells()[static_cast<size_t>(n % 2)].Body;
    Vec3 q;
    for (size_t i = 0; i < 3; ++i)
    {
      q[i] = body.GetLower()[i] + (body.GetUpper()[i] - body.GetLower()[i]) * unit(engine);
    }
    double nearest = 1e300;
    bool in = false;
    for (const confocal::filters::PhantomCell& cell : model.GetCells())
    {
      nearest = std::min(nearest, BruteForceEllipsoidDistance(cell.Body, q));
      const Vec3 l = cell.Body.ToLocal(q);
      const Vec3& h = cell.Body.GetHalfSize();
      in = in ||
        (l[0] / h[0]) * (l[0] / h[0]) + (l[1] / h[1]) * (l[1] / h[1]) +
            (l[2] / h[2]) * (l[2] / h[2]) <=
          1;
    }
    inside += in ? 1 : 0;
    EXPECT_NEAR(model.SignedDistance(q), in ? -nearest : nearest, 1e-5) << n;
  }
  EXPECT_GT(inside, 0);
  // The VTK adapter exposes the same geometry.
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("paramecium-18");
  ASSERT_EQ(source->GetNumberOfGeneratedCells(), 2);
  double center[3], semi[3], rotation[9];
  ASSERT_TRUE(source->GetCellEllipsoid(1, center, semi, rotation));
  const confocal::filters::Shape& body = model.GetCells()[1].Body;
  for (size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(center[i], body.GetCenter()[i]);
    EXPECT_EQ(semi[i], body.GetHalfSize()[i]);
  }
  EXPECT_FALSE(source->GetCellEllipsoid(2, center, semi, rotation));
  EXPECT_EQ(source->EvaluateSignedDistance(center[0], center[1], center[2]),
    model.SignedDistance(body.GetCenter()));
}

//------------------------------------------------------------------------------------------------
// Ranges, errors, printing, ParaView XML

TEST(PhantomSource, ValuesAreClampedToTheTypeRange)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset("cube");
  source->SetSignal(300);
  source->Update();
  std::vector<unsigned char> b = Values<unsigned char>(source->GetOutput());
  EXPECT_EQ(*std::max_element(b.begin(), b.end()), 255);
  EXPECT_EQ(b[static_cast<size_t>((31 * 64 + 31) * 64 + 31)], 255);
  EXPECT_EQ(b[0], 0);
  source->SetOutputScalarTypeToUnsignedShort();
  source->SetSignal(70000);
  source->Update();
  std::vector<unsigned short> s = Values<unsigned short>(source->GetOutput());
  EXPECT_EQ(s[static_cast<size_t>((31 * 64 + 31) * 64 + 31)], 65535);
  source->SetSignal(1000);
  source->SetBackground(5);
  source->Update();
  s = Values<unsigned short>(source->GetOutput());
  EXPECT_EQ(s[static_cast<size_t>((31 * 64 + 31) * 64 + 31)], 1005);
  EXPECT_EQ(s[0], 5);
  source->SetOutputScalarTypeToFloat();
  source->SetSignal(70000);
  source->Update();
  std::vector<float> f = Values<float>(source->GetOutput());
  EXPECT_EQ(f[static_cast<size_t>((31 * 64 + 31) * 64 + 31)], 70005.0f);
}

TEST(PhantomSource, BadParametersAreReported)
{
  vtkNew<vtkConfocalPhantomSource> source;
  vtkNew<ErrorCounter> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  source->SetPreset("no-such-preset");
  EXPECT_EQ(errors->Count, 1);
  EXPECT_STREQ(source->GetPreset(), "paramecium-18");
  EXPECT_EQ(source->GetDimensions()[0], 490);
  source->SetOutputScalarType(VTK_INT);
  EXPECT_EQ(errors->Count, 2);
  EXPECT_EQ(source->GetOutputScalarType(), VTK_UNSIGNED_CHAR);
  source->SetDimensions(0, 10, 10);
  errors->Count = 0;
  source->Update();
  EXPECT_GE(errors->Count, 1);
  source->SetDimensions(10, 10, 10);
  source->SetCellSemiAxesMinimum(5, 5, 5);
  source->SetCellSemiAxesMaximum(4, 4, 4);
  errors->Count = 0;
  source->Update();
  EXPECT_GE(errors->Count, 1);
  EXPECT_EQ(source->GetModel(), nullptr);
  // Clamped setters.
  source->SetNumberOfChannels(7);
  EXPECT_EQ(source->GetNumberOfChannels(), 3);
  source->SetMaximumOverlap(-1);
  EXPECT_EQ(source->GetMaximumOverlap(), 0.0);
}

TEST(PhantomSource, PrintSelfListsEveryParameter)
{
  vtkNew<vtkConfocalPhantomSource> source;
  std::ostringstream os;
  source->PrintSelf(os, vtkIndent());
  for (const char* name :
    { "Preset", "Dimensions", "Spacing", "Origin", "NumberOfChannels", "OutputScalarType", "Scene",
      "NumberOfCells", "CellArrangement", "CellSemiAxesMinimum", "CellSemiAxesMaximum",
      "MaximumTilt", "MaximumOverlap", "MembraneThickness", "VacuolesPerCell", "FilamentsPerCell",
      "FilamentRadius", "PsfSigmaXY", "PsfSigmaZ", "Subsamples", "Background", "Signal", "SNR",
      "ReadNoise", "Noise", "Seed", "NoiseRealization" })
  {
    EXPECT_NE(os.str().find(std::string(name) + ": "), std::string::npos) << name;
  }
}

TEST(PhantomSource, ParaViewXmlOffersEveryPreset)
{
  std::ifstream file(CONFOCAL_TEST_DATA_DIR "/../../paraview-plugin/xml/ConfocalSources.xml");
  ASSERT_TRUE(file.good());
  std::stringstream text;
  text << file.rdbuf();
  const std::string xml = text.str();
  const size_t begin = xml.find("command=\"SetPreset\"");
  ASSERT_NE(begin, std::string::npos);
  const size_t end = xml.find("</StringVectorProperty>", begin);
  const std::string property = xml.substr(begin, end - begin);
  std::vector<std::string> listed;
  for (size_t at = property.find("<String value=\""); at != std::string::npos;
       at = property.find("<String value=\"", at + 1))
  {
    const size_t start = at + std::strlen("<String value=\"");
    listed.push_back(property.substr(start, property.find('"', start) - start));
  }
  std::vector<std::string> presets;
  for (int i = 0; i < vtkConfocalPhantomSource::GetNumberOfPresets(); ++i)
  {
    presets.push_back(vtkConfocalPhantomSource::GetPresetName(i));
  }
  EXPECT_EQ(listed, presets);
  EXPECT_NE(xml.find("class=\"vtkConfocalPhantomSource\""), std::string::npos);

  // Every numeric property's default_values are the default preset's (paramecium-18) values.
  vtkNew<vtkConfocalPhantomSource> source;
  auto v3 = [](const auto* v)
  {
    return std::vector<double>{ static_cast<double>(v[0]), static_cast<double>(v[1]),
      static_cast<double>(v[2]) };
  };
  auto v1 = [](double v) { return std::vector<double>{ v }; };
  std::map<std::string, std::vector<double>> current = { { "SetDimensions",
                                                           v3(source->GetDimensions()) },
    { "SetSpacing", v3(source->GetSpacing()) }, { "SetOrigin", v3(source->GetOrigin()) },
    { "SetNumberOfChannels", v1(source->GetNumberOfChannels()) },
    { "SetOutputScalarType", v1(source->GetOutputScalarType()) },
    { "SetNoise", v1(source->GetNoise()) }, { "SetSNR", v1(source->GetSNR()) },
    { "SetReadNoise", v1(source->GetReadNoise()) },
    { "SetBackground", v1(source->GetBackground()) }, { "SetSignal", v1(source->GetSignal()) },
    { "SetSeed", v1(source->GetSeed()) },
    { "SetNoiseRealization", v1(source->GetNoiseRealization()) },
    { "SetPsfSigmaXY", v1(source->GetPsfSigmaXY()) },
    { "SetPsfSigmaZ", v1(source->GetPsfSigmaZ()) }, { "SetScene", v1(source->GetScene()) },
    { "SetNumberOfCells", v1(source->GetNumberOfCells()) },
    { "SetCellArrangement", v1(source->GetCellArrangement()) },
    { "SetCellSemiAxesMinimum", v3(source->GetCellSemiAxesMinimum()) },
    { "SetCellSemiAxesMaximum", v3(source->GetCellSemiAxesMaximum()) },
    { "SetMaximumTilt", v1(source->GetMaximumTilt()) },
    { "SetMaximumOverlap", v1(source->GetMaximumOverlap()) },
    { "SetMembraneThickness", v1(source->GetMembraneThickness()) },
    { "SetVacuolesPerCell", v1(source->GetVacuolesPerCell()) },
    { "SetFilamentsPerCell", v1(source->GetFilamentsPerCell()) },
    { "SetFilamentRadius", v1(source->GetFilamentRadius()) },
    { "SetSubsamples", v3(source->GetSubsamples()) } };
  size_t found = 0;
  for (size_t at = xml.find("command=\""); at != std::string::npos;
       at = xml.find("command=\"", at + 1))
  {
    const size_t start = at + std::strlen("command=\"");
    const std::string command = xml.substr(start, xml.find('"', start) - start);
    if (command == "SetPreset")
    {
      continue;
    }
    ASSERT_TRUE(current.count(command)) << command << " has no test entry";
    const size_t defaults = xml.find("default_values=\"", at);
    ASSERT_NE(defaults, std::string::npos);
    const size_t first = defaults + std::strlen("default_values=\"");
    std::istringstream values(xml.substr(first, xml.find('"', first) - first));
    std::vector<double> parsed;
    for (double d; values >> d;)
    {
      parsed.push_back(d);
    }
    EXPECT_EQ(parsed, current[command]) << command;
    ++found;
  }
  EXPECT_EQ(found, current.size());
  EXPECT_NE(xml.find("<ShowInMenu category=\"Confocal\""), std::string::npos);
}

// Tests of the compositing kernels (confocalCompositing.h): closed forms, the equality of the
// two orders, slab splitting and the early-termination bound.
#include "confocalCompositing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace confocal;
using namespace confocal::rendering;

namespace
{
void Add(FrontToBack& accumulator, const SlabSample& s)
{
  accumulator.Add(static_cast<double>(s.Emission), static_cast<double>(s.Transparency));
}
}

TEST(RayCastCompositing, ConstantSamplesGiveTheGeometricSeries)
{
  // n samples of value v and transparency t: I = I0 t^n + v (1 - t^n) / (1 - t).
  for (const double t : { 0.0, 0.3, 0.85, 0.999 })
  {
    for (const int n : { 1, 2, 7, 100 })
    {
      const double v = 0.6, i0 = 0.2;
      FrontToBack ftb;
      BackToFront btf(i0);
      for (int k = 0; k < n; ++k)
      {
        ftb.Add(v, t);
        btf.Add(v, t);
      }
      const double expected = i0 * std::pow(t, n) + v * (1.0 - std::pow(t, n)) / (1.0 - t);
      EXPECT_NEAR(ftb.Result(i0), expected, 1e-12 * (1.0 + expected));
      EXPECT_NEAR(btf.I, expected, 1e-12 * (1.0 + expected));
      EXPECT_NEAR(ftb.T, std::pow(t, n), 1e-15);
    }
  }
  // t = 1: nothing is absorbed.
  FrontToBack ftb;
  for (int k = 0; k < 5; ++k)
  {
    ftb.Add(0.25, 1.0);
  }
  EXPECT_DOUBLE_EQ(ftb.Result(0.5), 0.5 + 5 * 0.25);
}

TEST(RayCastCompositing, BothOrdersAgreeOnRandomRays)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n)
  {
    const std::size_t m = 1 + rng() % 500;
    std::vector<double> e(m), t(m);
    for (std::size_t i = 0; i < m; ++i)
    {
      e[i] = u(rng) * 3.0;
      t[i] = u(rng) < 0.1 ? 1.0 : u(rng);
    }
    const double i0 = u(rng);
    FrontToBack ftb;
    for (std::size_t i = 0; i < m; ++i)
    {
      ftb.Add(e[i], t[i]);
    }
    BackToFront btf(i0);
    for (std::size_t i = m; i-- > 0;)
    {
      btf.Add(e[i], t[i]);
    }
    // Eq. 5 written out: I = I0 prod t + sum_i e_i prod_{j<i} t_j (j < i: in front).
    double direct = 0.0, prefix = 1.0;
    for (std::size_t i = 0; i < m; ++i)
    {
      direct += e[i] * prefix;
      prefix *= t[i];
    }
    direct += i0 * prefix;
    EXPECT_NEAR(ftb.Result(i0), direct, 1e-12 * (1.0 + direct));
    EXPECT_NEAR(btf.I, direct, 1e-12 * (1.0 + direct));
  }
}

TEST(RayCastCompositing, CuttingASlabChangesNothing)
{
  for (const float t : { 0.0f, 0.2f, 0.85f, 1.0f })
  {
    const float logT = std::log(t);
    const float v = 0.7f;
    for (const double f : { 0.1, 0.5, 0.73 })
    {
      const SlabSample whole = TransparencySample(v, t, logT, 1.0);
      const SlabSample front = TransparencySample(v, t, logT, f);
      const SlabSample back = TransparencySample(v, t, logT, 1.0 - f);
      FrontToBack cut;
      Add(cut, front);
      Add(cut, back);
      EXPECT_NEAR(cut.I, whole.Emission, 1e-6);
      EXPECT_NEAR(cut.T, whole.Transparency, 1e-6);
    }
    const SlabSample whole = TransparencySample(v, t, logT, 1.0);
    EXPECT_EQ(whole.Emission, v); // a whole sample is the paper's (v, t)
    EXPECT_EQ(whole.Transparency, t);
  }
}

TEST(RayCastCompositing, ExtinctionSlabsIntegrateTheUniformMedium)
{
  // Eq. 3 for a uniform medium of extinction tau and emission g over a length L:
  // I0 e^{-tau L} + (g / tau)(1 - e^{-tau L}), whatever the number of slabs.
  const double tau = 0.8, g = 0.3, i0 = 0.4, length = 5.0;
  for (const int n : { 1, 3, 50 })
  {
    FrontToBack ftb;
    const float t = static_cast<float>(std::exp(-tau * length / n));
    for (int k = 0; k < n; ++k)
    {
      const SlabSample s = ExtinctionSample(static_cast<float>(g / tau), t);
      Add(ftb, s);
    }
    const double expected =
      i0 * std::exp(-tau * length) + g / tau * (1.0 - std::exp(-tau * length));
    EXPECT_NEAR(ftb.Result(i0), expected, 2e-6);
  }
}

TEST(RayCastCompositing, TerminationBoundHoldsForAnyRemainder)
{
  // After any prefix, what the rest adds is at most T max(S_max, I0).
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 500; ++n)
  {
    const double tm = u(rng) * 0.99, smax = 1.0 / (1.0 - tm), i0 = 2.0 * u(rng);
    const std::size_t m = 1 + rng() % 100, cut = rng() % m;
    std::vector<SlabSample> samples(m);
    for (SlabSample& s : samples)
    {
      // Transparency-model samples: v in [0, 1], transparency tm or skipped, any fraction.
      const float v = static_cast<float>(u(rng));
      s = u(rng) < 0.3
        ? SlabSample()
        : TransparencySample(v, static_cast<float>(tm), static_cast<float>(std::log(tm)), u(rng));
    }
    FrontToBack all, prefix;
    for (std::size_t i = 0; i < m; ++i)
    {
      Add(all, samples[i]);
      if (i < cut)
      {
        Add(prefix, samples[i]);
      }
    }
    const double remainder = all.Result(i0) - prefix.I;
    EXPECT_LE(remainder, RemainingContributionBound(prefix.T, smax, i0) * (1 + 1e-6) + 1e-12);
  }
}

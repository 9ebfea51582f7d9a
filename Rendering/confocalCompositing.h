/**
 * @file confocalCompositing.h
 * @brief Back-to-front (eq. 5) and front-to-back (eq. 6) compositing, one convention for both.
 *
 * Along a ray, sample i has an emission e_i (the light it sends towards the eye) and a
 * transparency t_i. Eq. 5 as printed attenuates a sample's emission by the samples in front of
 * it only (the product runs over j = i+1..m, the samples between sample i and the eye); eq. 6
 * as printed also by its own transparency (j = 1..i). We use eq. 5's convention for both:
 *
 *   I = I0 * prod_i t_i + sum_i e_i * prod_{j in front of i} t_j,
 *
 * with I0 the light entering the volume from behind. It is the exact integral of eq. 3 over a
 * ray made of uniform slabs: a slab with extinction τ and source S = g / τ (eq. 2) sends
 * e = S (1 - t) towards the eye and lets t = exp(-τ ℓ) through. With e read this way, e is "what
 * the sample adds", an emission not attenuated by itself, and cutting a slab in two changes
 * nothing (see SlabSample()). Back to front: I <- e_i + t_i I from the far end, starting at I0;
 * front to back: I += T e_i, T *= t_i, and finally I += T I0. The two give the same I to
 * rounding (they are the same sum in two orders); both accumulate in double. VTK-free.
 */
#ifndef confocalCompositing_h
#define confocalCompositing_h

#include <algorithm>
#include <cmath>

namespace confocal::rendering
{

/// One sample: what it adds towards the eye, and what fraction of the light behind it passes.
struct SlabSample
{
  float Emission = 0.0f;
  float Transparency = 1.0f;
};

/**
 * The paper's transparency model: a sample of value v above the threshold has transparency t
 * and emission v when it has the traversal's nominal length. A sample that is the fraction f of
 * a nominal one (an exact-traversal chord shorter than a whole voxel, the last short step of
 * trilinear sampling) is the same uniform slab, cut: transparency t^f and emission
 * v (1 - t^f) / (1 - t) (v f when t = 1), so that samples of fractions f and 1 - f one behind
 * the other give exactly what one whole sample gives. `logT` is ln t (-inf for t = 0).
 */
inline SlabSample TransparencySample(float v, float t, float logT, double fraction)
{
  SlabSample s;
  if (fraction == 1.0)
  {
    s.Emission = v;
    s.Transparency = t;
  }
  else if (t >= 1.0f)
  {
    s.Emission = v * static_cast<float>(fraction);
    s.Transparency = 1.0f;
  }
  else
  {
    const double tf = std::exp(static_cast<double>(logT) * fraction);
    s.Emission =
      static_cast<float>(static_cast<double>(v) * (1.0 - tf) / (1.0 - static_cast<double>(t)));
    s.Transparency = static_cast<float>(tf);
  }
  return s;
}

/// The transfer-function model: a slab of source S (emission per unit opacity) and
/// transparency t = (1 - α_tf)^ℓ gives emission S (1 - t).
inline SlabSample ExtinctionSample(float source, float transparency)
{
  SlabSample s;
  s.Transparency = transparency;
  s.Emission = source * (1.0f - transparency);
  return s;
}

/// Eq. 6 order (front to back) in eq. 5's convention.
struct FrontToBack
{
  double I = 0.0;
  double T = 1.0; ///< transmittance of everything in front: 1 - T is the opacity

  void Add(double emission, double transparency)
  {
    this->I += this->T * emission;
    this->T *= transparency;
  }
  double Result(double backgroundIntensity) const
  {
    return this->I + this->T * backgroundIntensity;
  }
};

/// Eq. 5 order (back to front): samples are added from the far end towards the eye.
struct BackToFront
{
  double I;
  explicit BackToFront(double backgroundIntensity)
    : I(backgroundIntensity)
  {
  }
  void Add(double emission, double transparency) { this->I = emission + transparency * this->I; }
};

/**
 * The early-termination bound. Whatever the rest of a ray holds, what it can still add to a
 * front-to-back sum with transmittance T is
 *   T * (sum_i e_i prod_{j<i} t_j + I0 prod_j t_j)
 *     = T * (sum_i S_i (1 - t_i) prod_{j<i} t_j + I0 prod_j t_j) <= T * max(S_max, I0),
 * since the weights (1 - t_i) prod_{j<i} t_j and prod_j t_j are non-negative and sum to 1
 * (telescoping). S_max is the largest source: 1 / (1 - t) in the transparency model (values are
 * at most 1), the largest emission of the transfer-function model, times the largest Phong
 * factor when shading. A ray may stop when this bound is below the tolerance; what it leaves
 * out is then below the tolerance too (in units of the value range).
 */
inline double RemainingContributionBound(
  double transmittance, double maximumSource, double backgroundIntensity)
{
  return transmittance * std::max(maximumSource, backgroundIntensity);
}

} // namespace confocal::rendering

#endif

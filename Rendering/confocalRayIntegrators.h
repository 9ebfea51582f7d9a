/**
 * @file confocalRayIntegrators.h
 * @brief What a ray accumulates: FIP, MIP, SIP/AIP and compositing (eq. 5-6) with Phong shading
 * (eq. 1).
 *
 * An integrator visits the samples of one ray in order (Visit(), false to stop the ray early),
 * tells the traversal which blocks it may skip (CanSkipBlock()) and writes the pixel (Finish()).
 * Each channel is integrated on its own. VTK-free.
 */
#ifndef confocalRayIntegrators_h
#define confocalRayIntegrators_h

#include "confocalCompositing.h"
#include "confocalPhong.h"
#include "confocalRenderSettings.h"
#include "confocalSampleEvaluators.h"
#include "confocalSkipGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace confocal::rendering
{

/// Per-execution constants of compositing, shared by all rays.
struct CompositeConstants
{
  float LogTransparency = 0.0f;
  double Bound[MaxChannels]; ///< max(S_max, I0) per channel, or +inf: never stop
  bool Colored[MaxChannels]; ///< channel with an RGB table
  bool AnyColored = false;
  std::vector<Vec3> LightDirections; ///< unit, world (directional lights)
  bool AllDirectional = true;

  void Prepare(const RenderSettings& s)
  {
    this->LogTransparency = std::log(s.Transparency);
    const double shadeMax =
      s.Shade ? PhongMaximum(s.Lights.data(), static_cast<int>(s.Lights.size()), s.Material) : 1.0;
    this->AnyColored = false;
    for (int c = 0; c < s.Channels; ++c)
    {
      const TransferTable* table = s.Tables[c];
      // A channel with a colour table gets its RGB from it (in either opacity model); its
      // colours are at most 1, so they raise the bound only in the transfer-function model.
      this->Colored[c] = table && table->HasColor();
      this->AnyColored = this->AnyColored || this->Colored[c];
      double source;
      if (s.Opacity == OpacityModel::Transparency)
      {
        source = s.Transparency < 1.0f ? 1.0 / (1.0 - static_cast<double>(s.Transparency))
                                       : std::numeric_limits<double>::infinity();
      }
      else
      {
        source =
          this->Colored[c] ? std::max(1.0, static_cast<double>(table->GetMaximumColor())) : 1.0;
      }
      this->Bound[c] = std::max(source * shadeMax, static_cast<double>(s.BackgroundIntensity));
    }
    this->AllDirectional = true;
    this->LightDirections.clear();
    for (const PhongLight& light : s.Lights)
    {
      this->LightDirections.push_back(Normalized(light.Vector));
      this->AllDirectional = this->AllDirectional && !light.Positional;
    }
  }
};

/// FIP: per channel the first sample above the threshold.
template <class Evaluator>
class FirstIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  FirstIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    const int nc = ray.Settings->Channels;
    this->Pending = static_cast<std::uint8_t>((1u << nc) - 1u);
    std::fill(this->Value, this->Value + nc, 0.0f);
  }
  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->Pending) == 0;
  }
  bool CanSkipRegion(int region) const
  {
    return (this->Ray.Skip->GetRegionOccupancy(region) & this->Pending) == 0;
  }
  /// Every empty block can be skipped (whatever channels are still pending).
  int SkipReach(int block) const { return this->Ray.Skip->GetEmptyReach(block); }
  /// Where a sample can contribute.
  const SkipBox& ContributingBox() const { return this->Ray.Skip->GetOccupiedBox(); }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    const float threshold = this->Ray.Settings->Threshold;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if ((this->Pending >> c & 1u) && v[c] > threshold)
      {
        this->Value[c] = v[c];
        this->Pending = static_cast<std::uint8_t>(this->Pending & ~(1u << c));
        if (this->Depth < 0.0)
        {
          this->Depth = s.Distance;
        }
      }
    }
    return this->Pending != 0 || !this->Ray.Settings->EarlyTermination;
  }
  void Finish(PixelValue& p) const
  {
    std::copy(this->Value, this->Value + this->Ray.Settings->Channels, p.Intensity);
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  std::uint8_t Pending = 0;
  float Value[MaxChannels];
  double Depth = -1.0;
};

/// MIP: per channel the largest sample; Depth where the first one of them is.
template <class Evaluator>
class MaximumIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  MaximumIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    std::fill(this->Max, this->Max + MaxChannels, 0.0f);
    std::fill(this->At, this->At + MaxChannels, -1.0);
  }
  /// A block whose maximum does not exceed the current maximum cannot change it (nor the
  /// position of its first occurrence).
  bool CanSkipBlock(int block) const
  {
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if (this->Ray.Skip->GetMaximum(block, c) > this->Max[c])
      {
        return false;
      }
    }
    return true;
  }
  bool CanSkipRegion(int region) const
  {
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if (this->Ray.Skip->GetRegionMaximum(region, c) > this->Max[c])
      {
        return false;
      }
    }
    return true;
  }
  /// An empty block (below the threshold) can still raise the maximum: no cube of them.
  int SkipReach(int) const { return 0; }
  /// Where a sample can raise a maximum from 0.
  const SkipBox& ContributingBox() const { return this->Ray.Skip->GetPositiveBox(); }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    bool saturated = true;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if (v[c] > this->Max[c])
      {
        this->Max[c] = v[c];
        this->At[c] = s.Distance;
      }
      saturated = saturated && this->Max[c] >= 1.0f;
    }
    return !(saturated && this->Ray.Settings->EarlyTermination);
  }
  void Finish(PixelValue& p) const
  {
    double depth = std::numeric_limits<double>::infinity();
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      p.Intensity[c] = this->Max[c];
      if (this->At[c] >= 0.0)
      {
        depth = std::min(depth, this->At[c]);
      }
    }
    p.Depth = std::isfinite(depth) ? static_cast<float>(depth) : NoDepth;
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  float Max[MaxChannels];
  double At[MaxChannels];
};

/// SIP (sum of v_i ℓ_i) and AIP (that sum / L).
template <class Evaluator>
class SumIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  SumIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    std::fill(this->Sum, this->Sum + MaxChannels, 0.0);
    this->All = static_cast<std::uint8_t>((1u << ray.Settings->Channels) - 1u);
  }
  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->All) == 0;
  }
  bool CanSkipRegion(int region) const
  {
    return (this->Ray.Skip->GetRegionOccupancy(region) & this->All) == 0;
  }
  /// Every empty block can be skipped (whatever channels are still pending).
  int SkipReach(int block) const { return this->Ray.Skip->GetEmptyReach(block); }
  /// Where a sample can contribute.
  const SkipBox& ContributingBox() const { return this->Ray.Skip->GetOccupiedBox(); }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      this->Sum[c] += static_cast<double>(v[c]) * s.Length;
      if (v[c] > 0.0f && this->Depth < 0.0)
      {
        this->Depth = s.Distance;
      }
    }
    return true;
  }
  void Finish(PixelValue& p) const
  {
    const bool average = this->Ray.Settings->Mode == ProjectionMode::AverageIntensity;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      const double value =
        average ? (this->Ray.Length > 0.0 ? this->Sum[c] / this->Ray.Length : 0.0) : this->Sum[c];
      p.Intensity[c] = static_cast<float>(value);
    }
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  double Sum[MaxChannels];
  double Depth = -1.0;
  std::uint8_t All = 0;
};

/**
 * Compositing, eq. 5 (BackToFront) or eq. 6 (FrontToBack) in eq. 5's convention (see
 * confocalCompositing.h). Both classify and shade the same samples in the same order; front to
 * back accumulates as it goes and may stop early, back to front records the samples that
 * contribute (per thread, reused from ray to ray) and runs eq. 5's recursion from the far end.
 */
/// Whether an evaluator approximates gradients that it can also give exactly (ExactGradient():
/// the Hanning fast path).
template <class Evaluator, class = void>
struct HasExactGradient : std::false_type
{
};
template <class Evaluator>
struct HasExactGradient<Evaluator, std::void_t<decltype(&Evaluator::ExactGradient)>>
  : std::true_type
{
};

template <class Evaluator>
class CompositeIntegrator
{
public:
  using EvaluatorType = Evaluator;
  CompositeIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
    , K(*ray.Composite)
    , Record(ray.Record)
  {
    const RenderSettings& s = *ray.Settings;
    this->BackToFrontMode = s.Mode == ProjectionMode::BackToFront;
    this->Active = static_cast<std::uint8_t>((1u << s.Channels) - 1u);
    this->Stride = s.Channels * (this->K.AnyColored ? 5 : 2);
    if (this->BackToFrontMode)
    {
      this->Record->clear();
    }
    for (int c = 0; c < s.Channels; ++c)
    {
      this->Acc[c] = FrontToBack();
      this->RgbI[c][0] = this->RgbI[c][1] = this->RgbI[c][2] = 0.0;
      this->FrontT[c] = 1.0;
    }
  }

  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->Active) == 0;
  }
  bool CanSkipRegion(int region) const
  {
    return (this->Ray.Skip->GetRegionOccupancy(region) & this->Active) == 0;
  }
  /// Every empty block can be skipped (whatever channels are still pending).
  int SkipReach(int block) const { return this->Ray.Skip->GetEmptyReach(block); }
  /// Where a sample can contribute.
  const SkipBox& ContributingBox() const { return this->Ray.Skip->GetOccupiedBox(); }

  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    return this->BackToFrontMode ? this->Remember(s, v) : this->Accumulate(s, v);
  }

  void Finish(PixelValue& p)
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const int nc = settings.Channels;
    const double i0 = static_cast<double>(this->Ray.Background);
    double rgb[3] = { 0.0, 0.0, 0.0 };
    double transmittance = 1.0;
    if (this->BackToFrontMode)
    {
      double I[MaxChannels], T[MaxChannels], C[MaxChannels][3];
      for (int c = 0; c < nc; ++c)
      {
        I[c] = i0;
        T[c] = 1.0;
        for (int k = 0; k < 3; ++k)
        {
          C[c][k] = i0 * static_cast<double>(settings.ChannelColors[c][k]);
        }
      }
      const std::vector<float>& r = *this->Record;
      for (std::size_t end = r.size(); end > 0; end -= static_cast<std::size_t>(this->Stride))
      {
        const float* sample = r.data() + end - this->Stride;
        for (int c = 0; c < nc; ++c)
        {
          const float* e = sample + c * (this->K.AnyColored ? 5 : 2);
          const double t = static_cast<double>(e[1]);
          I[c] = static_cast<double>(e[0]) + t * I[c];
          T[c] *= t;
          if (this->K.AnyColored)
          {
            for (int k = 0; k < 3; ++k)
            {
              C[c][k] = static_cast<double>(e[2 + k]) + t * C[c][k];
            }
          }
        }
      }
      for (int c = 0; c < nc; ++c)
      {
        p.Intensity[c] = static_cast<float>(I[c]);
        p.Transmittance[c] = static_cast<float>(T[c]);
        transmittance *= T[c];
        for (int k = 0; k < 3; ++k)
        {
          const double light =
            this->K.Colored[c] ? C[c][k] : I[c] * static_cast<double>(settings.ChannelColors[c][k]);
          p.ChannelRgb[c][k] = static_cast<float>(light);
          rgb[k] += light;
        }
      }
    }
    else
    {
      for (int c = 0; c < nc; ++c)
      {
        const double I = this->Acc[c].Result(i0);
        p.Intensity[c] = static_cast<float>(I);
        p.Transmittance[c] = static_cast<float>(this->Acc[c].T);
        transmittance *= this->Acc[c].T;
        for (int k = 0; k < 3; ++k)
        {
          const double colour = static_cast<double>(settings.ChannelColors[c][k]);
          const double light =
            this->K.Colored[c] ? this->RgbI[c][k] + this->Acc[c].T * i0 * colour : I * colour;
          p.ChannelRgb[c][k] = static_cast<float>(light);
          rgb[k] += light;
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      p.Rgb[k] = static_cast<float>(rgb[k]);
    }
    p.Alpha = static_cast<float>(1.0 - transmittance);
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  /// Front to back: each channel's slab is added as it is classified (channels are independent),
  /// and a channel stops when what its remaining samples can add is below the tolerance.
  bool Accumulate(const typename Evaluator::Sample& s, const float* v)
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const bool terminate = settings.EarlyTermination && settings.TerminationTolerance > 0.0;
    bool any = false;
    for (int c = 0; c < settings.Channels; ++c)
    {
      SlabSample slab;
      if (!(this->Active >> c & 1u) || !this->Classify(c, v[c], s.Length, slab))
      {
        continue;
      }
      any = true;
      const double T = this->Acc[c].T;
      float factor = 1.0f;
      if (settings.Shade)
      {
        factor = static_cast<float>(this->Shade(s, c, T * Influence(slab)));
        slab.Emission *= factor;
      }
      if (this->K.Colored[c])
      {
        float rgb[3];
        settings.Tables[c]->GetColor(v[c], rgb);
        const float weight = (1.0f - slab.Transparency) * factor;
        for (int k = 0; k < 3; ++k)
        {
          this->RgbI[c][k] += T * static_cast<double>(rgb[k] * weight);
        }
      }
      this->Acc[c].Add(static_cast<double>(slab.Emission), static_cast<double>(slab.Transparency));
      if (terminate && this->Acc[c].T * this->K.Bound[c] < settings.TerminationTolerance)
      {
        this->Active = static_cast<std::uint8_t>(this->Active & ~(1u << c));
      }
    }
    if (any && this->Depth < 0.0)
    {
      this->Depth = s.Distance;
    }
    return !terminate || this->Active != 0;
  }

  /// Back to front: the slabs of every channel of a sample that contributes somewhere are
  /// recorded, for Finish() to run eq. 5's recursion from the far end.
  bool Remember(const typename Evaluator::Sample& s, const float* v)
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const int nc = settings.Channels;
    SlabSample slab[MaxChannels];
    float rgb[MaxChannels][3];
    bool any = false;
    for (int c = 0; c < nc; ++c)
    {
      rgb[c][0] = rgb[c][1] = rgb[c][2] = 0.0f;
      if (!this->Classify(c, v[c], s.Length, slab[c]))
      {
        slab[c] = SlabSample();
        continue;
      }
      any = true;
      float factor = 1.0f;
      if (settings.Shade)
      {
        factor = static_cast<float>(this->Shade(s, c, this->FrontT[c] * Influence(slab[c])));
        slab[c].Emission *= factor;
      }
      this->FrontT[c] *= static_cast<double>(slab[c].Transparency);
      if (this->K.Colored[c])
      {
        settings.Tables[c]->GetColor(v[c], rgb[c]);
        const float weight = (1.0f - slab[c].Transparency) * factor;
        for (float& x : rgb[c])
        {
          x *= weight;
        }
      }
    }
    if (!any)
    {
      return true;
    }
    if (this->Depth < 0.0)
    {
      this->Depth = s.Distance;
    }
    for (int c = 0; c < nc; ++c)
    {
      this->Record->push_back(slab[c].Emission);
      this->Record->push_back(slab[c].Transparency);
      if (this->K.AnyColored)
      {
        this->Record->insert(this->Record->end(), rgb[c], rgb[c] + 3);
      }
    }
    return true;
  }

  /// The sample's slab in channel c; false when it adds nothing (below the threshold, zero
  /// opacity).
  bool Classify(int c, float v, double length, SlabSample& slab) const
  {
    const RenderSettings& s = *this->Ray.Settings;
    if (s.Opacity == OpacityModel::Transparency)
    {
      if (!(v > s.Threshold))
      {
        return false;
      }
      const double fraction =
        length == this->Ray.NominalLength ? 1.0 : length / this->Ray.NominalLength;
      slab = TransparencySample(v, s.Transparency, this->K.LogTransparency, fraction);
      return true;
    }
    const TransferTable& table = *s.Tables[c];
    const float t = length == table.GetFixedLength() ? table.GetFixedTransparency(v)
                                                     : table.GetTransparency(v, length);
    if (!(t < 1.0f))
    {
      return false;
    }
    slab = ExtinctionSample(s.Emission == EmissionModel::Value ? v : 1.0f, t);
    return true;
  }

  /// How much a sample's light factor moves its pixel, per unit of transmittance in front of
  /// it: its emission (grey) or opacity (colour), whichever is larger.
  static double Influence(const SlabSample& slab)
  {
    return std::max(
      static_cast<double>(slab.Emission), 1.0 - static_cast<double>(slab.Transparency));
  }

  /// Eq. 1 at the sample, with N = -grad G / |grad G| in world units (pointing out of bright
  /// structures), V towards the eye. `influence`: how much the light factor moves the pixel.
  double Shade(const typename Evaluator::Sample& s, int c, double influence) const
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const Vec3 view = -this->Ray.Direction;
    Vec3 g;
    double g2 = 0.0;
    if constexpr (HasExactGradient<Evaluator>::value)
    {
      // The exact path's normal near the eye where the fast one could move the pixel by more
      // than NormalInfluence, or near the two-sided flip (HanningContext); the former without
      // the fast one.
      const HanningContext& h = *this->Ray.Hanning;
      const double bound = this->Eval.Bound(s);
      bool exact = h.NormalInfluence > 0.0 && bound >= h.NormalNearBound &&
        influence * bound > h.NormalInfluence;
      if (!exact)
      {
        g = this->Ray.Geometry->GradientToWorld(this->Eval.Gradient(s, c));
        g2 = Dot(g, g);
        if (h.NormalMargin > 0.0)
        {
          const double margin = std::min(h.NormalMargin, h.NormalShare * bound);
          const double along = Dot(g, view);
          exact = along * along < margin * margin * g2;
        }
      }
      if (exact)
      {
        g = this->Ray.Geometry->GradientToWorld(this->Eval.ExactGradient(s, c));
        g2 = Dot(g, g);
      }
    }
    else
    {
      (void)influence;
      g = this->Ray.Geometry->GradientToWorld(this->Eval.Gradient(s, c));
      g2 = Dot(g, g);
    }
    const Vec3 n = g2 > 1e-30 ? g * (-1.0 / std::sqrt(g2)) : Vec3();
    const int nl = static_cast<int>(settings.Lights.size());
    if (this->K.AllDirectional)
    {
      // Directions are known: avoid normalising them per sample.
      double intensity = settings.Material.Ambient * settings.Material.AmbientIntensity;
      if (!(g2 > 1e-30))
      {
        return intensity;
      }
      Vec3 normal = n;
      if (settings.TwoSidedLighting && Dot(normal, view) < 0.0)
      {
        normal = -normal;
      }
      for (int i = 0; i < nl; ++i)
      {
        intensity += PhongLightTerm(normal, view, this->K.LightDirections[i],
          settings.Lights[i].Intensity, settings.Material);
      }
      return intensity;
    }
    const Vec3 point = this->Ray.Geometry->IndexToPoint(Evaluator::IndexPoint(s));
    return PhongIntensity(
      n, view, point, settings.Lights.data(), nl, settings.Material, settings.TwoSidedLighting);
  }

  const RayContext& Ray;
  Evaluator Eval;
  const CompositeConstants& K;
  std::vector<float>* Record;
  FrontToBack Acc[MaxChannels];
  double RgbI[MaxChannels][3];
  double FrontT[MaxChannels]; ///< back to front: the transmittance in front of the sample
  double Depth = -1.0;
  std::uint8_t Active = 0;
  int Stride = 2;
  bool BackToFrontMode = false;
};

} // namespace confocal::rendering

#endif

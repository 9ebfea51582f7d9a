#include "confocalPieceCompositing.h"

#include "confocalPseudocolor.h"
#include "confocalRayBox.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace confocal::rendering
{

namespace
{
/// The part [t0, t1] of the ray (index-space start p, direction d) inside a box; false if none.
bool Clip(const Vec3& p, const Vec3& d, const double box[6], double& t0, double& t1)
{
  const double lo[3] = { box[0], box[2], box[4] }, hi[3] = { box[1], box[3], box[5] };
  t0 = 0.0;
  t1 = std::numeric_limits<double>::infinity();
  return ClipRayToBox(p.V, d.V, lo, hi, t0, t1);
}

/// A pixel's ray in the whole volume's index space, as the caster makes it, and its part in
/// the whole volume.
struct WholeRay
{
  Vec3 P, D;
  bool InVolume = false;
  double W0 = 0.0, W1 = 0.0;

  WholeRay(const VolumeGeometry& whole, const RayCamera& camera, int i, int j)
  {
    Vec3 origin, direction;
    camera.PixelRay(i, j, origin, direction);
    this->P = whole.PointToIndex(origin);
    this->D = whole.VectorToIndex(direction);
    SnapAxisParallelRay(this->P, this->D);
    this->InVolume = Clip(this->P, this->D, whole.Whole, this->W0, this->W1);
  }

  /// The pieces it crosses, nearest first (indices into `pieces`).
  void Order(const PieceImage* const* pieces, std::size_t count,
    std::vector<std::pair<double, std::size_t>>& order) const
  {
    order.clear();
    for (std::size_t k = 0; k < count && this->InVolume; ++k)
    {
      double t0, t1;
      if (Clip(this->P, this->D, pieces[k]->Box, t0, t1) && t1 > t0)
      {
        order.emplace_back(t0, k);
      }
    }
    std::sort(order.begin(), order.end());
  }
};

/// What the pieces a ray crosses add up to, piece after piece in ray order (see the header):
/// what one piece of the same rays would hold.
struct RayAccumulation
{
  float Value[MaxChannels], Transmittance[MaxChannels], Light[MaxChannels][3];
  bool Found[MaxChannels];
  float MaxDepth[MaxChannels]; ///< MIP: the depth of the piece holding the channel's maximum
  float First = NoDepth;       ///< the other modes: the nearest contributing sample

  explicit RayAccumulation(int nc)
  {
    for (int c = 0; c < nc; ++c)
    {
      this->Value[c] = 0.0f;
      this->Transmittance[c] = 1.0f;
      this->Light[c][0] = this->Light[c][1] = this->Light[c][2] = 0.0f;
      this->Found[c] = false;
      this->MaxDepth[c] = NoDepth;
    }
  }

  void Add(const PieceImage& piece, std::size_t pixel, ProjectionMode mode, int nc, bool depth)
  {
    const float* v = piece.Intensity + pixel * nc;
    const float pd = depth ? piece.Depth[pixel] : NoDepth;
    if (this->First < 0.0f && pd >= 0.0f && mode != ProjectionMode::MaximumIntensity)
    {
      this->First = pd;
    }
    for (int c = 0; c < nc; ++c)
    {
      switch (mode)
      {
        case ProjectionMode::BackToFront:
        case ProjectionMode::FrontToBack:
        {
          const float* t = piece.Transmittance + pixel * nc;
          const float* rgb = piece.ChannelRgb + 3 * (pixel * nc + c);
          this->Value[c] += this->Transmittance[c] * v[c];
          for (int k = 0; k < 3; ++k)
          {
            this->Light[c][k] += this->Transmittance[c] * rgb[k];
          }
          this->Transmittance[c] *= t[c];
          break;
        }
        case ProjectionMode::MaximumIntensity:
          if (v[c] > this->Value[c])
          {
            this->Value[c] = v[c];
            this->MaxDepth[c] = pd;
          }
          break;
        case ProjectionMode::SumIntensity:
        case ProjectionMode::AverageIntensity:
          this->Value[c] += v[c];
          break;
        case ProjectionMode::FirstIntensity:
          if (!this->Found[c] && v[c] > 0.0f)
          {
            this->Value[c] = v[c];
            this->Found[c] = true;
          }
          break;
      }
    }
  }

  /// The depth of the pixel: the nearest contributing sample, for MIP the nearest of the depths
  /// of the pieces holding the channels' maxima.
  float Depth(ProjectionMode mode, int nc) const
  {
    float first = this->First;
    for (int c = 0; c < nc && mode == ProjectionMode::MaximumIntensity; ++c)
    {
      if (this->MaxDepth[c] >= 0.0f && (first < 0.0f || this->MaxDepth[c] < first))
      {
        first = this->MaxDepth[c];
      }
    }
    return first;
  }
};

/// Whether `target` and every piece have depths.
bool HaveDepth(const float* targetDepth, const PieceImage* const* pieces, std::size_t count)
{
  bool depth = targetDepth != nullptr;
  for (std::size_t k = 0; k < count; ++k)
  {
    depth = depth && pieces[k]->Depth;
  }
  return depth;
}
} // namespace

void ComposePieces(const VolumeGeometry& whole, const RayCamera& camera,
  const RenderSettings& settings, const std::vector<PieceImage>& pieces, const RenderTarget& target)
{
  const int nc = settings.Channels;
  const ProjectionMode mode = settings.Mode;
  std::vector<const PieceImage*> list;
  for (const PieceImage& piece : pieces)
  {
    list.push_back(&piece);
  }
  const bool depth = HaveDepth(target.Depth, list.data(), list.size());
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(pieces.size());
  for (int j = 0; j < target.Height; ++j)
  {
    for (int i = 0; i < target.Width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * target.Width + i;
      const WholeRay ray(whole, camera, i, j);
      ray.Order(list.data(), list.size(), order);
      RayAccumulation sum(nc);
      for (const auto& entry : order)
      {
        sum.Add(pieces[entry.second], pixel, mode, nc, depth);
      }

      float* value = sum.Value;
      float* rgba = target.Rgba + 4 * pixel;
      if (settings.IsCompositing())
      {
        // The light from behind, where it enters (see the file comment).
        const bool lit = ray.InVolume || settings.BackgroundEverywhere;
        const float i0 = lit ? settings.BackgroundIntensity : 0.0f;
        double rgb[3] = { 0.0, 0.0, 0.0 }, t = 1.0;
        for (int c = 0; c < nc; ++c)
        {
          const float transmittance = sum.Transmittance[c];
          value[c] += transmittance * i0;
          for (int k = 0; k < 3; ++k)
          {
            rgb[k] += static_cast<double>(sum.Light[c][k]) +
              static_cast<double>(transmittance * i0) *
                static_cast<double>(settings.ChannelColors[c][k]);
          }
          t *= static_cast<double>(transmittance);
        }
        for (int k = 0; k < 3; ++k)
        {
          rgba[k] = static_cast<float>(rgb[k]);
        }
        rgba[3] = static_cast<float>(1.0 - t);
      }
      else
      {
        if (mode == ProjectionMode::AverageIntensity)
        {
          const double length = ray.InVolume ? ray.W1 - ray.W0 : 0.0;
          for (int c = 0; c < nc; ++c)
          {
            value[c] =
              length > 0.0 ? static_cast<float>(static_cast<double>(value[c]) / length) : 0.0f;
          }
        }
        const Rgb mixed = MixChannels(value, settings.ChannelColors, nc);
        std::copy(mixed.begin(), mixed.end(), rgba);
        rgba[3] = 1.0f;
      }
      std::copy(value, value + nc, target.Intensity + pixel * nc);
      if (target.Depth)
      {
        target.Depth[pixel] = depth ? sum.Depth(mode, nc) : NoDepth;
      }
    }
  }
}

void MergePieces(const VolumeGeometry& whole, const RayCamera& camera,
  const RenderSettings& settings, const PieceImage& first, const PieceImage& second,
  const RenderTarget& target, double box[6])
{
  const int nc = settings.Channels;
  const ProjectionMode mode = settings.Mode;
  const PieceImage* const pair[2] = { &first, &second };
  const bool depth = HaveDepth(target.Depth, pair, 2);
  std::vector<std::pair<double, std::size_t>> order;
  for (int j = 0; j < target.Height; ++j)
  {
    for (int i = 0; i < target.Width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * target.Width + i;
      const WholeRay ray(whole, camera, i, j);
      ray.Order(pair, 2, order);
      RayAccumulation sum(nc);
      for (const auto& entry : order)
      {
        sum.Add(*pair[entry.second], pixel, mode, nc, depth);
      }
      std::copy(sum.Value, sum.Value + nc, target.Intensity + pixel * nc);
      std::copy(sum.Transmittance, sum.Transmittance + nc, target.Transmittance + pixel * nc);
      for (int c = 0; c < nc; ++c)
      {
        std::copy(sum.Light[c], sum.Light[c] + 3, target.ChannelRgb + 3 * (pixel * nc + c));
      }
      if (target.Depth)
      {
        target.Depth[pixel] = depth ? sum.Depth(mode, nc) : NoDepth;
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    box[2 * a] = std::min(first.Box[2 * a], second.Box[2 * a]);
    box[2 * a + 1] = std::max(first.Box[2 * a + 1], second.Box[2 * a + 1]);
  }
}

} // namespace confocal::rendering

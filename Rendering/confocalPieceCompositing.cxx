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
}

void ComposePieces(const VolumeGeometry& whole, const RayCamera& camera,
  const RenderSettings& settings, const std::vector<PieceImage>& pieces, const RenderTarget& target)
{
  const int nc = settings.Channels;
  const bool composite = settings.IsCompositing();
  const ProjectionMode mode = settings.Mode;
  bool depth = target.Depth != nullptr;
  for (const PieceImage& piece : pieces)
  {
    depth = depth && piece.Depth;
  }
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(pieces.size());
  for (int j = 0; j < target.Height; ++j)
  {
    for (int i = 0; i < target.Width; ++i)
    {
      const std::size_t pixel = static_cast<std::size_t>(j) * target.Width + i;
      // The ray in the whole volume's index space, as the caster makes it.
      Vec3 origin, direction;
      camera.PixelRay(i, j, origin, direction);
      Vec3 p = whole.PointToIndex(origin);
      Vec3 d = whole.VectorToIndex(direction);
      SnapAxisParallelRay(p, d);
      double w0 = 0.0, w1 = 0.0;
      const bool inVolume = Clip(p, d, whole.Whole, w0, w1);
      // The pieces it crosses, nearest first.
      order.clear();
      for (std::size_t k = 0; k < pieces.size(); ++k)
      {
        double t0, t1;
        if (inVolume && Clip(p, d, pieces[k].Box, t0, t1) && t1 > t0)
        {
          order.emplace_back(t0, k);
        }
      }
      std::sort(order.begin(), order.end());

      float value[MaxChannels], transmittance[MaxChannels], light[MaxChannels][3];
      float first = NoDepth;
      for (int c = 0; c < nc; ++c)
      {
        value[c] = 0.0f;
        transmittance[c] = 1.0f;
        light[c][0] = light[c][1] = light[c][2] = 0.0f;
      }
      bool found[MaxChannels] = {};
      float maxDepth[MaxChannels];
      std::fill(maxDepth, maxDepth + MaxChannels, NoDepth);
      for (const auto& entry : order)
      {
        const PieceImage& piece = pieces[entry.second];
        const float* v = piece.Intensity + pixel * nc;
        const float pd = depth ? piece.Depth[pixel] : NoDepth;
        if (first < 0.0f && pd >= 0.0f && mode != ProjectionMode::MaximumIntensity)
        {
          first = pd;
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
              value[c] += transmittance[c] * v[c];
              for (int k = 0; k < 3; ++k)
              {
                light[c][k] += transmittance[c] * rgb[k];
              }
              transmittance[c] *= t[c];
              break;
            }
            case ProjectionMode::MaximumIntensity:
              if (v[c] > value[c])
              {
                value[c] = v[c];
                maxDepth[c] = pd;
              }
              break;
            case ProjectionMode::SumIntensity:
            case ProjectionMode::AverageIntensity:
              value[c] += v[c];
              break;
            case ProjectionMode::FirstIntensity:
              if (!found[c] && v[c] > 0.0f)
              {
                value[c] = v[c];
                found[c] = true;
              }
              break;
          }
        }
      }

      float* rgba = target.Rgba + 4 * pixel;
      if (composite)
      {
        // The light from behind, where it enters (see the file comment).
        const bool lit = inVolume || settings.BackgroundEverywhere;
        const float i0 = lit ? settings.BackgroundIntensity : 0.0f;
        double rgb[3] = { 0.0, 0.0, 0.0 }, t = 1.0;
        for (int c = 0; c < nc; ++c)
        {
          value[c] += transmittance[c] * i0;
          for (int k = 0; k < 3; ++k)
          {
            rgb[k] += static_cast<double>(light[c][k]) +
              static_cast<double>(transmittance[c] * i0) *
                static_cast<double>(settings.ChannelColors[c][k]);
          }
          t *= static_cast<double>(transmittance[c]);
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
          const double length = inVolume ? w1 - w0 : 0.0;
          for (int c = 0; c < nc; ++c)
          {
            value[c] =
              length > 0.0 ? static_cast<float>(static_cast<double>(value[c]) / length) : 0.0f;
          }
        }
        if (mode == ProjectionMode::MaximumIntensity)
        {
          for (int c = 0; c < nc; ++c)
          {
            if (maxDepth[c] >= 0.0f && (first < 0.0f || maxDepth[c] < first))
            {
              first = maxDepth[c];
            }
          }
        }
        const Rgb mixed = MixChannels(value, settings.ChannelColors, nc);
        std::copy(mixed.begin(), mixed.end(), rgba);
        rgba[3] = 1.0f;
      }
      std::copy(value, value + nc, target.Intensity + pixel * nc);
      if (target.Depth)
      {
        target.Depth[pixel] = depth ? first : NoDepth;
      }
    }
  }
}

} // namespace confocal::rendering

/**
 * @file confocalRayCaster.h
 * @brief Direct volume rendering along arbitrary rays: one pixel per ray, image tiles on demand.
 *
 * For each pixel, RayCaster takes the camera ray (confocalRayCamera.h), clips it to the volume
 * box in index space (confocalRayBox.h), walks it with one of the three traversals
 * (confocalVoxelTraversal.h) and hands every sample to an integrator:
 *
 *   traversal -> sample evaluation (values, gradient) -> classification -> accumulation
 *
 * - sample evaluation (VoxelEvaluator, TrilinearEvaluator) reads the voxels in place
 *   (confocalVolumeSampler.h); with the paper's neighbourhood filter (eq. 14-16) the Hanning
 *   evaluators replace them: the exact path sums the (2n+1)^3 neighbours of every sample, the
 *   fast path reads the volume pre-filtered along the view direction (confocalHanningSampler.h,
 *   confocalFilteredVolume.h);
 * - the integrators implement the modes: FIP (the first sample above the threshold, its value),
 *   MIP (the largest sample), SIP (sum of v_i ℓ_i, ℓ_i the world length a sample stands for),
 *   AIP (SIP / L with L the length of the ray inside the volume: the mean along the ray), and
 *   compositing (confocalCompositing.h) back to front (eq. 5) or front to back (eq. 6), with the
 *   transparency model or the transfer-function model and optional Phong shading (eq. 1);
 * - each channel is integrated on its own.
 *
 * The pixel loop is templated on the scalar type, the traversal and the mode; a pixel depends
 * on nothing but its ray, so any tiling and any number of threads give the same image, bit for
 * bit. Work done per sample is only what the mode needs (no gradient unless shading), rays stop
 * early (FIP hit, MIP at the top of the range, front-to-back opacity saturated: see
 * RemainingContributionBound) and blocks that cannot contribute are skipped (SkipGrid).
 * The parts: confocalRenderSettings.h (what decides the picture), confocalSkipGrid.h (empty
 * space), confocalSampleEvaluators.h (sample evaluation), confocalRayIntegrators.h (the modes).
 * VTK-free: the VTK adapters are vtkConfocalRayCastFilter and vtkConfocalVolumeMapper, both over
 * vtkConfocalRayCastEngine.
 */
#ifndef confocalRayCaster_h
#define confocalRayCaster_h

#include "confocalRayBox.h"
#include "confocalRayCamera.h"
#include "confocalRayIntegrators.h"
#include "confocalRenderSettings.h"
#include "confocalSampleEvaluators.h"
#include "confocalSkipGrid.h"
#include "confocalVolumeGeometry.h"
#include "confocalVolumeSampler.h"
#include "confocalVoxelTraversal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace confocal::rendering
{

/// Renders image tiles of one view of one volume; see the file comment.
template <typename T>
class RayCaster
{
public:
  /// `skip` may be null (no empty-space skipping). With the Hanning filter on
  /// (settings.Hanning), `hanning` is required (and its FilteredVolume for the fast path); the
  /// skip grid must then come from a block grid with an apron of N points. The objects must
  /// outlive the caster.
  RayCaster(const VolumeView<T>& view, const VolumeGeometry& geometry, const RayCamera& camera,
    const RenderSettings& settings, const SkipGrid* skip, const HanningContext* hanning = nullptr)
    : View(view)
    , Geometry(geometry)
    , Camera(camera)
    , Settings(settings)
    , Skip(settings.SkipEmptySpace ? skip : nullptr)
    , Hanning(settings.Hanning.Active() ? hanning : nullptr)
    , Piece(geometry.IsPiece())
  {
    this->Composite.Prepare(settings);
  }

  /// Renders the pixels [x0, x1) x [y0, y1). `scratch` holds the calling thread's buffers
  /// (grown as needed, reused).
  void RenderTile(
    int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    const bool filtered = this->Hanning != nullptr;
    const bool fast = filtered && this->Hanning->Fast != nullptr;
    switch (this->Settings.Traversal)
    {
      case TraversalMethod::Bresenham:
        this->RenderVoxelTile<BresenhamTraversal>(filtered, fast, x0, x1, y0, y1, target, scratch);
        break;
      case TraversalMethod::Exact:
        this->RenderVoxelTile<ExactTraversal>(filtered, fast, x0, x1, y0, y1, target, scratch);
        break;
      case TraversalMethod::Trilinear:
        if (fast)
        {
          this->RenderTileWith<UniformTraversal, HanningFastTrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        else if (filtered)
        {
          this->RenderTileWith<UniformTraversal, HanningExactTrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        else
        {
          this->RenderTileWith<UniformTraversal, TrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        break;
    }
  }

  /// The world ray of pixel (i, j) clipped to the volume, in index space; false if it misses.
  bool PixelRay(int i, int j, Vec3& origin, Vec3& direction, IndexRay& ray) const
  {
    this->Camera.PixelRay(i, j, origin, direction);
    Vec3 p = this->Geometry.PointToIndex(origin);
    Vec3 d = this->Geometry.VectorToIndex(direction);
    SnapAxisParallelRay(p, d);
    // The whole volume's part of the ray, and (for a piece of a volume) the part this data's
    // own voxels traverse.
    const VolumeGeometry& g = this->Geometry;
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = g.Whole[2 * a];
      hi[a] = g.Whole[2 * a + 1];
    }
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    if (!ClipRayToBox(p.V, d.V, lo, hi, t0, t1))
    {
      return false;
    }
    ray.Piece = this->Piece;
    ray.Origin = p;
    ray.WholeT0 = t0;
    ray.WholeT1 = t1;
    if (this->Piece)
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = g.Traverse[2 * a];
        hi[a] = g.Traverse[2 * a + 1];
      }
      t0 = 0.0;
      t1 = std::numeric_limits<double>::infinity();
      if (!ClipRayToBox(p.V, d.V, lo, hi, t0, t1))
      {
        return false;
      }
    }
    ray.Entry = p + t0 * d;
    ray.Direction = d;
    ray.T0 = t0;
    ray.T1 = t1;
    return true;
  }

private:
  template <class Traversal>
  void RenderVoxelTile(bool filtered, bool fast, int x0, int x1, int y0, int y1,
    const RenderTarget& target, RayScratch& scratch) const
  {
    if (fast)
    {
      this->RenderTileWith<Traversal, HanningFastVoxelEvaluator<T>>(
        x0, x1, y0, y1, target, scratch);
    }
    else if (filtered)
    {
      this->RenderTileWith<Traversal, HanningExactVoxelEvaluator<T>>(
        x0, x1, y0, y1, target, scratch);
    }
    else
    {
      this->RenderTileWith<Traversal, VoxelEvaluator<T>>(x0, x1, y0, y1, target, scratch);
    }
  }

  template <class Traversal, class Evaluator>
  void RenderTileWith(
    int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    switch (this->Settings.Mode)
    {
      case ProjectionMode::FirstIntensity:
        this->Loop<Traversal, FirstIntensityIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::MaximumIntensity:
        this->Loop<Traversal, MaximumIntensityIntegrator<Evaluator>>(
          x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::SumIntensity:
      case ProjectionMode::AverageIntensity:
        this->Loop<Traversal, SumIntensityIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::BackToFront:
      case ProjectionMode::FrontToBack:
        this->Loop<Traversal, CompositeIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
    }
  }

  template <class Traversal, class Integrator>
  void Loop(int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    const BlockLayout* layout = this->Skip ? &this->Skip->GetLayout() : nullptr;
    const int nc = this->Settings.Channels;
    RayContext context;
    context.Settings = &this->Settings;
    context.Skip = this->Skip;
    context.Geometry = &this->Geometry;
    context.Composite = &this->Composite;
    context.Record = &scratch.Record;
    context.Hanning = this->Hanning;
    context.Window = &scratch.Window;
    context.Taps = &scratch.Taps;
    context.Bricks = &scratch.Bricks;
    const bool composite = this->Settings.Mode == ProjectionMode::BackToFront ||
      this->Settings.Mode == ProjectionMode::FrontToBack;
    const float background = this->Settings.BackgroundIntensity;
    for (int j = y0; j < y1; ++j)
    {
      for (int i = x0; i < x1; ++i)
      {
        const std::size_t index = static_cast<std::size_t>(j) * target.Width + i;
        PixelValue pixel;
        IndexRay ray;
        bool hit = this->PixelRay(i, j, context.Origin, context.Direction, ray);
        // The light from behind enters where the ray leaves the whole volume: a piece of it
        // sees that light only if its part of the ray reaches that far, and never where its
        // own voxels are missed (the piece that has them, or whoever composites, adds it).
        const bool farSide = hit ? !this->Piece || ray.T1 >= ray.WholeT1 : !this->Piece;
        bool blocked = false; // by opaque geometry in front of the far side of the volume
        if (hit && target.MaxDistance)
        {
          const double stop = static_cast<double>(target.MaxDistance[index]);
          blocked = stop < ray.T1;
          hit = stop > ray.T0;
          ray.T1 = std::min(ray.T1, stop);
        }
        const bool lit = (!blocked || this->Settings.BackgroundEverywhere) && farSide;
        context.Background = lit ? background : 0.0f;
        if (hit)
        {
          context.Length = ray.T1 - ray.T0;
          Traversal traversal;
          this->SetupTraversal(traversal, ray, context);
          Integrator integrator(context, typename Integrator::EvaluatorType(this->View, context));
          // A ray that meets no block its samples could change skips them all at once.
          if (!layout || RayMayMeetBox(ray, integrator.ContributingBox()))
          {
            traversal.Walk(integrator, layout);
          }
          integrator.Finish(pixel);
          if (!composite)
          {
            pixel.Alpha = 1.0f;
            MixInto(pixel, nc);
          }
        }
        else
        {
          this->Miss(pixel, composite,
            blocked || !farSide || !this->Settings.BackgroundEverywhere ? 0.0f : background);
        }
        std::copy(pixel.Intensity, pixel.Intensity + nc, target.Intensity + index * nc);
        float* rgba = target.Rgba + 4 * index;
        rgba[0] = pixel.Rgb[0];
        rgba[1] = pixel.Rgb[1];
        rgba[2] = pixel.Rgb[2];
        rgba[3] = pixel.Alpha;
        if (target.Depth)
        {
          target.Depth[index] = pixel.Depth;
        }
        if (target.Transmittance)
        {
          float* t = target.Transmittance + index * nc;
          float* light = target.ChannelRgb ? target.ChannelRgb + 3 * index * nc : nullptr;
          for (int c = 0; c < nc; ++c)
          {
            const bool traced = hit && composite;
            t[c] = traced ? pixel.Transmittance[c] : 1.0f; // (a miss lets all light through)
            for (int k = 0; k < 3 && light; ++k)
            {
              light[3 * c + k] = traced ? pixel.ChannelRgb[c][k] : 0.0f;
            }
          }
        }
      }
    }
  }

  void SetupTraversal(BresenhamTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    if (ray.Piece)
    {
      // The whole ray's walk, restricted to this piece's voxels.
      IndexRay whole = ray;
      whole.Entry = ray.Origin + ray.WholeT0 * ray.Direction;
      whole.T0 = ray.WholeT0;
      whole.T1 = ray.WholeT1;
      t.SetPiece(this->Geometry.Whole, this->Geometry.Traverse);
      t.Setup(whole, this->Geometry.Dims);
    }
    else
    {
      t.Setup(ray, this->Geometry.Dims);
    }
    context.NominalLength = t.GetSampleLength();
  }
  void SetupTraversal(ExactTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    t.Setup(ray, this->Geometry.Dims);
    context.NominalLength = t.GetNominalLength();
  }
  void SetupTraversal(UniformTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    t.Setup(ray, this->Settings.SampleDistance, this->Geometry.Dims);
    context.NominalLength = this->Settings.SampleDistance;
  }

  /// RGB of a projection: sum over channels of colour times value.
  void MixInto(PixelValue& pixel, int nc) const
  {
    const Rgb rgb = MixChannels(pixel.Intensity, this->Settings.ChannelColors, nc);
    std::copy(rgb.begin(), rgb.end(), pixel.Rgb);
  }

  /// A ray that misses the volume: nothing for the projections; the light from behind,
  /// `background` (I0 or 0, see RenderSettings::BackgroundEverywhere), for compositing (with
  /// opacity 0).
  void Miss(PixelValue& pixel, bool composite, float background) const
  {
    const int nc = this->Settings.Channels;
    const float i0 = composite ? background : 0.0f;
    std::fill(pixel.Intensity, pixel.Intensity + nc, i0);
    this->MixInto(pixel, nc);
    pixel.Alpha = composite ? 0.0f : 1.0f;
    pixel.Depth = NoDepth;
  }

  const VolumeView<T>& View;
  const VolumeGeometry& Geometry;
  const RayCamera& Camera;
  const RenderSettings& Settings;
  const SkipGrid* Skip;
  const HanningContext* Hanning;
  const bool Piece; ///< the data is a piece of a larger volume (Geometry.Traverse, Whole)
  CompositeConstants Composite;
};

} // namespace confocal::rendering

#endif

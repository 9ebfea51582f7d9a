/**
 * @file confocalPhongTracer.h
 * @brief The recursive Phong ray tracer of the paper's Fig. 5 (§2.2): eq. 1 at every surface a
 * ray meets, hard shadows, mirror reflection to a given depth.
 *
 * The intensity a ray brings back with at most `depth` surface interactions is
 *
 *   T(ray, 0) = 0,
 *   T(ray, k) = B                                            if the ray meets nothing,
 *   T(ray, k) = E(P, V) + s * T(reflected ray from P, k - 1)  if it meets a surface first at P,
 *
 * with B the scene's background, V = -direction the unit vector from P back along the ray, s
 * the surface's specular coefficient and the reflected ray leaving P in the mirror direction
 * D - 2 (D . N) N (Whitted's model, with s as the mirror weight). E is eq. 1, evaluated by
 * confocal::rendering::PhongIntensity (Rendering/confocalPhong.h) with the lights that reach P: a
 * light counts when it is in front of the surface (L . N > 0) and no object lies between P and it.
 * So depth 0 brings back nothing (a black picture), depth 1 is eq. 1 with shadows and no
 * reflection, depth 5 is the paper's Fig. 5.
 *
 * The objects are opaque and convex and nothing is refracted, so a ray leaving a surface cannot
 * meet that surface again: secondary rays skip the object they leave instead of using an
 * epsilon offset (no self-shadowing "acne", no light leaking through thin gaps). Because there
 * is no refraction a ray has one successor, and the recursion is a loop. Normals face the ray's
 * origin (the floor is seen from both sides); rays must start outside every ball, which holds
 * for every secondary ray when the eye is outside every ball (RenderPicture checks it).
 * VTK-free; the picture is the same for any number of threads.
 */
#ifndef confocalPhongTracer_h
#define confocalPhongTracer_h

#include "confocalPhongScene.h"
#include "confocalRayCamera.h" // rendering::RayCamera, rendering::ViewParameters
#include "confocalRayIntersection.h"

#include <string>
#include <vector>

namespace confocal
{

/// Where a ray first meets a surface.
struct SurfaceHit
{
  double T = 0.0;  ///< distance along the ray
  int Object = -1; ///< ball index, or the number of balls for the floor
  Vec3 Point;
  Vec3 Normal; ///< unit, facing the ray's origin
  const rendering::PhongMaterial* Material = nullptr;
};

class PhongTracer
{
public:
  /// Throws std::invalid_argument with ValidateScene's sentence when the scene is not usable.
  explicit PhongTracer(PhongScene scene);

  const PhongScene& GetScene() const { return this->Scene; }
  /// The object index SurfaceHit::Object gives the floor.
  int FloorIndex() const { return static_cast<int>(this->Scene.Spheres.size()); }

  /// The nearest surface at t > 0, ignoring object `skip` (the one the ray leaves; -1: none).
  bool FindNearestHit(const Ray& ray, int skip, SurfaceHit& hit) const;
  /// Whether an object other than `skip` lies between p and the light (before it, for a
  /// positional light; anywhere along the direction, for a directional one).
  bool IsShadowed(const Vec3& p, const rendering::PhongLight& light, int skip) const;
  /// Eq. 1 at the hit seen from the unit direction `toViewer`, with the lights that reach it.
  double LocalIntensity(const SurfaceHit& hit, const Vec3& toViewer) const;
  /// T(ray, depth) of the file comment. The ray's origin must lie outside every ball.
  double Trace(Ray ray, int depth) const;

  /// An empty string when `eye` is outside every ball, otherwise a sentence naming the ball.
  std::string ValidateEye(const Vec3& eye) const;
  /// Rows [rowBegin, rowEnd) of a width x height picture, row 0 at the top, into `rows`
  /// ((rowEnd - rowBegin) * width values, row by row). `camera` was made for width x height.
  void RenderRows(const rendering::RayCamera& camera, int width, int height, int depth,
    int rowBegin, int rowEnd, float* rows) const;

private:
  PhongScene Scene;
};

/// The largest number of rays per side of a pixel RenderPicture takes.
constexpr int MaximumSamples = 16;

/**
 * The width x height picture T(primary ray, depth) of `view`, row 0 at the top, computed by
 * `threads` threads (>= 1) that take the rows in turn. samples = 1 sends one ray through each
 * pixel centre (the paper's method); samples = k averages a regular k x k grid of rays over the
 * pixel (the centres of the pixels of the k times finer picture), which removes the moire of
 * the distant floor. Throws std::invalid_argument when the view is not usable for that size
 * (rendering::RayCamera::Validate), the eye is inside a ball or samples is not in [1,
 * MaximumSamples].
 */
std::vector<float> RenderPicture(const PhongTracer& tracer, const rendering::ViewParameters& view,
  int width, int height, int depth, int threads = 1, int samples = 1);

} // namespace confocal

#endif

/**
 * @file confocalPhongScene.h
 * @brief What the Phong ray tracer renders: opaque balls, an optional chequered floor, lights;
 * and the scene of the paper's Fig. 5 (five balls lit by three lights, §2.2).
 *
 * Every surface carries the material of eq. 1 (confocal::rendering::PhongMaterial: a, d, s, h and
 * the ambient intensity Ia); its specular coefficient s is also the weight of the light it mirrors
 * (see confocalPhongTracer.h). World units are arbitrary; y is up. VTK-free.
 */
#ifndef confocalPhongScene_h
#define confocalPhongScene_h

#include "confocalPhong.h"     // PhongMaterial, PhongLight (Rendering/, header-only)
#include "confocalRayCamera.h" // ViewParameters
#include "confocalVec3.h"

#include <string>
#include <vector>

namespace confocal
{

struct Sphere
{
  Vec3 Centre;
  double Radius = 1.0;
  rendering::PhongMaterial Material;
};

/**
 * The horizontal plane y = Height, in squares of side Square: square (floor(x / Square),
 * floor(z / Square)) = (i, k) has the material Light when i + k is even, Dark when it is odd.
 * Both of its sides are surfaces.
 */
struct CheckerFloor
{
  double Height = 0.0;
  double Square = 1.0;
  rendering::PhongMaterial Light;
  rendering::PhongMaterial Dark;

  const rendering::PhongMaterial& MaterialAt(const Vec3& p) const;
};

struct PhongScene
{
  std::vector<Sphere> Spheres;
  bool HasFloor = false;
  CheckerFloor Floor;
  std::vector<rendering::PhongLight> Lights;
  double Background = 0.0; ///< the intensity brought back by a ray that leaves the scene
};

/// Lights a scene may have (the tracer gathers the unshadowed ones on the stack).
constexpr int MaximumNumberOfLights = 16;

/**
 * An empty string when the scene can be traced; otherwise a sentence saying what is wrong:
 * a non-finite number, a radius or floor square <= 0, a material coefficient a, d or s outside
 * [0, 1] (s <= 1 keeps the mirrored light from growing), h or Ia negative, a light of negative
 * intensity or a directional light without direction, more than MaximumNumberOfLights lights.
 */
std::string ValidateScene(const PhongScene& scene);

/**
 * The scene of Fig. 5, with the caption's numbers: lights I1 = I2 = 0.25, I3 = 0.2, ambient
 * Ia = 0.3; the big ball s = 0.7, d = 0.2, a = 0.1; the four smaller ones from the left
 * (s, d, a) = (0.8, 0.15, 0.05), (0.6, 0.3, 0.1), (0.4, 0.4, 0.2), (0.1, 0.4, 0.5). The caption
 * gives no geometry, no shininess, no floor: those are ours (docs/phong-spheres.md).
 */
PhongScene Figure5Scene();
/// The camera of Fig. 5 (a central projection looking slightly down at the balls).
rendering::ViewParameters Figure5View();

} // namespace confocal

#endif

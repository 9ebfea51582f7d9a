#include "confocalPhongScene.h"

#include <cmath>
#include <sstream>

namespace confocal
{

namespace
{
bool InUnitInterval(double x)
{
  return x >= 0.0 && x <= 1.0; // false for NaN
}

// Empty, or what is wrong with the material of `what`.
std::string CheckMaterial(const rendering::PhongMaterial& m, const std::string& what)
{
  std::ostringstream error;
  if (!InUnitInterval(m.Ambient) || !InUnitInterval(m.Diffuse) || !InUnitInterval(m.Specular))
  {
    error << what << ": the coefficients a = " << m.Ambient << ", d = " << m.Diffuse
          << ", s = " << m.Specular << " are not all in [0, 1]";
  }
  else if (!(std::isfinite(m.Shininess) && m.Shininess >= 0.0))
  {
    error << what << ": the shininess h = " << m.Shininess << " is not a number >= 0";
  }
  else if (!(std::isfinite(m.AmbientIntensity) && m.AmbientIntensity >= 0.0))
  {
    error << what << ": the ambient intensity Ia = " << m.AmbientIntensity
          << " is not a number >= 0";
  }
  return error.str();
}

// The caption's materials share Ia = 0.3; the shininess is ours (the caption gives none).
constexpr double Figure5AmbientIntensity = 0.3;
constexpr double Figure5Shininess = 30.0;

rendering::PhongMaterial Figure5Material(double s, double d, double a)
{
  rendering::PhongMaterial m;
  m.AmbientIntensity = Figure5AmbientIntensity;
  m.Ambient = a;
  m.Diffuse = d;
  m.Specular = s;
  m.Shininess = Figure5Shininess;
  return m;
}
} // namespace

const rendering::PhongMaterial& CheckerFloor::MaterialAt(const Vec3& p) const
{
  const double i = std::floor(p[0] / this->Square);
  const double k = std::floor(p[2] / this->Square);
  return std::fmod(std::abs(i + k), 2.0) == 0.0 ? this->Light : this->Dark;
}

std::string ValidateScene(const PhongScene& scene)
{
  std::string error;
  for (std::size_t i = 0; i < scene.Spheres.size() && error.empty(); ++i)
  {
    const Sphere& ball = scene.Spheres[i];
    const std::string what = "ball " + std::to_string(i);
    if (!IsFinite(ball.Centre) || !(std::isfinite(ball.Radius) && ball.Radius > 0.0))
    {
      error = what + ": the centre is not finite or the radius is not a positive number";
    }
    else
    {
      error = CheckMaterial(ball.Material, what);
    }
  }
  if (error.empty() && scene.HasFloor)
  {
    const CheckerFloor& floor = scene.Floor;
    if (!std::isfinite(floor.Height) || !(std::isfinite(floor.Square) && floor.Square > 0.0))
    {
      error = "floor: the height is not finite or the square is not a positive number";
    }
    else
    {
      error = CheckMaterial(floor.Light, "floor (light squares)");
      if (error.empty())
      {
        error = CheckMaterial(floor.Dark, "floor (dark squares)");
      }
    }
  }
  if (error.empty() && scene.Lights.size() > static_cast<std::size_t>(MaximumNumberOfLights))
  {
    error = std::to_string(scene.Lights.size()) + " lights: at most " +
      std::to_string(MaximumNumberOfLights) + " are allowed";
  }
  for (std::size_t i = 0; i < scene.Lights.size() && error.empty(); ++i)
  {
    const rendering::PhongLight& light = scene.Lights[i];
    const std::string what = "light " + std::to_string(i);
    if (!IsFinite(light.Vector) || !(std::isfinite(light.Intensity) && light.Intensity >= 0.0))
    {
      error = what + ": the vector is not finite or the intensity is not a number >= 0";
    }
    else if (!light.Positional && !(Norm(light.Vector) > 0.0))
    {
      error = what + ": a directional light needs a non-zero direction";
    }
  }
  if (error.empty() && !std::isfinite(scene.Background))
  {
    error = "the background intensity is not finite";
  }
  return error;
}

PhongScene Figure5Scene()
{
  PhongScene scene;
  // The big ball at the back, the four smaller ones in a row in front of it, all on the floor.
  const double big = 1.6;
  scene.Spheres.push_back({ Vec3(0.0, big, -2.2), big, Figure5Material(0.7, 0.2, 0.1) });
  const double small = 0.6;
  const double materials[4][3] = { { 0.8, 0.15, 0.05 }, { 0.6, 0.3, 0.1 }, { 0.4, 0.4, 0.2 },
    { 0.1, 0.4, 0.5 } };
  for (int k = 0; k < 4; ++k)
  {
    const double x = -3.0 + 2.0 * k;
    scene.Spheres.push_back({ Vec3(x, small, 1.0), small,
      Figure5Material(materials[k][0], materials[k][1], materials[k][2]) });
  }
  // A matte chequered floor that mirrors a little, so that the balls stand somewhere.
  scene.HasFloor = true;
  scene.Floor.Height = 0.0;
  scene.Floor.Square = 1.0;
  scene.Floor.Light = Figure5Material(0.15, 0.5, 0.6);
  scene.Floor.Dark = Figure5Material(0.15, 0.25, 0.25);
  scene.Floor.Light.Shininess = scene.Floor.Dark.Shininess = 10.0;
  // Three point lights: I1 = I2 = 0.25 up left and up right in front, I3 = 0.2 above, behind.
  scene.Lights.push_back({ Vec3(-8.0, 10.0, 8.0), 0.25, true });
  scene.Lights.push_back({ Vec3(8.0, 10.0, 8.0), 0.25, true });
  scene.Lights.push_back({ Vec3(0.0, 12.0, -6.0), 0.2, true });
  scene.Background = 0.35;
  return scene;
}

rendering::ViewParameters Figure5View()
{
  rendering::ViewParameters view;
  view.Position = Vec3(0.0, 3.0, 8.0);
  view.FocalPoint = Vec3(0.0, 0.9, -0.8);
  view.ViewUp = Vec3(0.0, 1.0, 0.0);
  view.ViewAngle = 40.0;
  return view;
}

} // namespace confocal

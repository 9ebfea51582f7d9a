#include "confocalPhongTracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>

namespace confocal
{

namespace
{
const Vec3 FloorNormal(0.0, 1.0, 0.0);
}

PhongTracer::PhongTracer(PhongScene scene)
  : Scene(std::move(scene))
{
  const std::string error = ValidateScene(this->Scene);
  if (!error.empty())
  {
    throw std::invalid_argument(error);
  }
}

bool PhongTracer::FindNearestHit(const Ray& ray, int skip, SurfaceHit& hit) const
{
  double nearest = std::numeric_limits<double>::infinity();
  int object = -1;
  const int balls = static_cast<int>(this->Scene.Spheres.size());
  for (int i = 0; i < balls; ++i)
  {
    const Sphere& ball = this->Scene.Spheres[i];
    const double t = i == skip ? nearest : NearestSphereHit(ray, ball.Centre, ball.Radius);
    if (t < nearest)
    {
      nearest = t;
      object = i;
    }
  }
  if (this->Scene.HasFloor && skip != balls)
  {
    const double t = NearestPlaneHit(ray, FloorNormal, this->Scene.Floor.Height);
    if (t < nearest)
    {
      nearest = t;
      object = balls;
    }
  }
  if (object < 0)
  {
    return false;
  }
  hit.T = nearest;
  hit.Object = object;
  hit.Point = PointAt(ray, nearest);
  if (object < balls)
  {
    const Sphere& ball = this->Scene.Spheres[object];
    hit.Normal = (hit.Point - ball.Centre) * (1.0 / ball.Radius);
    hit.Material = &ball.Material;
  }
  else
  {
    hit.Point[1] = this->Scene.Floor.Height; // exactly on the plane, for the squares
    hit.Normal = Dot(ray.Direction, FloorNormal) < 0.0 ? FloorNormal : -FloorNormal;
    hit.Material = &this->Scene.Floor.MaterialAt(hit.Point);
  }
  return true;
}

bool PhongTracer::IsShadowed(const Vec3& p, const rendering::PhongLight& light, int skip) const
{
  const Ray shadow{ p, rendering::DirectionToLight(light, p) };
  const double reach =
    light.Positional ? Norm(light.Vector - p) : std::numeric_limits<double>::infinity();
  SurfaceHit blocker;
  return this->FindNearestHit(shadow, skip, blocker) && blocker.T < reach;
}

double PhongTracer::LocalIntensity(const SurfaceHit& hit, const Vec3& toViewer) const
{
  rendering::PhongLight reaching[MaximumNumberOfLights];
  int count = 0;
  for (const rendering::PhongLight& light : this->Scene.Lights)
  {
    // A light behind the surface adds nothing to eq. 1: no shadow ray for it.
    if (Dot(rendering::DirectionToLight(light, hit.Point), hit.Normal) > 0.0 &&
      !this->IsShadowed(hit.Point, light, hit.Object))
    {
      reaching[count++] = light;
    }
  }
  return rendering::PhongIntensity(
    hit.Normal, toViewer, hit.Point, reaching, count, *hit.Material, false);
}

double PhongTracer::Trace(Ray ray, int depth) const
{
  double intensity = 0.0;
  double weight = 1.0; // the product of the mirror weights s along the path so far
  int leaving = -1;
  for (int k = 0; k < depth && weight > 0.0; ++k)
  {
    SurfaceHit hit;
    if (!this->FindNearestHit(ray, leaving, hit))
    {
      intensity += weight * this->Scene.Background;
      break;
    }
    intensity += weight * this->LocalIntensity(hit, -ray.Direction);
    weight *= hit.Material->Specular;
    ray = Ray{ hit.Point, Normalized(Reflect(ray.Direction, hit.Normal)) };
    leaving = hit.Object;
  }
  return intensity;
}

std::string PhongTracer::ValidateEye(const Vec3& eye) const
{
  for (std::size_t i = 0; i < this->Scene.Spheres.size(); ++i)
  {
    const Sphere& ball = this->Scene.Spheres[i];
    if (!(Norm(eye - ball.Centre) > ball.Radius))
    {
      return "the eye is inside or on ball " + std::to_string(i);
    }
  }
  return std::string();
}

void PhongTracer::RenderRows(const rendering::RayCamera& camera, int width, int height, int depth,
  int rowBegin, int rowEnd, float* rows) const
{
  for (int row = rowBegin; row < rowEnd; ++row)
  {
    float* out = rows + static_cast<std::size_t>(row - rowBegin) * width;
    const int j = height - 1 - row; // the camera counts rows from the bottom
    for (int i = 0; i < width; ++i)
    {
      Ray ray;
      camera.PixelRay(i, j, ray.Origin, ray.Direction);
      out[i] = static_cast<float>(this->Trace(ray, depth));
    }
  }
}

std::vector<float> RenderPicture(const PhongTracer& tracer, const rendering::ViewParameters& view,
  int width, int height, int depth, int threads, int samples)
{
  if (samples < 1 || samples > MaximumSamples)
  {
    throw std::invalid_argument(std::to_string(samples) +
      " samples per side of a pixel: not in [1, " + std::to_string(MaximumSamples) + "]");
  }
  // A k x k grid of rays per pixel is the picture k times as wide and high, averaged in blocks.
  const int fineWidth = width * samples;
  const int fineHeight = height * samples;
  std::string error = rendering::RayCamera::Validate(view, fineWidth, fineHeight);
  if (error.empty())
  {
    error = tracer.ValidateEye(view.Position);
  }
  if (!error.empty())
  {
    throw std::invalid_argument(error);
  }
  const rendering::RayCamera camera(view, fineWidth, fineHeight);
  std::vector<float> picture(static_cast<std::size_t>(width) * height);
  // Rows in turn (row r to thread r mod n): the balls sit in a band, so blocks would not balance.
  const auto work = [&](int first, int stride)
  {
    std::vector<float> fine(static_cast<std::size_t>(fineWidth) * samples);
    for (int row = first; row < height; row += stride)
    {
      tracer.RenderRows(
        camera, fineWidth, fineHeight, depth, row * samples, (row + 1) * samples, fine.data());
      float* out = picture.data() + static_cast<std::size_t>(row) * width;
      for (int i = 0; i < width; ++i)
      {
        double sum = 0.0; // in a fixed order: the same picture for any number of threads
        for (int b = 0; b < samples; ++b)
        {
          for (int a = 0; a < samples; ++a)
          {
            sum +=
              static_cast<double>(fine[static_cast<std::size_t>(b) * fineWidth + i * samples + a]);
          }
        }
        out[i] = static_cast<float>(sum / (samples * samples));
      }
    }
  };
  threads = std::max(1, std::min(threads, height));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
  {
    workers.emplace_back(work, t, threads);
  }
  work(0, threads);
  for (std::thread& worker : workers)
  {
    worker.join();
  }
  return picture;
}

} // namespace confocal

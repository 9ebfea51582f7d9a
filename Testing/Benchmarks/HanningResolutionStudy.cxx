// The resolution study of the Hanning neighbourhood filter (docs/hanning.md): the paper's
// second claim, that the filter compensates for insufficient z-resolution.
//
// For each phantom preset, its clean volume (Noise off) is generated isotropic (the preset's x/y
// spacing in z too, 24 k + 1 slices over about the preset's depth): the ground truth. Sub-sampled
// stacks keep every f-th slice (f = 2, 4, 6, 8: z spacing f times x/y, the same origin and
// bounds, so the same camera sees them alike; 6 is a typical confocal z-step for these
// presets). Every stack is rendered with the paper's method (Fig. 17's parameters: back-to-front
// compositing, threshold 20/255 of the value range, transparency 0.85, I0 0.2, Phong Ia = 0.2,
// a = 0.2, d = s = 0.4, h = 10, one light from (1, 1, 1), central projection 15 degrees) from
// several views and compared with the isotropic stack's rendering by the same method
// (Bresenham, unfiltered). The variants (Variants() below): no filter, the filter in each of
// its units, trilinear sampling with and without it, and the baseline to beat, a linear
// z-interpolation of the sub-sampled stack back to the isotropic grid.
//
// Measures (mean over the views): PSNR and SSIM (StudyImages.h), and the slice-pitch energy T:
// the RMS of the part of the error image (variant - reference, per RGB channel) that is
// periodic in the slice phase of the surface, phi = frac((z - z0) / spacing_z) with z the world
// z of the reference's first contributing sample at the pixel (its "Depth"): the Fourier
// coefficients a_h = 2/N sum_p e_p exp(-2 pi i h phi_p), h = 1..4, over the N pixels that hit,
// T = sqrt(sum_h |a_h|^2 / 2) (the RMS of sum_h Re(a_h exp(2 pi i h phi))), in % of the dynamic
// range L. The terraces of nearest-voxel sampling are exactly such an error: one step per slice
// wherever the surface crosses slices. Times: the median rendering time (filtered volume
// released before each, so filtering is included) over the unfiltered rendering of the same
// stack (z-interpolation: interpolation + rendering over the unfiltered rendering).
//
// Writes <output>/resolution-<preset>-f<f>-<variant>.png (view 0, thumbnails) and crops, and
// prints the tables. Run (scripts/hanning-resolution-study.sh does all of it):
//   build/release/bin/HanningResolutionStudy [--presets=euplotes-2x27,paramecium-18]
//     [--factors=2,4,6,8] [--image=384] [--thumbnail=192] [--repetitions=1]
//     [--variants=NAME,...|all] [--pictures=6] [--inside] [--output=DIR]
#include "StudyImages.h"

#include "confocalRayCamera.h"
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The variants of the table in docs/hanning.md (Variants() below).
const std::vector<std::string> DefaultVariants = { "unfiltered", "physical", "voxel",
  "physical-ray", "voxel-ray", "trilinear", "trilinear-physical", "z-linear" };

struct Options
{
  std::vector<std::string> Presets = { "euplotes-2x27", "paramecium-18" };
  std::vector<int> Factors = { 2, 4, 6, 8 };
  int Image = 384;
  int Thumbnail = 192;
  int Repetitions = 1;
  std::vector<std::string> Variants = DefaultVariants; ///< "all": every one
  int PictureFactor = 6;                               ///< the factor whose pictures are written
  double Zoom = 2.2;                                   ///< vtkCamera::Dolly of the default views
  bool Inside = false; ///< one view instead: fig18\'s camera inside the cell, 40 degrees
  std::string Output = ".";
};

/// The views: azimuth and elevation (degrees) from the default view (vtkCamera::Azimuth,
/// Elevation). Elevations stay at or below 35 degrees, where the Bresenham traversal takes as
/// many samples per micrometre in the sub-sampled stacks as in the isotropic one (x or y drives
/// it in both), so that the paper's per-sample transparency means the same opacity.
const double Views[][2] = { { 30.0, 30.0 }, { -50.0, 20.0 }, { 110.0, 35.0 } };

enum class Stack
{
  SubSampled,
  ZInterpolated
};

struct Variant
{
  std::string Name;
  std::string Description;
  Stack Input = Stack::SubSampled;
  std::function<void(vtkConfocalRayCastFilter*)> Setup;
};

void Hanning(vtkConfocalRayCastFilter* f, int n, double r, bool interpolate = false)
{
  f->SetNeighbourhoodSize(n);
  f->SetActivityRadius(r);
  f->SetFilterMethodToFast();
  f->SetFilterInterpolation(interpolate);
}

/// Every variant; the first is the baseline of the ratios. DefaultVariants() is the table of
/// docs/hanning.md, the others (n = 1, other radii) can be asked for with --variants.
std::vector<Variant> Variants()
{
  using F = vtkConfocalRayCastFilter;
  auto voxel = [](F* f) { f->SetFilterUnitsToVoxel(); };
  auto trilinear = [](F* f) { f->SetTraversalToTrilinear(); };
  return {
    { "unfiltered", "no filter (Bresenham)", Stack::SubSampled, [](F*) {} },
    { "physical", "n = r_max = 3, physical units, read at the voxel (the filter before)",
      Stack::SubSampled, [](F* f) { Hanning(f, 3, 3.0); } },
    { "voxel", "n = r_max = 3, voxel units (eq. 14 on indices), read at the voxel",
      Stack::SubSampled,
      [=](F* f)
      {
        Hanning(f, 3, 3.0);
        voxel(f);
      } },
    { "physical-ray", "n = r_max = 3, physical units, read at the ray's point (the default)",
      Stack::SubSampled, [](F* f) { Hanning(f, 3, 3.0, true); } },
    { "voxel-ray", "n = r_max = 3, voxel units, read at the ray's point", Stack::SubSampled,
      [=](F* f)
      {
        Hanning(f, 3, 3.0, true);
        voxel(f);
      } },
    { "trilinear", "trilinear sampling, step 1, no filter", Stack::SubSampled, trilinear },
    { "trilinear-physical", "trilinear, n = r_max = 3 physical", Stack::SubSampled,
      [=](F* f)
      {
        trilinear(f);
        Hanning(f, 3, 3.0);
      } },
    { "z-linear", "the stack linearly interpolated in z to the isotropic grid, no filter",
      Stack::ZInterpolated, [](F*) {} },
    { "trilinear-voxel", "trilinear, n = r_max = 3 voxel", Stack::SubSampled,
      [=](F* f)
      {
        trilinear(f);
        Hanning(f, 3, 3.0);
        voxel(f);
      } },
    { "physical-ray-n1", "n = r_max = 1, physical units, read at the ray's point",
      Stack::SubSampled, [](F* f) { Hanning(f, 1, 1.0, true); } },
    { "voxel-ray-n1", "n = r_max = 1, voxel units, read at the ray's point", Stack::SubSampled,
      [=](F* f)
      {
        Hanning(f, 1, 1.0, true);
        voxel(f);
      } },
    { "voxel-n1", "n = r_max = 1, voxel units, read at the voxel", Stack::SubSampled,
      [=](F* f)
      {
        Hanning(f, 1, 1.0);
        voxel(f);
      } },
    { "trilinear-physical-n1", "trilinear, n = r_max = 1 physical", Stack::SubSampled,
      [=](F* f)
      {
        trilinear(f);
        Hanning(f, 1, 1.0);
      } },
  };
}

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Every f-th slice of `iso` (z spacing f times), the same origin.
template <typename T>
void SubSample(vtkImageData* iso, int f, vtkImageData* out)
{
  int dims[3];
  iso->GetDimensions(dims);
  const int nz = (dims[2] - 1) / f + 1;
  double spacing[3];
  iso->GetSpacing(spacing);
  out->SetDimensions(dims[0], dims[1], nz);
  out->SetSpacing(spacing[0], spacing[1], spacing[2] * f);
  out->SetOrigin(iso->GetOrigin());
  vtkDataArray* in = iso->GetPointData()->GetScalars();
  const int nc = in->GetNumberOfComponents();
  out->AllocateScalars(in->GetDataType(), nc);
  out->GetPointData()->GetScalars()->SetName(in->GetName());
  const std::size_t slice = static_cast<std::size_t>(dims[0]) * dims[1] * nc;
  const T* src = static_cast<const T*>(in->GetVoidPointer(0));
  T* dst = static_cast<T*>(out->GetPointData()->GetScalars()->GetVoidPointer(0));
  for (int k = 0; k < nz; ++k)
  {
    std::copy(src + slice * static_cast<std::size_t>(k * f),
      src + slice * static_cast<std::size_t>(k * f + 1), dst + slice * static_cast<std::size_t>(k));
  }
}

/// The sub-sampled stack `sub` linearly interpolated in z back to the grid of `iso` (rounded to
/// the type).
template <typename T>
void ZInterpolate(vtkImageData* sub, int f, vtkImageData* iso, vtkImageData* out)
{
  out->CopyStructure(iso);
  vtkDataArray* in = sub->GetPointData()->GetScalars();
  const int nc = in->GetNumberOfComponents();
  out->AllocateScalars(in->GetDataType(), nc);
  out->GetPointData()->GetScalars()->SetName(in->GetName());
  int dims[3];
  iso->GetDimensions(dims);
  const std::size_t slice = static_cast<std::size_t>(dims[0]) * dims[1] * nc;
  const T* src = static_cast<const T*>(in->GetVoidPointer(0));
  T* dst = static_cast<T*>(out->GetPointData()->GetScalars()->GetVoidPointer(0));
  for (int k = 0; k < dims[2]; ++k)
  {
    const int k0 = k / f;
    const double t = static_cast<double>(k - k0 * f) / f;
    const T* a = src + slice * static_cast<std::size_t>(k0);
    const T* b = t > 0.0 ? a + slice : a;
    T* o = dst + slice * static_cast<std::size_t>(k);
    for (std::size_t i = 0; i < slice; ++i)
    {
      const double v = (1.0 - t) * static_cast<double>(a[i]) + t * static_cast<double>(b[i]);
      o[i] = static_cast<T>(std::is_integral<T>::value ? std::floor(v + 0.5) : v);
    }
  }
}

/// The paper's method (Fig. 17's parameters) on `volume` from `camera`.
void Configure(vtkConfocalRayCastFilter* filter, vtkImageData* volume, vtkCamera* camera,
  const double range[2], int size)
{
  filter->SetInputData(volume);
  filter->SetOutputSize(size, size);
  filter->SetCamera(camera);
  filter->SetModeToBackToFront();
  filter->SetTraversalToBresenham();
  filter->SetValueRange(range[0], range[1]);
  filter->SetThreshold(20.0 / 255.0);
  filter->SetTransparency(0.85);
  filter->SetBackgroundIntensity(0.2);
  filter->ShadeOn();
  filter->SetAmbientLightIntensity(0.2);
  filter->SetAmbient(0.2);
  filter->SetDiffuse(0.4);
  filter->SetSpecular(0.4);
  filter->SetSpecularPower(10.0);
  filter->AddDirectionalLight(1.0, 1.0, 1.0, 1.0);
  filter->SetNeighbourhoodSize(0);
}

/// The slice phase of the reference's surface at every pixel (-1 where its ray hits nothing).
std::vector<double> SlicePhases(vtkImageData* image, vtkCamera* camera, double z0, double pitch)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* depth = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"));
  confocal::rendering::ViewParameters view;
  view.Position = confocal::Vec3(camera->GetPosition());
  view.FocalPoint = confocal::Vec3(camera->GetFocalPoint());
  view.ViewUp = confocal::Vec3(camera->GetViewUp());
  view.ViewAngle = camera->GetViewAngle();
  view.ParallelProjection = camera->GetParallelProjection() != 0;
  view.ParallelScale = camera->GetParallelScale();
  const confocal::rendering::RayCamera rays(view, dims[0], dims[1]);
  std::vector<double> phases(static_cast<std::size_t>(dims[0]) * dims[1], -1.0);
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const vtkIdType p = static_cast<vtkIdType>(j) * dims[0] + i;
      const double d = depth ? static_cast<double>(depth->GetValue(p)) : -1.0;
      if (!(d >= 0.0))
      {
        continue;
      }
      confocal::Vec3 origin, direction;
      rays.PixelRay(i, j, origin, direction);
      const double z = (origin + d * direction)[2];
      const double u = (z - z0) / pitch;
      phases[static_cast<std::size_t>(p)] = u - std::floor(u);
    }
  }
  return phases;
}

/// The slice-pitch energy T of `a` against the reference (see the file comment), absolute.
double SlicePitchEnergy(
  const study::Picture& a, const study::Picture& reference, const std::vector<double>& phases)
{
  constexpr int Harmonics = 4;
  double energy = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    std::complex<double> coefficient[Harmonics];
    std::size_t hits = 0;
    for (std::size_t p = 0; p < phases.size(); ++p)
    {
      if (phases[p] < 0.0)
      {
        continue;
      }
      ++hits;
      const double e = static_cast<double>(a.Rgb[3 * p + static_cast<std::size_t>(k)]) -
        static_cast<double>(reference.Rgb[3 * p + static_cast<std::size_t>(k)]);
      for (int h = 0; h < Harmonics; ++h)
      {
        coefficient[h] += e * std::polar(1.0, -2.0 * Pi * (h + 1) * phases[p]);
      }
    }
    for (int h = 0; h < Harmonics && hits > 0; ++h)
    {
      energy += std::norm(coefficient[h] * (2.0 / static_cast<double>(hits))) / 2.0;
    }
  }
  return std::sqrt(energy / 3.0);
}

struct Score
{
  double Psnr = 0.0, Ssim = 0.0, Terrace = 0.0, Seconds = 0.0;
};

std::vector<int> ParseIntegers(const std::string& text)
{
  std::vector<int> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    out.push_back(std::stoi(item));
  }
  return out;
}

std::vector<std::string> ParseNames(const std::string& text)
{
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    out.push_back(item);
  }
  return out;
}

/// Renders with `filter` as configured: the picture and the median time (filtered volume
/// released before each rendering, after a warm-up that builds the block grid).
study::Picture Render(vtkConfocalRayCastFilter* filter, int repetitions, double& seconds)
{
  filter->Update();
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r)
  {
    filter->ReleaseFilteredVolume();
    filter->Modified();
    const auto t0 = std::chrono::steady_clock::now();
    filter->Update();
    times.push_back(Seconds(t0));
  }
  seconds = Median(times);
  return study::Capture(filter);
}

template <typename T>
void Study(const std::string& preset, const Options& options)
{
  // The isotropic truth.
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset(preset.c_str());
  source->NoiseOff();
  double spacing[3];
  int dims[3];
  source->GetSpacing(spacing);
  source->GetDimensions(dims);
  const double s = spacing[0];
  const int slices =
    24 * std::max(1, static_cast<int>(std::lround(dims[2] * spacing[2] / s / 24))) + 1;
  source->SetSpacing(s, s, s);
  source->SetDimensions(dims[0], dims[1], slices);
  auto start = std::chrono::steady_clock::now();
  source->Update();
  vtkSmartPointer<vtkImageData> iso = source->GetOutput();
  // The value range over all channels, as confocal-render's default.
  double range[2];
  {
    vtkDataArray* scalars = iso->GetPointData()->GetScalars();
    range[0] = VTK_DOUBLE_MAX;
    range[1] = VTK_DOUBLE_MIN;
    for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
    {
      double r[2];
      scalars->GetRange(r, c);
      range[0] = std::min(range[0], r[0]);
      range[1] = std::max(range[1], r[1]);
    }
  }
  std::cerr << preset << ": isotropic " << dims[0] << " x " << dims[1] << " x " << slices << " at "
            << s << " um, " << Seconds(start) << " s\n";

  // The cameras (from the isotropic volume's bounds, the same for every stack).
  std::vector<vtkSmartPointer<vtkCamera>> cameras;
  if (options.Inside)
  {
    // As confocal-render --preset fig18: the eye a quarter of the stack's width left of its
    // centre, looking at the centre (+x), +z up, 40 degrees.
    double bounds[6];
    iso->GetBounds(bounds);
    auto camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetViewAngle(40.0);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] - 0.25 * (bounds[1] - bounds[0]), centre[1], centre[2]);
    camera->SetViewUp(0.0, 0.0, 1.0);
    cameras.push_back(camera);
  }
  for (const auto& v : Views)
  {
    if (options.Inside)
    {
      break;
    }
    vtkNew<vtkConfocalRayCastFilter> framer;
    auto camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetViewAngle(15.0);
    framer->SetCamera(camera);
    framer->ResetCamera(iso);
    camera->Azimuth(v[0]);
    camera->Elevation(v[1]);
    camera->OrthogonalizeViewUp();
    camera->Dolly(options.Zoom); // the cell, not the stack's bounding sphere
    cameras.push_back(camera);
  }

  const int views = static_cast<int>(cameras.size());

  // The references, and the time of the isotropic rendering.
  std::vector<study::Picture> references;
  std::vector<vtkSmartPointer<vtkImageData>> depthImages;
  double isoSeconds = 0.0;
  for (int v = 0; v < views; ++v)
  {
    vtkNew<vtkConfocalRayCastFilter> filter;
    Configure(filter, iso, cameras[static_cast<std::size_t>(v)], range, options.Image);
    filter->ComputeDepthOn();
    double seconds = 0.0;
    references.push_back(Render(filter, options.Repetitions, seconds));
    isoSeconds += seconds / views;
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(filter->GetOutput());
    depthImages.push_back(copy);
  }
  double L = 0.0;
  for (const auto& r : references)
  {
    L = std::max(L, study::LargestValue(r));
  }
  const std::string prefix = options.Output + "/resolution-" + preset;
  study::WritePng(references[0], options.Thumbnail, L, prefix + "-reference.png");

  std::vector<Variant> variants;
  for (const Variant& v : Variants())
  {
    if (options.Variants == std::vector<std::string>{ "all" } ||
      std::find(options.Variants.begin(), options.Variants.end(), v.Name) != options.Variants.end())
    {
      variants.push_back(v);
    }
  }

  std::cout << "\nPhantom " << preset << " (clean), isotropic " << dims[0] << " x " << dims[1]
            << " x " << slices << " voxels of " << s << " um; " << options.Image << " x "
            << options.Image << " pixels, "
            << (options.Inside ? std::string("the camera inside (fig18), 40 degrees")
                               : std::to_string(views) + " views")
            << "; dynamic range L = " << L << "; the isotropic rendering takes "
            << std::setprecision(3) << isoSeconds << " s\n\n"
            << "| factor (z spacing) | variant | PSNR (dB) | vs unfiltered | SSIM | T (% of L) | "
               "T / unfiltered | time / unfiltered |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const int f : options.Factors)
  {
    auto sub = vtkSmartPointer<vtkImageData>::New();
    SubSample<T>(iso, f, sub);
    vtkSmartPointer<vtkImageData> interpolated;
    double interpolation = 0.0;
    std::vector<std::vector<double>> phases;
    for (int v = 0; v < views; ++v)
    {
      phases.push_back(SlicePhases(depthImages[static_cast<std::size_t>(v)],
        cameras[static_cast<std::size_t>(v)], iso->GetOrigin()[2], f * s));
    }
    std::vector<Score> scores;
    Score baseline;
    for (std::size_t i = 0; i < variants.size(); ++i)
    {
      const Variant& variant = variants[i];
      vtkImageData* volume = sub;
      if (variant.Input == Stack::ZInterpolated)
      {
        if (!interpolated)
        {
          interpolated = vtkSmartPointer<vtkImageData>::New();
          const auto t0 = std::chrono::steady_clock::now();
          ZInterpolate<T>(sub, f, iso, interpolated);
          interpolation = Seconds(t0);
        }
        volume = interpolated;
      }
      Score score;
      for (int v = 0; v < views; ++v)
      {
        vtkCamera* camera = cameras[static_cast<std::size_t>(v)];
        vtkNew<vtkConfocalRayCastFilter> filter;
        Configure(filter, volume, camera, range, options.Image);
        variant.Setup(filter);
        double seconds = 0.0;
        const study::Picture picture = Render(filter, options.Repetitions, seconds);
        const study::Picture& reference = references[static_cast<std::size_t>(v)];
        score.Psnr += study::Psnr(picture, reference, L) / views;
        score.Ssim += study::SsimRgb(picture, reference, L) / views;
        score.Seconds += seconds / views;
        score.Terrace +=
          SlicePitchEnergy(picture, reference, phases[static_cast<std::size_t>(v)]) / views;
        if (v == 0 && f == options.PictureFactor)
        {
          study::WritePng(picture, options.Thumbnail, L,
            prefix + "-f" + std::to_string(f) + "-" + variant.Name + ".png");
        }
      }
      if (variant.Input == Stack::ZInterpolated)
      {
        score.Seconds += interpolation;
      }
      if (i == 0)
      {
        baseline = score;
      }
      scores.push_back(score);
      std::cout << std::fixed << "| " << f << " (" << std::setprecision(2) << f * s << " um) | "
                << variant.Name << " | " << std::setprecision(2) << score.Psnr << " | "
                << std::showpos << score.Psnr - baseline.Psnr << std::noshowpos << " | "
                << std::setprecision(4) << score.Ssim << " | " << std::setprecision(2)
                << 100.0 * score.Terrace / L << " | "
                << (baseline.Terrace > 0.0 ? score.Terrace / baseline.Terrace : 0.0) << " | "
                << score.Seconds / baseline.Seconds << " |" << std::endl;
    }
  }
}
} // namespace

int main(int argc, char** argv)
{
  vtkConfocalThreads::UseParallelBackend();
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&arg](const char* prefix, std::string& out)
    {
      const std::size_t length = std::strlen(prefix);
      if (arg.compare(0, length, prefix) != 0)
      {
        return false;
      }
      out = arg.substr(length);
      return true;
    };
    std::string v;
    if (value("--presets=", v))
    {
      options.Presets = ParseNames(v);
    }
    else if (value("--factors=", v))
    {
      options.Factors = ParseIntegers(v);
    }
    else if (value("--image=", v))
    {
      options.Image = std::stoi(v);
    }
    else if (value("--thumbnail=", v))
    {
      options.Thumbnail = std::stoi(v);
    }
    else if (value("--repetitions=", v))
    {
      options.Repetitions = std::max(1, std::stoi(v));
    }
    else if (value("--variants=", v))
    {
      options.Variants = ParseNames(v);
    }
    else if (value("--pictures=", v))
    {
      options.PictureFactor = std::stoi(v);
    }
    else if (value("--zoom=", v))
    {
      options.Zoom = std::stod(v);
    }
    else if (arg == "--inside")
    {
      options.Inside = true;
    }
    else if (value("--output=", v))
    {
      options.Output = v;
    }
    else
    {
      std::cerr << "unknown argument " << arg << "\n";
      return 2;
    }
  }
  for (const std::string& preset : options.Presets)
  {
    vtkNew<vtkConfocalPhantomSource> probe;
    probe->SetPreset(preset.c_str());
    switch (probe->GetOutputScalarType())
    {
      case VTK_UNSIGNED_CHAR:
        Study<unsigned char>(preset, options);
        break;
      case VTK_UNSIGNED_SHORT:
        Study<unsigned short>(preset, options);
        break;
      default:
        Study<float>(preset, options);
        break;
    }
  }
  return 0;
}

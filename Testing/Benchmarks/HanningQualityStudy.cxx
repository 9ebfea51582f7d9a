// The quality study of the Hanning neighbourhood filter (docs/hanning.md): noise against
// quality, with the phantom's clean volume as ground truth.
//
// The same scene (the paper's Fig. 15: front-to-back compositing, transparency 0.85, I0 0.2,
// Phong a = 0.2, d = s = 0.4, Ia = 0.2, central projection, view angle 15 degrees, an oblique
// view) is rendered from
// - the clean volume (Noise off), unfiltered, threshold 10 (8-bit units): the reference;
// - the noisy volume (the preset's SNR; tobacco-100: 2.5, the paper's Fig. 2 data) unfiltered
//   with threshold 10 and 20 (the paper's Fig. 10 attempts);
// - the noisy volume with the Hanning filter n = r_max = 1, 2, 3 (fast path), threshold 10;
// - the noisy volume smoothed by a 3D Gaussian (vtkImageGaussianSmooth, sigma 1 and 2 voxels,
//   radius factor 3: a (6 sigma + 1)^3 support, sigma 1 the same 7^3 cube as n = 3), threshold 10;
// - the clean volume with the Hanning filter n = 3: the filter's own blur (bias).
// Each image (RGB of the renderer, three channels) is compared with the reference: PSNR =
// 10 log10(L^2 / MSE) over all pixels and channels, L = the reference's largest value; SSIM as
// Wang et al. 2004 (11 x 11 Gaussian window, sigma 1.5, K1 = 0.01, K2 = 0.03, dynamic range L,
// population covariances, the mean over the window positions inside the image), per channel,
// then the mean of the channels. Times: medians of the renderings (Hanning: filtering included,
// the filtered volume released before each; Gaussian: smoothing + rendering).
//
// Writes <output>/hanning-<variant>.png (thumbnails, one window for all: [0, L], gamma 1/2.2) and
// <output>/hanning-<variant>.f32 (the float RGB image, W x H x 3, for an independent SSIM), and
// prints the table. Run (scripts/hanning-quality-study.sh does all of it):
//   build/hanning/bin/HanningQualityStudy [--preset=tobacco-100] [--image=512]
//     [--thumbnail=256] [--repetitions=3] [--output=docs/images]
#include "StudyImages.h"
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Preset = "tobacco-100";
  int Image = 512;
  int Thumbnail = 256;
  int Repetitions = 3;
  std::string Output = ".";
};

struct Variant
{
  std::string Name;
  std::string Description;
  bool Clean = false;
  double Threshold = 10.0; ///< 8-bit units
  int Hanning = 0;         ///< n = r_max
  double Gaussian = 0.0;   ///< sigma, voxels
};

using study::Picture; // (StudyImages: capture, PSNR, SSIM, PNG, shared with the resolution study)

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void Configure(vtkConfocalRayCastFilter* filter, vtkCamera* camera, vtkImageData* volume, int size,
  const Variant& variant)
{
  filter->SetInputData(volume);
  filter->SetOutputSize(size, size);
  camera->SetViewAngle(15.0);
  filter->SetCamera(camera);
  filter->ResetCamera(volume);
  camera->Azimuth(30.0);
  camera->Elevation(35.0);
  camera->OrthogonalizeViewUp();
  camera->Zoom(1.6); // the cells, not the whole bounding sphere
  filter->SetModeToFrontToBack();
  filter->SetTraversalToBresenham();
  filter->SetValueRange(0.0, 255.0);
  filter->SetThreshold(variant.Threshold / 255.0);
  filter->SetTransparency(0.85);
  filter->SetBackgroundIntensity(0.2);
  filter->ShadeOn();
  filter->SetAmbient(0.2);
  filter->SetDiffuse(0.4);
  filter->SetSpecular(0.4);
  filter->SetAmbientLightIntensity(0.2);
  filter->SetNeighbourhoodSize(variant.Hanning);
  filter->SetActivityRadius(variant.Hanning);
  filter->SetFilterMethodToFast();
}

} // namespace

int main(int argc, char** argv)
{
  const char* backend = vtkConfocalThreads::UseParallelBackend();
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
    if (value("--preset=", v))
    {
      options.Preset = v;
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

  auto start = std::chrono::steady_clock::now();
  vtkNew<vtkConfocalPhantomSource> noisySource;
  noisySource->SetPreset(options.Preset.c_str());
  noisySource->Update();
  vtkSmartPointer<vtkImageData> noisy = noisySource->GetOutput();
  vtkNew<vtkConfocalPhantomSource> cleanSource;
  cleanSource->SetPreset(options.Preset.c_str());
  cleanSource->NoiseOff();
  cleanSource->Update();
  vtkSmartPointer<vtkImageData> clean = cleanSource->GetOutput();
  std::cerr << "phantom " << options.Preset << " (SNR " << noisySource->GetSNR()
            << "): " << Seconds(start) << " s\n";

  const std::vector<Variant> variants = {
    { "reference", "clean volume, unfiltered", true, 10.0, 0, 0.0 },
    { "noisy-t10", "noisy, unfiltered, threshold 10", false, 10.0, 0, 0.0 },
    { "noisy-t20", "noisy, unfiltered, threshold 20", false, 20.0, 0, 0.0 },
    { "hanning-n1", "noisy, Hanning n = r = 1", false, 10.0, 1, 0.0 },
    { "hanning-n2", "noisy, Hanning n = r = 2", false, 10.0, 2, 0.0 },
    { "hanning-n3", "noisy, Hanning n = r = 3", false, 10.0, 3, 0.0 },
    { "gauss-s1", "noisy, 3D Gaussian sigma = 1 voxel", false, 10.0, 0, 1.0 },
    { "gauss-s2", "noisy, 3D Gaussian sigma = 2 voxels", false, 10.0, 0, 2.0 },
    { "clean-hanning-n3", "clean, Hanning n = r = 3 (the filter's bias)", true, 10.0, 3, 0.0 },
  };
  std::vector<Picture> pictures;
  std::vector<double> times, prefilter;
  for (const Variant& variant : variants)
  {
    vtkSmartPointer<vtkImageData> volume = variant.Clean ? clean : noisy;
    std::vector<double> smoothing;
    if (variant.Gaussian > 0.0)
    {
      vtkNew<vtkImageGaussianSmooth> gaussian;
      gaussian->SetInputData(noisy);
      gaussian->SetDimensionality(3);
      gaussian->SetStandardDeviations(variant.Gaussian, variant.Gaussian, variant.Gaussian);
      gaussian->SetRadiusFactors(3.0, 3.0, 3.0);
      for (int r = 0; r < options.Repetitions; ++r)
      {
        gaussian->Modified();
        const auto t0 = std::chrono::steady_clock::now();
        gaussian->Update();
        smoothing.push_back(Seconds(t0));
      }
      volume = vtkSmartPointer<vtkImageData>::New();
      volume->ShallowCopy(gaussian->GetOutput());
    }
    vtkNew<vtkConfocalRayCastFilter> filter;
    vtkNew<vtkCamera> camera;
    Configure(filter, camera, volume, options.Image, variant);
    filter->Update(); // warm-up: the block grid
    std::vector<double> renders;
    for (int r = 0; r < options.Repetitions; ++r)
    {
      filter->ReleaseFilteredVolume();
      filter->Modified();
      const auto t0 = std::chrono::steady_clock::now();
      filter->Update();
      renders.push_back(Seconds(t0));
    }
    pictures.push_back(study::Capture(filter));
    prefilter.push_back(Median(smoothing));
    times.push_back(Median(renders) + Median(smoothing));
    std::cerr << variant.Name << ": " << times.back() << " s\n";
  }

  const Picture& reference = pictures.front();
  double L = 0.0;
  for (float v : reference.Rgb)
  {
    L = std::max(L, static_cast<double>(v));
  }
  const double unfiltered = times[1];
  std::cout << "Phantom " << options.Preset << " (SNR " << noisySource->GetSNR() << "), "
            << options.Image << " x " << options.Image << " pixels, vtkSMPTools " << backend
            << " with " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads; dynamic range L = " << L << " (the reference's largest RGB value)\n\n"
            << "| image | volume and filter | threshold | time (s) | time / unfiltered | PSNR (dB) "
               "| SSIM |\n"
            << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    const Picture& p = pictures[v];
    const double ssim = study::SsimRgb(p, reference, L);
    const double psnr = study::Psnr(p, reference, L);
    std::cout << std::defaultfloat << "| " << variants[v].Name << " | " << variants[v].Description
              << " | " << variants[v].Threshold << " | " << std::fixed << std::setprecision(2)
              << times[v];
    if (prefilter[v] > 0.0)
    {
      std::cout << " (smoothing " << prefilter[v] << ")";
    }
    std::cout << " | " << std::setprecision(2) << times[v] / unfiltered << " | ";
    if (std::isfinite(psnr))
    {
      std::cout << std::setprecision(1) << psnr;
    }
    else
    {
      std::cout << "inf";
    }
    std::cout << " | " << std::setprecision(3) << ssim << " |\n";
    study::WritePng(
      p, options.Thumbnail, L, options.Output + "/hanning-" + variants[v].Name + ".png");
    study::WriteFloats(p, options.Output + "/hanning-" + variants[v].Name + ".f32");
  }
  return 0;
}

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
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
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

/// An RGB float image, W x H x 3, row j = 0 at the bottom.
struct Picture
{
  int Width = 0, Height = 0;
  std::vector<float> Rgb;
};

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

Picture Capture(vtkConfocalRayCastFilter* filter, int size)
{
  Picture p;
  p.Width = p.Height = size;
  auto* rgba = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  p.Rgb.resize(static_cast<std::size_t>(size) * size * 3);
  for (vtkIdType i = 0; rgba && i < static_cast<vtkIdType>(size) * size; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      p.Rgb[static_cast<std::size_t>(3 * i + k)] = rgba->GetValue(4 * i + k);
    }
  }
  return p;
}

/// The 11-tap Gaussian (sigma 1.5) of Wang et al., normalised.
std::vector<double> Window()
{
  std::vector<double> w(11);
  double sum = 0.0;
  for (int i = 0; i < 11; ++i)
  {
    w[static_cast<std::size_t>(i)] = std::exp(-(i - 5) * (i - 5) / (2.0 * 1.5 * 1.5));
    sum += w[static_cast<std::size_t>(i)];
  }
  for (double& x : w)
  {
    x /= sum;
  }
  return w;
}

/// Separable "valid" filtering of a W x H image by the window: (W - 10) x (H - 10).
std::vector<double> Filter(const std::vector<double>& image, int width, int height)
{
  static const std::vector<double> w = Window();
  const int vw = width - 10, vh = height - 10;
  std::vector<double> rows(static_cast<std::size_t>(vw) * height),
    out(static_cast<std::size_t>(vw) * vh);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < vw; ++x)
    {
      double s = 0.0;
      for (int k = 0; k < 11; ++k)
      {
        s += w[static_cast<std::size_t>(k)] * image[static_cast<std::size_t>(y) * width + x + k];
      }
      rows[static_cast<std::size_t>(y) * vw + x] = s;
    }
  }
  for (int y = 0; y < vh; ++y)
  {
    for (int x = 0; x < vw; ++x)
    {
      double s = 0.0;
      for (int k = 0; k < 11; ++k)
      {
        s += w[static_cast<std::size_t>(k)] * rows[static_cast<std::size_t>(y + k) * vw + x];
      }
      out[static_cast<std::size_t>(y) * vw + x] = s;
    }
  }
  return out;
}

/// SSIM (Wang et al. 2004) of channel k of two pictures, dynamic range L.
double Ssim(const Picture& a, const Picture& b, int k, double L)
{
  const int w = a.Width, h = a.Height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    x[i] = a.Rgb[3 * i + static_cast<std::size_t>(k)];
    y[i] = b.Rgb[3 * i + static_cast<std::size_t>(k)];
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const std::vector<double> mx = Filter(x, w, h), my = Filter(y, w, h), sxx = Filter(xx, w, h),
                            syy = Filter(yy, w, h), sxy = Filter(xy, w, h);
  const double c1 = (0.01 * L) * (0.01 * L), c2 = (0.03 * L) * (0.03 * L);
  double sum = 0.0;
  for (std::size_t i = 0; i < mx.size(); ++i)
  {
    const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i];
    const double cxy = sxy[i] - mx[i] * my[i];
    sum += ((2.0 * mx[i] * my[i] + c1) * (2.0 * cxy + c2)) /
      ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(mx.size());
}

double Psnr(const Picture& a, const Picture& reference, double L)
{
  double mse = 0.0;
  for (std::size_t i = 0; i < a.Rgb.size(); ++i)
  {
    const double d = static_cast<double>(a.Rgb[i]) - static_cast<double>(reference.Rgb[i]);
    mse += d * d;
  }
  mse /= static_cast<double>(a.Rgb.size());
  return mse > 0.0 ? 10.0 * std::log10(L * L / mse) : HUGE_VAL;
}

/// A thumbnail (box average) windowed to [0, L] and encoded with gamma 1/2.2 (the renderer's
/// values are linear), as an 8-bit RGB PNG, top row first.
void WritePng(const Picture& p, int thumbnail, double L, const std::string& path)
{
  const int f = std::max(1, p.Width / thumbnail);
  const int tw = p.Width / f, th = p.Height / f;
  vtkNew<vtkImageData> image;
  image->SetDimensions(tw, th, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < th; ++j)
  {
    for (int i = 0; i < tw; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        double s = 0.0;
        for (int b = 0; b < f; ++b)
        {
          for (int a = 0; a < f; ++a)
          {
            s += static_cast<double>(
              p.Rgb[(static_cast<std::size_t>(j * f + b) * p.Width + i * f + a) * 3 +
                static_cast<std::size_t>(k)]);
          }
        }
        const double v = std::pow(std::min(std::max(s / (f * f) / L, 0.0), 1.0), 1.0 / 2.2);
        out[(static_cast<std::size_t>(j) * tw + i) * 3 + static_cast<std::size_t>(k)] =
          static_cast<unsigned char>(std::lround(255.0 * v));
      }
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}

void WriteFloats(const Picture& p, const std::string& path)
{
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(p.Rgb.data()),
    static_cast<std::streamsize>(p.Rgb.size() * sizeof(float)));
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
    pictures.push_back(Capture(filter, options.Image));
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
    const double ssim =
      (Ssim(p, reference, 0, L) + Ssim(p, reference, 1, L) + Ssim(p, reference, 2, L)) / 3.0;
    const double psnr = Psnr(p, reference, L);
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
    WritePng(p, options.Thumbnail, L, options.Output + "/hanning-" + variants[v].Name + ".png");
    WriteFloats(p, options.Output + "/hanning-" + variants[v].Name + ".f32");
  }
  return 0;
}

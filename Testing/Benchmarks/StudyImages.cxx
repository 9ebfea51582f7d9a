#include "StudyImages.h"

#include "vtkConfocalRayCastFilter.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace study
{

namespace
{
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
} // namespace

Picture Capture(vtkConfocalRayCastFilter* filter)
{
  Picture p;
  vtkImageData* image = filter->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  p.Width = dims[0];
  p.Height = dims[1];
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA"));
  const vtkIdType pixels = static_cast<vtkIdType>(p.Width) * p.Height;
  p.Rgb.resize(static_cast<std::size_t>(pixels) * 3);
  for (vtkIdType i = 0; rgba && i < pixels; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      p.Rgb[static_cast<std::size_t>(3 * i + k)] = rgba->GetValue(4 * i + k);
    }
  }
  return p;
}

double LargestValue(const Picture& p)
{
  double L = 0.0;
  for (float v : p.Rgb)
  {
    L = std::max(L, static_cast<double>(v));
  }
  return L;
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

double SsimRgb(const Picture& a, const Picture& b, double L)
{
  return (Ssim(a, b, 0, L) + Ssim(a, b, 1, L) + Ssim(a, b, 2, L)) / 3.0;
}

void WritePng(
  const Picture& p, int thumbnail, double L, const std::string& path, int x0, int y0, int w, int h)
{
  if (w <= 0 || h <= 0)
  {
    x0 = y0 = 0;
    w = p.Width;
    h = p.Height;
  }
  const int f = std::max(1, w / thumbnail);
  const int tw = w / f, th = h / f;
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
              p.Rgb[(static_cast<std::size_t>(y0 + j * f + b) * p.Width + x0 + i * f + a) * 3 +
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

} // namespace study

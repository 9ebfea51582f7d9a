/**
 * @file StudyImages.h
 * @brief What HanningResolutionStudy measures and writes, with the definitions of
 * HanningQualityStudy: RGB pictures of the ray caster, PSNR and SSIM against a reference,
 * thumbnails.
 *
 * - PSNR = 10 log10(L^2 / MSE) over all pixels and channels, L the dynamic range (the
 *   reference's largest value).
 * - SSIM as Wang et al. 2004: 11 x 11 Gaussian window of sigma 1.5, K1 = 0.01, K2 = 0.03,
 *   dynamic range L, population covariances, the mean over the window positions inside the
 *   image (scikit-image's structural_similarity with gaussian_weights=True,
 *   use_sample_covariance=False: the scripts check the agreement), per channel, then the mean
 *   of the channels.
 * Not a test and not part of the library: the studies' shared code.
 */
#ifndef StudyImages_h
#define StudyImages_h

#include <string>
#include <vector>

class vtkConfocalRayCastFilter;

namespace study
{

/// An RGB float image, W x H x 3, row j = 0 at the bottom.
struct Picture
{
  int Width = 0, Height = 0;
  std::vector<float> Rgb;
};

/// The RGB of the ray caster's last output ("RGBA" without alpha).
Picture Capture(vtkConfocalRayCastFilter* filter);

/// The largest value of a picture (the dynamic range L of a reference).
double LargestValue(const Picture& p);

double Psnr(const Picture& a, const Picture& reference, double L);

/// SSIM of channel k (0..2).
double Ssim(const Picture& a, const Picture& b, int k, double L);

/// The mean SSIM of the three channels.
double SsimRgb(const Picture& a, const Picture& b, double L);

/// A thumbnail (box average by the integer factor Width / thumbnail) of the box [x0, x0 + w) x
/// [y0, y0 + h) of a picture (w = 0: the whole picture), windowed to [0, L] and encoded with
/// gamma 1/2.2 (the renderer's values are linear), as an 8-bit RGB PNG, top row first.
void WritePng(const Picture& p, int thumbnail, double L, const std::string& path, int x0 = 0,
  int y0 = 0, int w = 0, int h = 0);

/// The float RGB, W x H x 3, bottom row first (for an independent SSIM).
void WriteFloats(const Picture& p, const std::string& path);

} // namespace study

#endif

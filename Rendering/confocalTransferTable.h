/**
 * @file confocalTransferTable.h
 * @brief Lookup tables of one channel's transfer functions for the ray caster.
 *
 * The transfer-function model gives every normalised value v in [0, 1] an opacity per unit of
 * world length α_tf(v) (µm for a calibrated stack) and optionally an RGB colour. A sample of
 * length ℓ then has transparency t = (1 - α_tf)^ℓ = exp(-κ ℓ), κ = -ln(1 - α_tf) the
 * extinction coefficient (eq. 2's τ). The tables hold κ (and, for a fixed sample length, t
 * itself, which saves an exp per sample) at Size evenly spaced values, read with linear
 * interpolation. A prefix count of the entries with κ > 0 answers "can any value in [a, b] be
 * seen?" in constant time, for empty-space skipping. VTK-free: the VTK adapter fills the
 * tables from vtkPiecewiseFunction / vtkColorTransferFunction::GetTable.
 */
#ifndef confocalTransferTable_h
#define confocalTransferTable_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace confocal::rendering
{

class TransferTable
{
public:
  static constexpr int Size = 4096;
  /// κ for α_tf = 1 (opaque in any length): large but finite, so that 0 * κ stays 0.
  static constexpr float OpaqueExtinction = 1e30f;

  /// alpha: Size values of α_tf at v = i / (Size - 1); clamped to [0, 1].
  void SetOpacity(const float* alpha)
  {
    this->Extinction.resize(Size);
    this->NonZero.assign(Size + 1, 0);
    for (int i = 0; i < Size; ++i)
    {
      const double a = std::min(std::max(static_cast<double>(alpha[i]), 0.0), 1.0);
      this->Extinction[i] = a < 1.0 ? static_cast<float>(-std::log1p(-a)) : OpaqueExtinction;
      if (!(this->Extinction[i] > 0.0f))
      {
        this->Extinction[i] = 0.0f;
      }
      this->NonZero[i + 1] = this->NonZero[i] + (this->Extinction[i] > 0.0f ? 1 : 0);
    }
    this->FixedLength = -1.0;
  }

  /// rgb: 3 Size values (r, g, b at v = i / (Size - 1)); null removes the colour table.
  void SetColor(const float* rgb)
  {
    this->Rgb.clear();
    this->MaximumColor = 0.0f;
    if (rgb)
    {
      this->Rgb.assign(rgb, rgb + 3 * Size);
      for (float& x : this->Rgb)
      {
        x = std::min(std::max(x, 0.0f), 1.0f);
        this->MaximumColor = std::max(this->MaximumColor, x);
      }
    }
  }

  /// Tabulates t(v) = exp(-κ(v) length) for samples of that fixed world length.
  void SetFixedLength(double length)
  {
    this->FixedLength = length;
    this->Fixed.resize(Size);
    for (int i = 0; i < Size; ++i)
    {
      this->Fixed[i] =
        static_cast<float>(std::exp(-static_cast<double>(this->Extinction[i]) * length));
    }
  }
  double GetFixedLength() const { return this->FixedLength; }

  /// κ(v) per unit world length.
  float GetExtinction(float v) const { return Lerp(this->Extinction.data(), v); }
  /// exp(-κ(v) ℓ) for ℓ = the fixed length.
  float GetFixedTransparency(float v) const { return Lerp(this->Fixed.data(), v); }
  /// exp(-κ(v) length) for any length >= 0.
  float GetTransparency(float v, double length) const
  {
    return std::exp(-this->GetExtinction(v) * static_cast<float>(length));
  }

  bool HasColor() const { return !this->Rgb.empty(); }
  float GetMaximumColor() const { return this->MaximumColor; }
  void GetColor(float v, float rgb[3]) const
  {
    const float x = v * (Size - 1);
    const int i = std::min(static_cast<int>(x), Size - 2);
    const float w = x - i;
    const float* p = this->Rgb.data() + 3 * i;
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] = p[k] + w * (p[k + 3] - p[k]);
    }
  }

  /// Whether some value in [lo, hi] (normalised) has κ > 0 under linear interpolation.
  bool AnyOpacity(float lo, float hi) const
  {
    lo = lo > 0.0f ? std::min(lo, 1.0f) : 0.0f;
    hi = hi > 0.0f ? std::min(hi, 1.0f) : 0.0f;
    const int i0 = static_cast<int>(std::floor(lo * (Size - 1)));
    const int i1 = std::min(static_cast<int>(std::ceil(hi * (Size - 1))), Size - 1);
    return i1 >= i0 && this->NonZero[i1 + 1] - this->NonZero[i0] > 0;
  }

private:
  /// v in [0, 1] (the sampler guarantees it).
  static float Lerp(const float* table, float v)
  {
    const float x = v * (Size - 1);
    const int i = std::min(static_cast<int>(x), Size - 2);
    const float w = x - i;
    return table[i] + w * (table[i + 1] - table[i]);
  }

  std::vector<float> Extinction, Fixed, Rgb;
  std::vector<int> NonZero;
  double FixedLength = -1.0;
  float MaximumColor = 0.0f;
};

} // namespace confocal::rendering

#endif

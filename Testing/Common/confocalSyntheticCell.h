// The synthetic cell of the ray-casting timings and benchmarks (Testing/Rendering/RayCastTiming,
// Testing/Benchmarks/BenchmarkRayCast's cell-N volumes): a membrane shell, a nucleus, vesicles
// and noise inside the cell, uint8, n^3 voxels of 1 um, in the array "Intensity". The noise is a
// fixed linear congruential sequence, so the volume is the same on every run and machine.
#ifndef confocalSyntheticCell_h
#define confocalSyntheticCell_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace confocal::testing
{

inline vtkSmartPointer<vtkImageData> SyntheticCell(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetName("Intensity");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  unsigned char* p = scalars->GetPointer(0);
  const double c = 0.5 * (n - 1), r = 0.42 * n;
  unsigned state = 12345u;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = (i - c) / r, y = (j - c) / (0.8 * r), z = (k - c) / (0.6 * r);
        const double d = std::sqrt(x * x + y * y + z * z);
        double v = 0.0;
        v += 180.0 * std::exp(-std::pow((d - 1.0) / 0.04, 2)); // membrane
        const double xn = x - 0.2, yn = y + 0.1;
        const double dn = std::sqrt(xn * xn + yn * yn + z * z);
        v += dn < 0.35 ? 220.0 * (1.0 - dn / 0.35 * 0.3) : 0.0; // nucleus
        const double xv = std::sin(9.0 * x) * std::sin(7.0 * y) * std::sin(8.0 * z);
        v += d < 0.95 && xv > 0.7 ? 120.0 : 0.0; // vesicles
        state = state * 1664525u + 1013904223u;
        v += d < 1.05 ? static_cast<double>(state >> 28) : 0.0; // noise inside the cell
        *p++ = static_cast<unsigned char>(std::min(255.0, v));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

} // namespace confocal::testing

#endif

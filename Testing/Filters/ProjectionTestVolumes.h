// Test volumes shared by the projection tests.
#ifndef ProjectionTestVolumes_h
#define ProjectionTestVolumes_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdint>

namespace confocal_test
{
// A deterministic pseudo-random volume with sparse bright voxels and many zeros, so that FIP
// and thresholds have something to find.
inline vtkSmartPointer<vtkImageData> MakeVolume(int type, int nx, int ny, int nz, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(2, 2 + nx - 1, -1, -1 + ny - 1, 5, 5 + nz - 1); // a non-zero extent origin
  image->SetSpacing(0.5, 0.25, 2.0);
  image->SetOrigin(10, 20, 30);
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::uint64_t state = 12345;
  const double maxValue = type == VTK_UNSIGNED_CHAR ? 255 : 4095;
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    double value = u < 0.6 ? 0.0 : std::floor((u - 0.6) / 0.4 * maxValue);
    if (type == VTK_FLOAT)
    {
      value = u < 0.6 ? 0.0 : (u - 0.6) * 3.7;
    }
    scalars->SetVariantValue(i, value);
  }
  return image;
}

} // namespace confocal_test

#endif

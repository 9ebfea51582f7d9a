// Helpers of the vtkConfocalRayCastFilter tests: volumes from functions, rendering into plain
// vectors, cameras aligned with voxel columns, error capture.
#ifndef RayCastTestUtilities_h
#define RayCastTestUtilities_h

#include "vtkConfocalRayCastFilter.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace raycasttest
{

/// A volume of dims points, spacing, origin; scalars "Intensity" of type T with nc
/// components, value f(i, j, k, c).
template <typename T>
vtkSmartPointer<vtkImageData> MakeVolume(const int dims[3], const double spacing[3],
  const double origin[3], int nc, const std::function<double(int, int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  auto scalars = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  scalars->SetName("Intensity");
  scalars->SetNumberOfComponents(nc);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  T* p = scalars->GetPointer(0);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        for (int c = 0; c < nc; ++c)
        {
          *p++ = static_cast<T>(f(i, j, k, c));
        }
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// What a rendering produced.
struct Image
{
  bool Ok = false;
  int Width = 0, Height = 0, Channels = 0;
  std::vector<float> Intensity, Rgba, Depth;

  float I(int i, int j, int c = 0) const
  {
    return this->Intensity[static_cast<std::size_t>((j * this->Width + i) * this->Channels + c)];
  }
  float A(int i, int j) const
  {
    return this->Rgba[static_cast<std::size_t>(4 * (j * this->Width + i) + 3)];
  }
  float D(int i, int j) const { return this->Depth[static_cast<std::size_t>(j * this->Width + i)]; }
  /// Two renderings are equal when both succeeded with the same size and arrays: a failed
  /// rendering equals nothing, not even another failure.
  bool operator==(const Image& o) const
  {
    return this->Ok && o.Ok && !this->Intensity.empty() && this->Width == o.Width &&
      this->Height == o.Height && this->Channels == o.Channels && this->Intensity == o.Intensity &&
      this->Rgba == o.Rgba && this->Depth == o.Depth;
  }
};

inline std::vector<float> Copy(vtkDataArray* array)
{
  std::vector<float> v;
  if (auto* f = vtkFloatArray::SafeDownCast(array))
  {
    v.assign(f->GetPointer(0), f->GetPointer(0) + f->GetNumberOfValues());
  }
  return v;
}

/// Renders (forcing re-execution) and copies the output arrays.
inline Image Render(vtkConfocalRayCastFilter* filter, vtkImageData* volume)
{
  filter->SetInputData(volume);
  filter->Modified();
  Image image;
  image.Ok = filter->GetExecutive()->Update() != 0;
  vtkImageData* out = filter->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  image.Width = dims[0];
  image.Height = dims[1];
  vtkPointData* pd = out->GetPointData();
  if (vtkDataArray* a = pd->GetArray("Intensity"))
  {
    image.Channels = a->GetNumberOfComponents();
    image.Intensity = Copy(a);
  }
  image.Rgba = Copy(pd->GetArray("RGBA"));
  image.Depth = Copy(pd->GetArray("Depth"));
  return image;
}

/**
 * A parallel camera looking down -z (from above: +z) whose W x H = nx x ny pixel centres are on
 * the voxel columns of an axis-aligned volume (pixel (i, j) on column (i, j)) when the x and y
 * spacings are equal (pixels are sy apart on both axes). `below` looks up
 * +z instead (image x then runs along -x: pixel (i, j) on column (nx - 1 - i, j)).
 */
inline void AlignedColumnCamera(
  vtkConfocalRayCastFilter* filter, vtkImageData* volume, bool below = false)
{
  int dims[3];
  volume->GetDimensions(dims);
  const double* s = volume->GetSpacing();
  const double* o = volume->GetOrigin();
  const double centre[3] = { o[0] + 0.5 * (dims[0] - 1) * s[0], o[1] + 0.5 * (dims[1] - 1) * s[1],
    o[2] + 0.5 * (dims[2] - 1) * s[2] };
  const double height = dims[2] * s[2] + 100.0;
  filter->SetOutputSize(dims[0], dims[1]);
  filter->ParallelProjectionOn();
  filter->SetParallelScale(0.5 * dims[1] * s[1]);
  filter->SetFocalPoint(centre[0], centre[1], centre[2]);
  filter->SetPosition(centre[0], centre[1], centre[2] + (below ? -height : height));
  filter->SetViewUp(0.0, 1.0, 0.0);
}

/// Collects the error messages of an object.
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
      { static_cast<ErrorCatcher*>(client)->Messages += static_cast<const char*>(call); });
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  std::string Messages;

private:
  vtkSmartPointer<vtkCallbackCommand> Command = vtkSmartPointer<vtkCallbackCommand>::New();
};

/// True if `v` has values and all of them are finite: an empty array (a failed rendering, a
/// missing array) is not "all finite".
inline bool AllFinite(const std::vector<float>& v)
{
  if (v.empty())
  {
    return false;
  }
  for (float x : v)
  {
    if (!std::isfinite(x))
    {
      return false;
    }
  }
  return true;
}

inline double MaxAbsDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size())
  {
    return HUGE_VAL;
  }
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    d = std::max(d, std::abs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
  }
  return d;
}

/// The RMS of a - b relative to the RMS of b (b the reference; 0 for a zero reference equal
/// to a).
inline double RelativeRms(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return HUGE_VAL;
  }
  double difference = 0.0, reference = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    difference += d * d;
    reference += static_cast<double>(b[i]) * static_cast<double>(b[i]);
  }
  return difference == 0.0 ? 0.0 : std::sqrt(difference / reference);
}

} // namespace raycasttest

#endif

#include "BenchmarkRayCastScenes.h"

#include "confocalSyntheticCell.h"
#include "vtkConfocalPhantomSource.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bench
{
namespace
{
/// Bounds, voxel size and the opaque fraction of the faces.
void Measure(Volume& volume)
{
  double spacing[3], first[3];
  int extent[6];
  volume.Image->GetSpacing(spacing);
  volume.Image->GetExtent(extent);
  volume.Image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
  for (int a = 0; a < 3; ++a)
  {
    const double last = first[a] + (extent[2 * a + 1] - extent[2 * a]) * spacing[a];
    volume.Bounds[2 * a] = first[a] - 0.5 * spacing[a];
    volume.Bounds[2 * a + 1] = last + 0.5 * spacing[a];
  }
  volume.VoxelSize = std::min({ spacing[0], spacing[1], spacing[2] });

  int dims[3];
  volume.Image->GetDimensions(dims);
  vtkDataArray* scalars = volume.Image->GetPointData()->GetScalars();
  const double threshold =
    volume.Range[0] + Optics::OpacityThreshold * (volume.Range[1] - volume.Range[0]);
  vtkIdType faceVoxels = 0, opaque = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        if (i == 0 || j == 0 || k == 0 || i == dims[0] - 1 || j == dims[1] - 1 || k == dims[2] - 1)
        {
          ++faceVoxels;
          const vtkIdType id =
            i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k);
          opaque += scalars->GetComponent(id, 0) > threshold ? 1 : 0;
        }
        else if (i == 1 && dims[0] > 2)
        {
          i = dims[0] - 2; // jump to the last face of the row
        }
      }
    }
  }
  volume.OpaqueFaceFraction = faceVoxels ? static_cast<double>(opaque) / faceVoxels : 0.0;
}
} // namespace

Volume MakeSyntheticCell(int n)
{
  auto image = confocal::testing::SyntheticCell(n);

  Volume volume;
  std::ostringstream name;
  name << "cell-" << n;
  volume.Name = name.str();
  std::ostringstream description;
  description << n << "^3 uint8, spacing 1 um: the synthetic cell (membrane, "
              << "nucleus, vesicles, noise), v = raw / 255";
  volume.Description = description.str();
  volume.Image = image;
  volume.Range[0] = 0.0;
  volume.Range[1] = 255.0;
  Measure(volume);
  return volume;
}

Volume MakePhantom(const std::string& preset, int channel)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset(preset.c_str());
  if (preset != (source->GetPreset() ? source->GetPreset() : ""))
  {
    throw std::runtime_error("unknown phantom preset \"" + preset + "\"");
  }
  source->Update();
  vtkSmartPointer<vtkImageData> image = source->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int channels = scalars->GetNumberOfComponents();
  if (channel < 0)
  {
    channel = channels > 1 ? 1 : 0;
  }
  if (channel >= channels)
  {
    throw std::runtime_error("preset \"" + preset + "\" has no channel " + std::to_string(channel));
  }
  std::string channelName = scalars->GetComponentName(channel) ? scalars->GetComponentName(channel)
                                                               : std::to_string(channel);
  if (channels > 1)
  {
    vtkNew<vtkImageExtractComponents> extract;
    extract->SetInputData(image);
    extract->SetComponents(channel);
    extract->Update();
    image = extract->GetOutput();
    image->GetPointData()->GetScalars()->SetName("Intensity");
  }
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();

  Volume volume;
  volume.Name = preset + (channels > 1 ? "/" + channelName : std::string());
  std::ostringstream description;
  description << "phantom preset " << preset << ": " << dims[0] << " x " << dims[1] << " x "
              << dims[2] << " " << image->GetPointData()->GetScalars()->GetDataTypeAsString()
              << ", spacing " << spacing[0] << " x " << spacing[1] << " x " << spacing[2] << " um";
  if (channels > 1)
  {
    description << ", channel " << channel << " (" << channelName << ") of " << channels;
  }
  const double top = source->GetBackground() + source->GetSignal();
  description << ", v = raw / " << top << " (Background + Signal)";
  volume.Description = description.str();
  volume.Image = image;
  volume.Range[0] = 0.0;
  volume.Range[1] = top;
  Measure(volume);
  return volume;
}

const std::vector<Look>& AllLooks()
{
  static const std::vector<Look> looks = { Look::Composite, Look::Shaded, Look::ShadedSpecular,
    Look::Maximum };
  return looks;
}

const char* LookName(Look look)
{
  switch (look)
  {
    case Look::Composite:
      return "composite";
    case Look::Shaded:
      return "composite + shading (a, d)";
    case Look::ShadedSpecular:
      return "composite + shading (a, d, s)";
    case Look::Maximum:
      return "MIP";
  }
  return "?";
}

Optics OpticsOf(Look look)
{
  Optics optics;
  switch (look)
  {
    case Look::Composite:
    case Look::Maximum:
      break;
    case Look::Shaded:
      optics.Shade = true;
      optics.UnitEmission = true;
      optics.Ambient = 0.3;
      optics.Diffuse = 0.7;
      break;
    case Look::ShadedSpecular:
      optics.Shade = true;
      optics.UnitEmission = true;
      optics.Ambient = 0.2;
      optics.Diffuse = 0.5;
      optics.Specular = 0.3;
      optics.SpecularPower = 10.0;
      break;
  }
  return optics;
}

vtkSmartPointer<vtkCamera> MakeCamera(const Volume& volume, bool central)
{
  const double* b = volume.Bounds;
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetViewAngle(30.0);
  const double distance =
    central ? radius / std::sin(0.5 * camera->GetViewAngle() * M_PI / 180.0) : 1000.0 * radius;
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1], centre[2] + distance);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->Azimuth(30.0);
  camera->Elevation(25.0);
  camera->OrthogonalizeViewUp();
  camera->SetParallelProjection(central ? 0 : 1);
  camera->SetParallelScale(radius);
  camera->SetClippingRange(
    std::max(distance - 2.0 * radius, 1e-3 * radius), distance + 2.0 * radius);
  return camera;
}

double RmsDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    throw std::runtime_error("images of different sizes");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

std::vector<float> Quantized8(const std::vector<float>& image)
{
  std::vector<float> out(image.size());
  std::transform(image.begin(), image.end(), out.begin(),
    [](float v)
    {
      const float clamped = std::min(std::max(v, 0.0f), 1.0f);
      return std::round(clamped * 255.0f) / 255.0f;
    });
  return out;
}

} // namespace bench

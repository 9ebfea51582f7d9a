#include "BenchmarkRayCastRenderers.h"

#include "vtkConfocalRayCastFilter.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace bench
{

//------------------------------------------------------------------------------
OursRenderer::OursRenderer() = default;
OursRenderer::~OursRenderer() = default;

void OursRenderer::Setup(const Volume& volume, vtkCamera* camera, int size, Look look,
  int traversal, double step, double tolerance)
{
  vtkConfocalRayCastFilter* f = this->Filter;
  f->SetInputData(volume.Image);
  f->SetCamera(camera);
  f->SetOutputSize(size, size);
  f->SetValueRange(volume.Range[0], volume.Range[1]);
  f->SetTraversal(traversal);
  f->SetSampleDistance(step);
  f->SetTerminationTolerance(tolerance);
  f->SetBackgroundIntensity(0.0);
  const Optics optics = OpticsOf(look);
  if (look == Look::Maximum)
  {
    f->SetModeToMaximumIntensity();
    return;
  }
  f->SetModeToFrontToBack();
  f->SetOpacityModelToTransferFunction();
  f->SetEmissionModel(optics.UnitEmission ? vtkConfocalRayCastFilter::UNIT_EMISSION
                                          : vtkConfocalRayCastFilter::VALUE_EMISSION);
  this->Opacity->RemoveAllPoints();
  this->Opacity->AddPoint(0.0, 0.0);
  this->Opacity->AddPoint(Optics::OpacityThreshold, 0.0);
  this->Opacity->AddPoint(1.0, Optics::OpacityMaximum);
  f->SetOpacityTransferFunction(0, this->Opacity);
  f->SetShade(optics.Shade);
  f->SetAmbientLightIntensity(1.0);
  f->SetAmbient(optics.Ambient);
  f->SetDiffuse(optics.Diffuse);
  f->SetSpecular(optics.Specular);
  f->SetSpecularPower(optics.SpecularPower);
  f->TwoSidedLightingOn();
  f->RemoveAllLights(); // the headlight: directional, along the view, intensity 1
}

void OursRenderer::Render()
{
  this->Filter->Modified();
  this->Filter->Update();
}

std::vector<float> OursRenderer::Image()
{
  this->Render();
  vtkDataArray* intensity = this->Filter->GetOutput()->GetPointData()->GetArray("Intensity");
  if (!intensity)
  {
    throw std::runtime_error("vtkConfocalRayCastFilter gave no image");
  }
  std::vector<float> image(static_cast<std::size_t>(intensity->GetNumberOfTuples()));
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    const double v = intensity->GetComponent(static_cast<vtkIdType>(i), 0);
    image[i] = static_cast<float>(std::min(std::max(v, 0.0), 1.0));
  }
  return image;
}

void MarkDataModified(const Volume& volume)
{
  volume.Image->GetPointData()->GetScalars()->Modified();
  volume.Image->Modified();
}

//------------------------------------------------------------------------------
struct VtkRenderers::Scene
{
  vtkSmartPointer<vtkVolume> Prop;
  vtkCamera* Camera = nullptr;
};

const char* VtkRenderers::MapperName(Mapper mapper)
{
  return mapper == FixedPoint ? "vtkFixedPointVolumeRayCastMapper"
                              : "vtkOpenGLGPUVolumeRayCastMapper";
}

VtkRenderers::VtkRenderers(int size, int threads)
  : Size(size)
  , Threads(threads)
{
  this->Window->SetOffScreenRendering(1);
  this->Window->SetSize(size, size);
  this->Window->SetMultiSamples(0);
  this->Window->AddRenderer(this->Renderer);
  this->Window->SetDesiredUpdateRate(1e-4); // a still render: no level of detail
  this->Renderer->SetBackground(0.0, 0.0, 0.0);
  this->Renderer->TwoSidedLightingOn();
  // One headlight, intensity 1, white. Its ambient colour is white: the fixed-point mapper's
  // ambient term is Ka * (light ambient colour), the GPU mapper's (headlight) Ka * colour.
  this->Renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  light->SetIntensity(1.0);
  light->SetAmbientColor(1.0, 1.0, 1.0);
  light->SetDiffuseColor(1.0, 1.0, 1.0);
  light->SetSpecularColor(1.0, 1.0, 1.0);
  this->Renderer->AddLight(light);
  this->Grabber->SetInput(this->Window);
  this->Grabber->SetInputBufferTypeToRGB();
  this->Grabber->ReadFrontBufferOff();
}

VtkRenderers::~VtkRenderers()
{
  this->Renderer->RemoveAllViewProps();
  this->Window->Finalize();
}

int VtkRenderers::Add(
  const Volume& volume, vtkCamera* camera, Look look, Mapper mapper, double step)
{
  const Optics optics = OpticsOf(look);
  const double lo = volume.Range[0], span = volume.Range[1] - volume.Range[0];
  vtkNew<vtkPiecewiseFunction> opacity; // raw values, per unit distance (1 um)
  vtkNew<vtkColorTransferFunction> colour;
  if (look == Look::Maximum)
  {
    opacity->AddPoint(lo, 1.0);
    opacity->AddPoint(lo + span, 1.0);
  }
  else
  {
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(lo + Optics::OpacityThreshold * span, 0.0);
    opacity->AddPoint(lo + span, Optics::OpacityMaximum);
  }
  if (optics.UnitEmission)
  {
    colour->AddRGBPoint(lo, 1.0, 1.0, 1.0);
    colour->AddRGBPoint(lo + span, 1.0, 1.0, 1.0);
  }
  else
  {
    colour->AddRGBPoint(lo, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(lo + span, 1.0, 1.0, 1.0);
  }
  vtkNew<vtkVolumeProperty> property;
  property->SetIndependentComponents(1);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetColor(colour);
  property->SetShade(optics.Shade ? 1 : 0);
  property->SetAmbient(optics.Ambient);
  property->SetDiffuse(optics.Diffuse);
  property->SetSpecular(optics.Specular);
  // The fixed-point mapper's specular term is Blinn's (N.H)^p, with H = L for a headlight in a
  // parallel view; p = 4h matches Phong's (V.R)^h = cos(2 theta)^h to second order in theta.
  property->SetSpecularPower(
    mapper == FixedPoint ? 4.0 * optics.SpecularPower : optics.SpecularPower);

  vtkSmartPointer<vtkVolumeMapper> volumeMapper;
  auto scene = std::make_unique<Scene>();
  const float distance = static_cast<float>(step * volume.VoxelSize); // world units
  if (mapper == FixedPoint)
  {
    auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
    fixed->SetAutoAdjustSampleDistances(0);
    fixed->SetLockSampleDistanceToInputSpacing(0);
    fixed->SetSampleDistance(distance);
    fixed->SetInteractiveSampleDistance(distance);
    fixed->SetImageSampleDistance(1.0f);
    fixed->SetMinimumImageSampleDistance(1.0f);
    fixed->SetMaximumImageSampleDistance(1.0f);
    fixed->SetIntermixIntersectingGeometry(0); // nothing to intermix
    fixed->SetNumberOfThreads(this->Threads);
    volumeMapper = fixed;
  }
  else
  {
    auto gpu = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetLockSampleDistanceToInputSpacing(0);
    gpu->SetSampleDistance(distance);
    gpu->SetImageSampleDistance(1.0f);
    gpu->SetMinimumImageSampleDistance(1.0f);
    gpu->SetMaximumImageSampleDistance(1.0f);
    gpu->SetUseJittering(0);
    volumeMapper = gpu;
  }
  volumeMapper->SetInputData(volume.Image);
  if (look == Look::Maximum)
  {
    volumeMapper->SetBlendModeToMaximumIntensity();
  }
  else
  {
    volumeMapper->SetBlendModeToComposite();
  }
  scene->Prop = vtkSmartPointer<vtkVolume>::New();
  scene->Prop->SetMapper(volumeMapper);
  scene->Prop->SetProperty(property);
  scene->Camera = camera;
  this->Scenes.push_back(std::move(scene));
  return static_cast<int>(this->Scenes.size()) - 1;
}

void VtkRenderers::Show(int id)
{
  if (id == this->Shown)
  {
    return;
  }
  const Scene& scene = *this->Scenes.at(static_cast<std::size_t>(id));
  this->Renderer->RemoveAllViewProps();
  this->Renderer->AddVolume(scene.Prop);
  this->Renderer->SetActiveCamera(scene.Camera);
  this->Shown = id;
}

void VtkRenderers::Render()
{
  this->Window->Render();
  this->Window->WaitForCompletion();
}

std::vector<float> VtkRenderers::Image()
{
  this->Render();
  this->Grabber->Modified();
  this->Grabber->Update();
  vtkImageData* frame = this->Grabber->GetOutput();
  int dims[3];
  frame->GetDimensions(dims);
  vtkDataArray* rgb = frame->GetPointData()->GetScalars();
  if (dims[0] != this->Size || dims[1] != this->Size || !rgb || rgb->GetNumberOfComponents() < 3)
  {
    throw std::runtime_error("unexpected framebuffer read-back");
  }
  std::vector<float> image(static_cast<std::size_t>(dims[0]) * dims[1]);
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    image[i] = static_cast<float>(rgb->GetComponent(static_cast<vtkIdType>(i), 0) / 255.0);
  }
  return image;
}

std::string VtkRenderers::GetOpenGLDescription()
{
  const std::string report = this->Window->ReportCapabilities();
  std::istringstream lines(report);
  std::string line, description;
  while (std::getline(lines, line))
  {
    if (line.find("OpenGL renderer string") != std::string::npos ||
      line.find("OpenGL version string") != std::string::npos)
    {
      description += (description.empty() ? "" : "; ") + line;
    }
  }
  return description.empty() ? report : description;
}

} // namespace bench

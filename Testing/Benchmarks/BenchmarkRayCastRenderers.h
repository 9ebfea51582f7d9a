// The three renderers of BenchmarkRayCast, each set up from the same Volume, Look and camera:
// vtkConfocalRayCastFilter, and VTK's vtkFixedPointVolumeRayCastMapper and
// vtkOpenGLGPUVolumeRayCastMapper in one offscreen render window. Every image comes back as
// one float per pixel in [0, 1] (j = 0 the bottom row).
#ifndef BenchmarkRayCastRenderers_h
#define BenchmarkRayCastRenderers_h

#include "BenchmarkRayCastScenes.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkCamera;
class vtkConfocalRayCastFilter;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkWindowToImageFilter;

namespace bench
{

/// Marks the volume's voxels modified, as a new time step would: the next rendering of every
/// renderer redoes what it derives from them (our block grid; the fixed-point mapper's
/// gradients and min-max volume; the GPU mapper's 3D texture).
void MarkDataModified(const Volume& volume);

/// vtkConfocalRayCastFilter, configured for one scene.
class OursRenderer
{
public:
  OursRenderer();
  ~OursRenderer();
  /// `traversal` as vtkConfocalRayCastFilter::Traversals, `step` its SampleDistance (voxels),
  /// `tolerance` its TerminationTolerance.
  void Setup(const Volume& volume, vtkCamera* camera, int size, Look look, int traversal,
    double step, double tolerance = 1e-4);
  /// Modified() + Update(): one rendering.
  void Render();
  /// Renders, then the Intensity clamped to [0, 1].
  std::vector<float> Image();

private:
  vtkNew<vtkConfocalRayCastFilter> Filter;
  vtkNew<vtkPiecewiseFunction> Opacity;
};

/// VTK's two mappers in one offscreen render window (black background, one headlight).
class VtkRenderers
{
public:
  enum Mapper
  {
    FixedPoint = 0,
    Gpu = 1
  };
  static const char* MapperName(Mapper mapper);

  /// A size x size window; the fixed-point mapper gets `threads` threads.
  VtkRenderers(int size, int threads);
  ~VtkRenderers();
  /// A volume prop (its own mapper and property) for one scene, sampled every `step` voxels
  /// (SampleDistance = step * Volume::VoxelSize); returns its id.
  int Add(const Volume& volume, vtkCamera* camera, Look look, Mapper mapper, double step = 1.0);
  /// Puts scene `id` (and its camera) in the renderer.
  void Show(int id);
  /// Render() + WaitForCompletion() (glFinish): one frame, without reading it back.
  void Render();
  /// Renders and reads the framebuffer back (8-bit RGB): red / 255 (the image is grey).
  std::vector<float> Image();
  /// GL_RENDERER and GL_VERSION of the context.
  std::string GetOpenGLDescription();

private:
  struct Scene;
  std::vector<std::unique_ptr<Scene>> Scenes;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkWindowToImageFilter> Grabber;
  int Size = 0;
  int Threads = 1;
  int Shown = -1;
};

} // namespace bench

#endif

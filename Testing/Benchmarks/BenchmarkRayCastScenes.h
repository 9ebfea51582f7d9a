// The scenes of BenchmarkRayCast: volumes, the optical settings every renderer is given, and
// the shared camera. What is compared, and how VTK's parameters map to ours, is documented in
// docs/benchmarks.md ("Ray casting against VTK's volume mappers").
#ifndef BenchmarkRayCastScenes_h
#define BenchmarkRayCastScenes_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkImageData;

namespace bench
{

/// One volume of the comparison: a single component (VTK's mappers render one with these
/// settings), the raw value range that maps to v in [0, 1], and the world box of the voxels.
struct Volume
{
  std::string Name;
  std::string Description;
  vtkSmartPointer<vtkImageData> Image;
  double Range[2] = { 0.0, 255.0 };
  double VoxelSize = 1.0;                  ///< the smallest spacing: world length of "1 voxel"
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< points +/- half a voxel (our box)
  /// Fraction of the voxels on the volume's faces above the opacity threshold: ours extends
  /// them by half a voxel, VTK's mappers stop at the face (see docs/benchmarks.md).
  double OpaqueFaceFraction = 0.0;
};

/// The synthetic cell of Testing/Rendering/RayCastTiming.cxx (membrane shell, nucleus,
/// vesicles, noise inside the cell), n^3 uint8, spacing 1 um: the volume of the timings in
/// docs/rendering.md.
Volume MakeSyntheticCell(int n);

/// A vtkConfocalPhantomSource preset; of a multi-channel preset only `channel` (< 0: channel
/// 1, "structures"). v = 1 at the clean value of density 1 (Background + Signal).
Volume MakePhantom(const std::string& preset, int channel);

/// The rows of the comparison.
enum class Look
{
  Composite,      ///< front-to-back compositing, emission = value (grey ramp)
  Shaded,         ///< compositing, ambient + diffuse, unit emission (white)
  ShadedSpecular, ///< compositing, ambient + diffuse + specular, unit emission (white)
  Maximum         ///< maximum intensity projection
};
const std::vector<Look>& AllLooks();
const char* LookName(Look look);

/// Optical settings, in normalised values v. The opacity transfer function is per um of world
/// length: 0 up to Threshold, then linear to Maximum at v = 1.
struct Optics
{
  static constexpr double OpacityThreshold = 0.1;
  static constexpr double OpacityMaximum = 0.3;
  double Ambient = 0.0;
  double Diffuse = 0.0;
  double Specular = 0.0;
  double SpecularPower = 1.0;
  bool Shade = false;
  bool UnitEmission = false;
};
Optics OpticsOf(Look look);

/// The view: an oblique parallel projection (azimuth 30 deg, elevation 25 deg from the
/// microscope's +z view) whose parallel scale frames the box's bounding sphere; the eye 1000
/// radii away (so that VTK's two headlights, a point light at the eye for the GPU mapper and a
/// directional one for the fixed-point mapper, coincide). `central` gives the 30 deg central
/// projection at vtkRenderer::ResetCamera's distance instead. The clipping range holds the
/// whole box.
vtkSmartPointer<vtkCamera> MakeCamera(const Volume& volume, bool central);

/// Root mean square of the difference of two images of the same size.
double RmsDifference(const std::vector<float>& a, const std::vector<float>& b);
/// Rounded to 8 bits (what an 8-bit framebuffer shows).
std::vector<float> Quantized8(const std::vector<float>& image);

} // namespace bench

#endif

/**
 * @class vtkConfocalVolumeRepresentation
 * @brief "Confocal Volume": ParaView's image volume representation drawn by
 * vtkConfocalVolumeMapper, the paper's CPU ray caster.
 *
 * Everything ParaView's own "Volume" representation does (the colour map and opacity of the
 * Color Map Editor, Shade, Ambient, Diffuse, Specular, SpecularPower, ScalarOpacityUnitDistance,
 * ordered compositing of the ranks' images under MPI, docs/distributed.md) with the mapper
 * swapped, as ParaView's
 * NVIDIA IndeX plugin does. The paper's settings are the Confocal* properties, passed to the
 * mapper (see vtkConfocalVolumeMapper for their meaning and ranges). ParaView's BlendMode does
 * not apply (ConfocalMode chooses the mode). Unlike ParaView's Volume, it draws the stack
 * without a colour array chosen (ParaView chooses one only for its own volume types): the active
 * point scalars, each channel in its colour; a chosen array is drawn through the colour map.
 */
#ifndef vtkConfocalVolumeRepresentation_h
#define vtkConfocalVolumeRepresentation_h

#include "ConfocalDVRParaViewRepresentationModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"

class vtkConfocalVolumeMapper;

class CONFOCALDVRPARAVIEWREPRESENTATION_EXPORT vtkConfocalVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkConfocalVolumeRepresentation* New();
  vtkTypeMacro(vtkConfocalVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The paper's settings, passed to vtkConfocalVolumeMapper (same names without "Confocal").
  void SetConfocalMode(int mode);
  void SetConfocalTraversal(int traversal);
  void SetConfocalSampleDistance(double distance);
  void SetConfocalOpacityModel(int model);
  void SetConfocalThreshold(double threshold);
  void SetConfocalTransparency(double transparency);
  void SetConfocalBackgroundIntensity(double intensity);
  void SetConfocalExposure(double exposure);
  void SetConfocalNeighbourhoodSize(int n);
  void SetConfocalActivityRadius(double radius);
  void SetConfocalFilterMethod(int method);
  void SetConfocalFilterUnits(int units);
  void SetConfocalFilterInterpolation(int interpolate);
  void SetConfocalMaximumImageSampleDistance(double distance);
  void SetConfocalFilteredVolumeMemoryLimit(double mebibytes);
  ///@}

  /// The superclass's (the volume property's shading); under MPI the pipeline updates again
  /// when the ghost voxels the gradients need change.
  void SetShade(bool shade);

  /// ParaView's blend modes are not the paper's: ConfocalMode decides (this does nothing).
  void SetBlendMode(int) {}

  /// The mapper (for tests and scripts that inspect the last frame).
  vtkConfocalVolumeMapper* GetConfocalMapper();

protected:
  vtkConfocalVolumeRepresentation();
  ~vtkConfocalVolumeRepresentation() override;

  /// The superclass's, then the active point scalars when no colour array is chosen.
  void UpdateMapperParameters() override;

  /// Under MPI, the ghost voxels the mapper's neighbourhoods reach
  /// (vtkConfocalVolumeMapper::GetRequiredGhostLevels).
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// The superclass's, except for a piece of a distributed volume: the mapper gets it with its
  /// ghost voxels (the superclass crops them) and the whole extent, and the bounds given to the
  /// view's ordered compositing are those of the voxels this rank owns.
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  /// The ghost levels the current settings need (RequestUpdateExtent asks for them under MPI).
  int RequiredGhostLevels();
  /// After a setting changed: the view renders again, and when the setting changed the ghost
  /// levels the pieces need, the representation updates its input first (MarkModified:
  /// ParaView updates a representation only then, so Modified alone would keep the pieces of
  /// the first update, e.g. without the ghost slices that shading or trilinear sampling needs).
  void SettingChanged(int ghostLevelsBefore);

  vtkConfocalVolumeRepresentation(const vtkConfocalVolumeRepresentation&) = delete;
  void operator=(const vtkConfocalVolumeRepresentation&) = delete;
};

#endif

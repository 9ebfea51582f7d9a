/**
 * @class vtkHanningLineFilter
 * @brief The paper's neighbourhood filter (§3.2, eq. 14-16) along one direction, as an image
 * filter: a confocal stack in, the filtered stack out (float).
 *
 * For every voxel P, the (2n+1)^3 voxels V around it (n = NeighbourhoodSize) are weighted by a
 * Hanning window of their distance from the line through P with direction p = Direction:
 * d_V = |p x v| / |p| with v the world vector from P to V (eq. 14), c_V = 1/2 (1 + cos(pi d_V /
 * r)) for d_V < r, 0 beyond (eq. 15), r = ActivityRadius; the output is the weighted mean
 * sum c_V f_V / sum c_V (eq. 16). It is a low-pass filter across the line and a box of 2n + 1
 * voxels along it: what vtkConfocalRayCastFilter applies at every sample of a ray of direction
 * p (its fast path renders exactly this volume in parallel projection).
 *
 * Units and conventions:
 * - Direction is in world (physical) coordinates, any non-zero length. Default (0, 0, 1), the
 *   microscope's optical axis.
 * - Units (the distances of eq. 14): PHYSICAL_UNITS (the default) measures world distances and
 *   ActivityRadius in units of the smallest spacing, so with anisotropic spacing (z 5 times x)
 *   a neighbour one slice away is 5 units away; VOXEL_UNITS measures distances between voxel
 *   indices (eq. 14 applied to the indices, the line's direction mapped to index space) and
 *   ActivityRadius in voxels along every axis: a neighbour one slice away is 1 away.
 * - Border: neighbours outside the volume are left out and the weights renormalised. With
 *   ActivityRadius 0 every weight vanishes and the output is the input (converted).
 * - Values: with an empty ValueRange (the default) the output is in the input's units (NaN read
 *   as 0); with ValueRange [low, high] the voxels are first normalised as by the ray caster,
 *   v = clamp((raw - low) / (high - low), 0, 1), and the output is in [0, 1].
 *
 * Input: a vtkImageData with point scalars (the array to process, by default the active
 * scalars) of any numeric type and any number of components (channels, each filtered on its
 * own), any spacing, origin, extent and direction matrix. Output: the same geometry with float
 * point scalars of the same name and component names, the input's field data (stack metadata)
 * passed on with SignificantBits 0. Memory: the output, 4 bytes per voxel and channel, and per
 * thread a workspace of about 4 (8 + 2n + 2)^3 floats.
 *
 * The work is split into bricks of 8^3 voxels over vtkSMPTools threads; each voxel's sum has one
 * fixed order, so the output does not depend on the number of threads. The kernel is
 * confocalHanningFilter.h (VTK-free), shared with the ray caster. See docs/hanning.md.
 */
#ifndef vtkHanningLineFilter_h
#define vtkHanningLineFilter_h

#include "ConfocalDVRFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class CONFOCALDVRFILTERS_EXPORT vtkHanningLineFilter : public vtkImageAlgorithm
{
public:
  enum UnitsTypes
  {
    PHYSICAL_UNITS = 0,
    VOXEL_UNITS = 1
  };

  static vtkHanningLineFilter* New();
  vtkTypeMacro(vtkHanningLineFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The line direction p, world coordinates, non-zero and finite (checked when filtering).
  /// Default (0, 0, 1).
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}

  ///@{
  /// n: the neighbourhood is the (2n+1)^3 voxels around each voxel, 0 to 8. Default 3 (the
  /// paper's figures).
  vtkSetClampMacro(NeighbourhoodSize, int, 0, 8);
  vtkGetMacro(NeighbourhoodSize, int);
  ///@}

  ///@{
  /// r_max of eq. 15, >= 0: in units of the smallest spacing (PHYSICAL_UNITS) or in voxels
  /// (VOXEL_UNITS). Default 3 (the paper's).
  vtkSetClampMacro(ActivityRadius, double, 0.0, 1e6);
  vtkGetMacro(ActivityRadius, double);
  ///@}

  ///@{
  /// The units of eq. 14's distances and of ActivityRadius: PHYSICAL_UNITS (world distances,
  /// the default) or VOXEL_UNITS (distances between voxel indices), as
  /// vtkConfocalRayCastFilter's FilterUnits.
  vtkSetClampMacro(Units, int, PHYSICAL_UNITS, VOXEL_UNITS);
  vtkGetMacro(Units, int);
  void SetUnitsToPhysical() { this->SetUnits(PHYSICAL_UNITS); }
  void SetUnitsToVoxel() { this->SetUnits(VOXEL_UNITS); }
  /// "Physical" or "Voxel".
  const char* GetUnitsAsString() const;
  ///@}

  ///@{
  /// Empty (high <= low, the default (0, 0)): output in the input's units. Otherwise the raw
  /// range mapped to [0, 1] before filtering, as vtkConfocalRayCastFilter's ValueRange.
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

protected:
  vtkHanningLineFilter();
  ~vtkHanningLineFilter() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Direction[3] = { 0.0, 0.0, 1.0 };
  int NeighbourhoodSize = 3;
  double ActivityRadius = 3.0;
  int Units = PHYSICAL_UNITS;
  double ValueRange[2] = { 0.0, 0.0 };

private:
  vtkHanningLineFilter(const vtkHanningLineFilter&) = delete;
  void operator=(const vtkHanningLineFilter&) = delete;
};

#endif

/**
 * @class vtkIntensityProjectionFilter
 * @brief FIP, MIP, SIP or AIP of a confocal stack along x, y or z (the paper's Fig. 6).
 *
 * Each output pixel reduces one column of voxels of the array to process (by default the active
 * point scalars; another point array with SetInputArrayToProcess) over a slab of the input:
 * - First (FIP): the first value strictly above Threshold met walking the column from the
 *   slab's low end (or its high end with FromHighEnd), 0 where there is none; with Threshold
 *   0 this is the paper's "first non-zero intensity";
 * - Maximum (MIP): the maximum of the column;
 * - Sum (SIP): the sum, accumulated in 64-bit integers (integer data) or double, output double;
 * - Average (AIP): the arithmetic mean over the slab, output double.
 * FIP and MIP keep the input scalar type. Every channel (component) is projected on its own.
 *
 * The output is the input's extent with the projected axis collapsed to one slice (index 0),
 * placed at the centre of the slab: origin and spacing stay those of the input, so the picture
 * lies in the volume's physical frame. The point scalars are named "Intensity" with the input's
 * channel names, and the stack metadata (vtkConfocalStackMetadata) is passed on.
 *
 * The projection is one streaming pass over the slab, split by output rows over vtkSMPTools
 * threads; each value depends on its column only, so the result does not depend on the
 * number of threads. See confocalIntensityProjection.h for the kernel.
 */
#ifndef vtkIntensityProjectionFilter_h
#define vtkIntensityProjectionFilter_h

#include "ConfocalDVRFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class CONFOCALDVRFILTERS_EXPORT vtkIntensityProjectionFilter : public vtkImageAlgorithm
{
public:
  static vtkIntensityProjectionFilter* New();
  vtkTypeMacro(vtkIntensityProjectionFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ProjectionModes
  {
    FIRST = 0,
    MAXIMUM = 1,
    SUM = 2,
    AVERAGE = 3
  };

  ///@{
  /// The reduction along each column (default MAXIMUM).
  vtkSetClampMacro(Mode, int, FIRST, AVERAGE);
  vtkGetMacro(Mode, int);
  void SetModeToFirst() { this->SetMode(FIRST); }
  void SetModeToMaximum() { this->SetMode(MAXIMUM); }
  void SetModeToSum() { this->SetMode(SUM); }
  void SetModeToAverage() { this->SetMode(AVERAGE); }
  static const char* GetModeAsString(int mode);
  ///@}

  ///@{
  /// The projected axis: 0 for x, 1 for y, 2 for z (default).
  vtkSetClampMacro(Axis, int, 0, 2);
  vtkGetMacro(Axis, int);
  ///@}

  ///@{
  /// The slab of slices to reduce, in structured (extent) coordinates along Axis, inclusive.
  /// It is clipped to the input's whole extent; the default covers all of it.
  vtkSetVector2Macro(SlabRange, int);
  vtkGetVector2Macro(SlabRange, int);
  ///@}

  ///@{
  /// FIP: a value counts as a hit when strictly above Threshold (data units, default 0).
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// FIP: walk columns from the slab's high end instead of its low end (default off).
  vtkSetMacro(FromHighEnd, vtkTypeBool);
  vtkGetMacro(FromHighEnd, vtkTypeBool);
  vtkBooleanMacro(FromHighEnd, vtkTypeBool);
  ///@}

protected:
  vtkIntensityProjectionFilter();
  ~vtkIntensityProjectionFilter() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = MAXIMUM;
  int Axis = 2;
  int SlabRange[2];
  double Threshold = 0.0;
  vtkTypeBool FromHighEnd = false;

private:
  vtkIntensityProjectionFilter(const vtkIntensityProjectionFilter&) = delete;
  void operator=(const vtkIntensityProjectionFilter&) = delete;

  // The slab clipped to `wholeExtent`; false if it is empty.
  bool ClipSlab(const int wholeExtent[6], int slab[2]) const;
};

#endif

// Placeholder so that the tree configures; replaced by the real class.
#ifndef vtkIntensityProjectionFilter_h
#define vtkIntensityProjectionFilter_h
#include "ConfocalDVRFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"
class CONFOCALDVRFILTERS_EXPORT vtkIntensityProjectionFilter : public vtkImageAlgorithm
{
public:
  static vtkIntensityProjectionFilter* New();
  vtkTypeMacro(vtkIntensityProjectionFilter, vtkImageAlgorithm);
protected:
  vtkIntensityProjectionFilter() = default;
  ~vtkIntensityProjectionFilter() override = default;
private:
  vtkIntensityProjectionFilter(const vtkIntensityProjectionFilter&) = delete;
  void operator=(const vtkIntensityProjectionFilter&) = delete;
};
#endif

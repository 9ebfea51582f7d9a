// Placeholder so that the tree configures; replaced by the real class.
#ifndef vtkConfocalPseudocolorFilter_h
#define vtkConfocalPseudocolorFilter_h
#include "ConfocalDVRRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"
class CONFOCALDVRRENDERING_EXPORT vtkConfocalPseudocolorFilter : public vtkImageAlgorithm
{
public:
  static vtkConfocalPseudocolorFilter* New();
  vtkTypeMacro(vtkConfocalPseudocolorFilter, vtkImageAlgorithm);
protected:
  vtkConfocalPseudocolorFilter() = default;
  ~vtkConfocalPseudocolorFilter() override = default;
private:
  vtkConfocalPseudocolorFilter(const vtkConfocalPseudocolorFilter&) = delete;
  void operator=(const vtkConfocalPseudocolorFilter&) = delete;
};
#endif

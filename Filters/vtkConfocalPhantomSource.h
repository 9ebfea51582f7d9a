// Placeholder so that the tree configures; replaced by the real class.
#ifndef vtkConfocalPhantomSource_h
#define vtkConfocalPhantomSource_h
#include "ConfocalDVRFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"
class CONFOCALDVRFILTERS_EXPORT vtkConfocalPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkConfocalPhantomSource* New();
  vtkTypeMacro(vtkConfocalPhantomSource, vtkImageAlgorithm);
protected:
  vtkConfocalPhantomSource() = default;
  ~vtkConfocalPhantomSource() override = default;
private:
  vtkConfocalPhantomSource(const vtkConfocalPhantomSource&) = delete;
  void operator=(const vtkConfocalPhantomSource&) = delete;
};
#endif

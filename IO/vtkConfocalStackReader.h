// Placeholder so that the tree configures; replaced by the real class.
#ifndef vtkConfocalStackReader_h
#define vtkConfocalStackReader_h
#include "ConfocalDVRIOModule.h" // for export macro
#include "vtkImageAlgorithm.h"
class CONFOCALDVRIO_EXPORT vtkConfocalStackReader : public vtkImageAlgorithm
{
public:
  static vtkConfocalStackReader* New();
  vtkTypeMacro(vtkConfocalStackReader, vtkImageAlgorithm);
protected:
  vtkConfocalStackReader() = default;
  ~vtkConfocalStackReader() override = default;
private:
  vtkConfocalStackReader(const vtkConfocalStackReader&) = delete;
  void operator=(const vtkConfocalStackReader&) = delete;
};
#endif

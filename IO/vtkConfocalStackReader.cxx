#include "vtkConfocalStackReader.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkConfocalStackReader);

#include "vtkConfocalPseudocolorFilter.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkConfocalPseudocolorFilter);

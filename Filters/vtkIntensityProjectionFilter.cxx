#include "vtkIntensityProjectionFilter.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkIntensityProjectionFilter);

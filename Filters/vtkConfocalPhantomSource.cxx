#include "vtkConfocalPhantomSource.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkConfocalPhantomSource);

#include "ConfocalDVRPluginStartup.h"

#include "vtkConfocalThreads.h"

void ConfocalDVRPluginStartup()
{
  vtkConfocalThreads::UseParallelBackend();
}

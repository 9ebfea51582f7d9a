#include "vtkConfocalThreads.h"

#include "vtkSMPTools.h"

#include <cstdlib>
#include <cstring>

const char* vtkConfocalThreads::UseParallelBackend(int numberOfThreads)
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
    std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0)
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  if (numberOfThreads > 0)
  {
    vtkSMPTools::Initialize(numberOfThreads);
  }
  return vtkSMPTools::GetBackend();
}

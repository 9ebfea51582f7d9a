/**
 * @class vtkConfocalThreads
 * @brief Makes vtkSMPTools multithreaded where VTK's build defaults to one thread.
 *
 * ConfocalDVR's filters split their work with vtkSMPTools. The ParaView 5.11 SDK's VTK is built
 * with the Sequential backend as its default (STDThread is compiled in but not chosen), so
 * without help every filter would run on one core there; Debian's VTK 9.1 defaults to TBB.
 * UseParallelBackend() switches Sequential to STDThread unless the user chose a backend with
 * the VTK_SMP_BACKEND_IN_USE environment variable. Programs, tests and the ParaView plugin call
 * it once at start-up.
 */
#ifndef vtkConfocalThreads_h
#define vtkConfocalThreads_h

#include "ConfocalDVRCommonModule.h" // for export macro

class CONFOCALDVRCOMMON_EXPORT vtkConfocalThreads
{
public:
  /// Chooses a parallel backend if VTK's is sequential and the user did not choose; then, if
  /// `numberOfThreads` > 0, limits vtkSMPTools to that many threads. Returns the backend in use.
  static const char* UseParallelBackend(int numberOfThreads = 0);
};

#endif

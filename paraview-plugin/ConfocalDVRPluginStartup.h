// Called by ParaView when it loads the ConfocalDVR plugin.
#ifndef ConfocalDVRPluginStartup_h
#define ConfocalDVRPluginStartup_h

/// Makes vtkSMPTools multithreaded (ParaView 5.11's VTK defaults to one thread) unless the user
/// chose a backend with VTK_SMP_BACKEND_IN_USE. See vtkConfocalThreads.
void ConfocalDVRPluginStartup();

#endif

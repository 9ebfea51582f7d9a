// ConfocalDVR in a VTK application, in one page: read a confocal stack (or make the built-in
// phantom), render it on the CPU with back-to-front compositing and Phong shading (the paper's
// Fig. 15 settings) through a vtkCamera, and write the picture as a PNG.
//
//   minimal-confocal-dvr OUT.png [STACK.tif]
//
// Build it in ConfocalDVR's tree (target minimal-confocal-dvr) or on its own against an
// installed ConfocalDVR: see CMakeLists.txt next to this file and docs/user-guide.md.
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalPseudocolorFilter.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalStackReader.h"
#include "vtkConfocalThreads.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkSmartPointer.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2 || argc > 3)
  {
    std::cerr << "usage: minimal-confocal-dvr OUT.png [STACK.tif]\n";
    return 2;
  }
  // vtkSMPTools runs the ray caster on all cores (the ParaView SDK's VTK defaults to one).
  vtkConfocalThreads::UseParallelBackend();

  // The stack: a multi-page TIFF, ImageJ hyperstack or OME-TIFF (voxel size in micrometres and
  // channels from its metadata), or the phantom. Both give the same layout: point scalars
  // "Intensity", one component per channel.
  vtkSmartPointer<vtkImageAlgorithm> stack;
  if (argc == 3)
  {
    vtkNew<vtkConfocalStackReader> reader;
    reader->SetFileName(argv[2]);
    stack = reader;
  }
  else
  {
    vtkNew<vtkConfocalPhantomSource> phantom;
    phantom->SetPreset("paramecium-18");
    stack = phantom;
  }
  stack->Update();
  vtkImageData* volume = vtkImageData::SafeDownCast(stack->GetOutputDataObject(0));
  if (!volume || volume->GetNumberOfPoints() == 0)
  {
    std::cerr << "minimal-confocal-dvr: no voxels were read\n";
    return 1;
  }

  // The ray caster: a vtkImageAlgorithm, volume in, image out. Values are normalised per
  // channel to [0, 1]; samples above the threshold have transparency t and emit their value.
  vtkNew<vtkConfocalRayCastFilter> dvr;
  dvr->SetInputData(volume);
  dvr->SetModeToBackToFront();
  dvr->SetThreshold(0.15);
  dvr->SetTransparency(0.85);
  dvr->SetBackgroundIntensity(0.2);
  dvr->ShadeOn(); // one headlight unless AddDirectionalLight() adds lights
  dvr->SetOutputSize(400, 300);

  // The camera: any vtkCamera, e.g. your renderer's (renderer->GetActiveCamera()), so that
  // the image follows the user's view. ResetCamera frames the stack from +z.
  vtkNew<vtkCamera> camera;
  camera->SetViewAngle(15.0);
  dvr->SetCamera(camera);
  dvr->ResetCamera(volume);
  camera->Elevation(-30.0);
  camera->OrthogonalizeViewUp();
  camera->Dolly(1.8);

  // For a picture: each channel windowed and coloured (pseudocolour), then 8 bits.
  vtkNew<vtkConfocalPseudocolorFilter> colour;
  colour->SetInputConnection(dvr->GetOutputPort());
  vtkNew<vtkImageShiftScale> bytes;
  bytes->SetInputConnection(colour->GetOutputPort());
  bytes->SetScale(255.0);
  bytes->SetOutputScalarTypeToUnsignedChar();
  bytes->ClampOverflowOn();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(bytes->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  if (writer->GetErrorCode() != 0 || dvr->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "minimal-confocal-dvr: rendering or writing " << argv[1] << " failed\n";
    return 1;
  }
  return 0;
}

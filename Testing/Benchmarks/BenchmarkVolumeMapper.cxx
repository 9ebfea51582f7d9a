// Benchmark of vtkConfocalVolumeMapper in a render window (docs/benchmarks.md, "The volume
// mapper"): frames per second while the camera turns (the interactor's desired update rate, 15
// frames/s, as VTK's interactor asks while the mouse moves) and the still frame against
// vtkConfocalRayCastFilter rendering the same picture, in one process.
//
//   xvfb-run -a -s "-screen 0 1024x768x24 -noreset" build/release/bin/BenchmarkVolumeMapper
//     [--volume=euplotes-2x27] [--size=512] [--frames=40] [--repetitions=5] [--smoke]
//
// Rows: composite (BtF, the paper's transparency model, Phong), the same with the Hanning filter
// n = 3 (fast path), MIP. For each: the median interactive frame time while turning 3 degrees a
// frame and its frames per second, the rays cast per interactive frame (the preview's
// resolution), the still frame's median time, the filter's median time for the same camera and
// size, and their ratio. Without an X display the program exits with 77 (skipped).
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalThreads.h"
#include "vtkConfocalVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Volume = "euplotes-2x27";
  int Size = 512;
  int Frames = 40;
  int Repetitions = 5;
  bool Smoke = false;
};

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Row
{
  const char* Name;
  int Mode;
  int Hanning;
  bool Shade;
};
} // namespace

int main(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&a](const char* key) { return a.substr(std::strlen(key)); };
    if (a.rfind("--volume=", 0) == 0)
    {
      o.Volume = value("--volume=");
    }
    else if (a.rfind("--size=", 0) == 0)
    {
      o.Size = std::atoi(value("--size=").c_str());
    }
    else if (a.rfind("--frames=", 0) == 0)
    {
      o.Frames = std::atoi(value("--frames=").c_str());
    }
    else if (a.rfind("--repetitions=", 0) == 0)
    {
      o.Repetitions = std::atoi(value("--repetitions=").c_str());
    }
    else if (a == "--smoke")
    {
      o.Smoke = true;
      o.Volume = "sphere";
      o.Size = 128;
      o.Frames = 4;
      o.Repetitions = 1;
    }
    else
    {
      std::cerr << "BenchmarkVolumeMapper: unknown argument " << a << "\n";
      return 2;
    }
  }
  if (!std::getenv("DISPLAY"))
  {
    std::cerr << "BenchmarkVolumeMapper: no X display (run it under xvfb-run); skipped\n";
    return 77;
  }
  const char* backend = vtkConfocalThreads::UseParallelBackend();

  vtkNew<vtkConfocalPhantomSource> phantom;
  phantom->SetPreset(o.Volume.c_str());
  phantom->Update();
  vtkImageData* volume = phantom->GetOutput();
  int dims[3];
  volume->GetDimensions(dims);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(o.Size, o.Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkConfocalVolumeMapper> mapper;
  mapper->SetInputData(volume);
  vtkNew<vtkVolumeProperty> property;
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  renderer->AddVolume(actor);

  std::printf("BenchmarkVolumeMapper: %s (%d x %d x %d x %d), %d x %d window, vtkSMPTools %s\n\n",
    o.Volume.c_str(), dims[0], dims[1], dims[2], volume->GetNumberOfScalarComponents(), o.Size,
    o.Size, backend);
  std::printf("| scene | interactive frame | frames/s | rays per frame | still frame | filter | "
              "still / filter |\n| --- | --- | --- | --- | --- | --- | --- |\n");
  const Row rows[] = {
    { "BtF, Phong", vtkConfocalVolumeMapper::BACK_TO_FRONT, 0, true },
    { "BtF, Phong, Hanning n = 3 (fast)", vtkConfocalVolumeMapper::BACK_TO_FRONT, 3, true },
    { "MIP", vtkConfocalVolumeMapper::MAXIMUM_INTENSITY, 0, false },
  };
  for (const Row& row : rows)
  {
    mapper->SetMode(row.Mode);
    mapper->SetNeighbourhoodSize(row.Hanning);
    mapper->SetExposure(0.5);
    property->SetShade(row.Shade);
    renderer->ResetCamera();
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->Elevation(20.0);
    camera->OrthogonalizeViewUp();

    // Turning: the interactor's rate while the mouse moves; 3 degrees a frame.
    window->SetDesiredUpdateRate(15.0);
    window->Render(); // (the first frame measures the cost per ray)
    std::vector<double> frames;
    long long rays = 0;
    for (int f = 0; f < o.Frames; ++f)
    {
      camera->Azimuth(3.0);
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      frames.push_back(Seconds(start));
      rays += static_cast<long long>(mapper->GetLastImageSize()[0]) * mapper->GetLastImageSize()[1];
    }
    const double frame = Median(frames);

    // Still: one ray per pixel, against the filter for the same camera and size.
    window->SetDesiredUpdateRate(0.0001);
    vtkNew<vtkConfocalRayCastFilter> filter;
    filter->SetInputData(volume);
    filter->SetCamera(camera);
    filter->SetOutputSize(o.Size, o.Size);
    filter->SetMode(row.Mode);
    filter->SetThreshold(mapper->GetThreshold());
    filter->SetTransparency(mapper->GetTransparency());
    filter->SetShade(row.Shade);
    filter->SetAmbientLightIntensity(1.0);
    filter->SetAmbient(0.2);
    filter->SetDiffuse(0.7);
    filter->SetSpecular(0.3);
    filter->SetNeighbourhoodSize(row.Hanning);
    std::vector<double> still, filtered;
    window->Render(); // warm caches (block grid, filtered volume of this direction)
    filter->Update();
    for (int r = 0; r < o.Repetitions; ++r)
    {
      auto start = std::chrono::steady_clock::now();
      actor->Modified(); // (a still frame of the same view: the caches are warm for both)
      window->Render();
      still.push_back(Seconds(start));
      filter->Modified();
      start = std::chrono::steady_clock::now();
      filter->Update();
      filtered.push_back(Seconds(start));
    }
    const double s = Median(still), t = Median(filtered);
    std::printf("| %s | %.3f s | %.1f | %lld | %.3f s | %.3f s | %.2f |\n", row.Name, frame,
      frame > 0.0 ? 1.0 / frame : 0.0, o.Frames > 0 ? rays / o.Frames : 0, s, t,
      t > 0.0 ? s / t : 0.0);
  }
  return 0;
}

// Tests of vtkConfocalVolumeMapper in a real (Xvfb) render window: its still image against
// vtkConfocalRayCastFilter's for the same camera and settings (parallel, central, inside the
// cell; several modes; the Hanning filter), opaque geometry in front of and behind the volume
// against the premultiplied "over" of the two pictures, interactive frames, errors; the
// colours (the stack's, the property's per component), the array chosen by name, VTK's blend
// modes, the transfer-function model's unit distance against its closed form, an aborted frame.
#include "vtkConfocalPhantomSource.h"
#include "vtkConfocalRayCastFilter.h"
#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
constexpr int Size = 160;

/// 8-bit RGB of a W x H image, row 0 at the bottom.
struct Picture
{
  std::vector<int> Rgb;
  int At(int i, int j, int k) const
  {
    return this->Rgb[static_cast<std::size_t>(3 * (j * Size + i) + k)];
  }
};

struct Comparison
{
  double Rms = 0.0; // in units of 1/255
  int Largest = 0;
};

/// With CONFOCAL_TEST_SAVE set, writes a picture there as a PPM (to look at failures).
void Save(const Picture& p, const std::string& name)
{
  const char* dir = std::getenv("CONFOCAL_TEST_SAVE");
  if (!dir)
  {
    return;
  }
  std::string file = std::string(dir) + "/" + name + ".ppm";
  std::replace(
    file.begin() + static_cast<std::ptrdiff_t>(std::strlen(dir)) + 1, file.end(), ' ', '_');
  std::ofstream out(file, std::ios::binary);
  out << "P6\n" << Size << " " << Size << "\n255\n";
  for (int j = Size - 1; j >= 0; --j)
  {
    for (int i = 0; i < Size; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        out.put(static_cast<char>(p.At(i, j, k)));
      }
    }
  }
}

Comparison Compare(const Picture& a, const Picture& b)
{
  Comparison c;
  double sum = 0.0;
  for (std::size_t k = 0; k < a.Rgb.size(); ++k)
  {
    const int d = std::abs(a.Rgb[k] - b.Rgb[k]);
    sum += static_cast<double>(d) * d;
    c.Largest = std::max(c.Largest, d);
  }
  c.Rms = std::sqrt(sum / static_cast<double>(a.Rgb.size()));
  return c;
}

/// A smooth test cell: 72 x 64 x 40 points, spacing 1 x 1 x 1.5, uint16; channel 0 a bright
/// nucleus and a dimmer shell, channel 1 (if any) blobs elsewhere. Smooth, so that shading and
/// compositing show gradations (a picture that saturates compares nothing).
vtkSmartPointer<vtkImageData> Cell(int channels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(72, 64, 40);
  image->SetSpacing(1.0, 1.0, 1.5);
  image->SetOrigin(-10.0, 5.0, 2.0);
  vtkNew<vtkUnsignedShortArray> scalars;
  scalars->SetName("Intensity");
  scalars->SetNumberOfComponents(channels);
  scalars->SetNumberOfTuples(72 * 64 * 40);
  unsigned short* p = scalars->GetPointer(0);
  auto blob = [](double x, double y, double z, double cx, double cy, double cz, double r) {
    return std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) / (r * r));
  };
  for (int k = 0; k < 40; ++k)
  {
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 72; ++i)
      {
        const double x = i, y = j, z = 1.5 * k;
        const double shell =
          std::exp(-std::pow(std::sqrt((x - 36) * (x - 36) / 900.0 + (y - 32) * (y - 32) / 625.0 +
                               (z - 30) * (z - 30) / 576.0) -
                       1.0,
                     2) /
            0.01);
        const double nucleus = blob(x, y, z, 40, 30, 28, 9);
        *p++ = static_cast<unsigned short>(3000.0 * nucleus + 1200.0 * shell);
        if (channels > 1)
        {
          *p++ = static_cast<unsigned short>(
            2500.0 * (blob(x, y, z, 22, 40, 36, 6) + blob(x, y, z, 50, 44, 24, 5)));
        }
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// A phantom volume (small presets, clean: deterministic and quick).
vtkSmartPointer<vtkImageData> Phantom(const char* preset)
{
  vtkNew<vtkConfocalPhantomSource> source;
  source->SetPreset(preset);
  source->Update();
  return source->GetOutput();
}

/// The one render window of the tests (one X connection: an Xvfb started without -noreset
/// resets when its last client leaves, and a window opened meanwhile cannot connect).
vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetSize(Size, Size);
    window->SetMultiSamples(0);
  }
  return window;
}

/// A renderer of the shared window with the volume drawn by the mapper.
struct Scene
{
  vtkRenderWindow* Window = SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkConfocalVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  explicit Scene(vtkImageData* image)
  {
    this->Window->SetDesiredUpdateRate(0.0001);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Mapper->SetInputData(image);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->ResetCamera();
  }
  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }

  Picture Shot()
  {
    this->Window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    this->Window->GetPixelData(0, 0, Size - 1, Size - 1, 0, pixels);
    Picture p;
    p.Rgb.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * Size * Size);
    return p;
  }
};

/// The filter with the mapper's settings and the renderer's camera, as an 8-bit picture over
/// black; also its float RGBA for "over" oracles.
struct FilterPicture
{
  Picture Eight;
  std::vector<float> Rgba;
};

FilterPicture Filtered(Scene& scene, vtkImageData* image)
{
  vtkConfocalVolumeMapper* m = scene.Mapper;
  vtkVolumeProperty* p = scene.Property;
  vtkNew<vtkConfocalRayCastFilter> filter;
  filter->SetInputData(image);
  filter->SetCamera(scene.Renderer->GetActiveCamera());
  filter->SetOutputSize(Size, Size);
  filter->SetMode(m->GetMode());
  filter->SetTraversal(m->GetTraversal());
  filter->SetThreshold(m->GetThreshold());
  filter->SetTransparency(m->GetTransparency());
  filter->SetBackgroundIntensity(m->GetBackgroundIntensity());
  filter->SetShade(p->GetShade());
  filter->SetAmbientLightIntensity(1.0);
  filter->SetAmbient(p->GetAmbient());
  filter->SetDiffuse(p->GetDiffuse());
  filter->SetSpecular(p->GetSpecular());
  filter->SetSpecularPower(p->GetSpecularPower());
  filter->SetNeighbourhoodSize(m->GetNeighbourhoodSize());
  filter->SetActivityRadius(m->GetActivityRadius());
  filter->SetFilterUnits(m->GetFilterUnits());
  filter->SetFilterInterpolation(m->GetFilterInterpolation());
  filter->SetFilterMethod(m->GetFilterMethod());
  filter->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  FilterPicture f;
  if (!rgba || rgba->GetNumberOfTuples() != Size * Size)
  {
    ADD_FAILURE() << "the filter did not render";
    return f;
  }
  f.Rgba.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * Size * Size);
  const bool projection = m->GetMode() < vtkConfocalVolumeMapper::BACK_TO_FRONT;
  const float exposure = static_cast<float>(m->GetEffectiveExposure());
  for (int k = 0; k < Size * Size; ++k)
  {
    for (int q = 0; q < 3; ++q)
    {
      float x = f.Rgba[static_cast<std::size_t>(4 * k + q)];
      if (m->GetMode() == vtkConfocalVolumeMapper::SUM_INTENSITY && projection)
      {
        x = 0.0f; // (not compared)
      }
      x = std::min(std::max(x * exposure, 0.0f), 1.0f);
      f.Eight.Rgb.push_back(static_cast<int>(x * 255.0f + 0.5f));
    }
  }
  return f;
}

/// Counts an object's ErrorEvents (errors reported once, not every frame).
struct ErrorCount
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Observer;
  explicit ErrorCount(vtkObject* watched)
  {
    this->Observer->SetClientData(&this->Count);
    this->Observer->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
    watched->AddObserver(vtkCommand::ErrorEvent, this->Observer);
  }
  ErrorCount(const ErrorCount&) = delete; // (the observer points at Count)
  ErrorCount& operator=(const ErrorCount&) = delete;
};

void Aim(vtkCamera* camera, const double position[3], const double focal[3], bool parallel,
  double angle, double scale)
{
  camera->SetPosition(position[0], position[1], position[2]);
  camera->SetFocalPoint(focal[0], focal[1], focal[2]);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->OrthogonalizeViewUp();
  camera->SetParallelProjection(parallel);
  camera->SetViewAngle(angle);
  camera->SetParallelScale(scale);
}
} // namespace

TEST(ConfocalVolumeMapper, StillImageIsTheFiltersForTheSameCamera)
{
  struct Case
  {
    std::string Name;
    double Position[3];
    bool Parallel;
    double Angle;
    int Mode;
    bool Shade;
    int Hanning;
    int Method;
    int Channels;
    int Units = vtkConfocalVolumeMapper::PHYSICAL_UNITS;
    bool Interpolate = true;
  };
  double c[3];
  Cell(1)->GetCenter(c);
  const Case cases[] = {
    { "parallel BtF shaded", { c[0] + 60, c[1] + 40, c[2] + 120 }, true, 30, 4, true, 0, 1, 1 },
    { "parallel MIP", { c[0] - 70, c[1] + 20, c[2] + 100 }, true, 30, 1, false, 0, 1, 1 },
    { "central FtB", { c[0] + 50, c[1] - 60, c[2] + 110 }, false, 35, 5, false, 0, 1, 1 },
    { "central BtF shaded", { c[0] - 30, c[1] + 50, c[2] - 120 }, false, 25, 4, true, 0, 1, 1 },
    { "central FIP", { c[0] + 90, c[1] + 10, c[2] + 40 }, false, 40, 0, false, 0, 1, 1 },
    { "central AIP", { c[0] + 10, c[1] + 90, c[2] + 40 }, false, 40, 3, false, 0, 1, 1 },
    { "inside BtF shaded", { c[0] + 5, c[1] + 3, c[2] + 2 }, false, 60, 4, true, 0, 1, 1 },
    { "parallel BtF Hanning fast", { c[0] + 60, c[1] + 40, c[2] + 120 }, true, 30, 4, true, 2, 1,
      1 },
    { "central BtF Hanning exact", { c[0] + 50, c[1] - 60, c[2] + 110 }, false, 35, 4, false, 1, 0,
      1 },
    { "two channels central BtF", { c[0] - 40, c[1] - 50, c[2] + 100 }, false, 35, 4, true, 0, 1,
      2 },
    { "two channels parallel MIP", { c[0] + 40, c[1] + 50, c[2] + 100 }, true, 30, 1, false, 0, 1,
      2 },
    // The filter's units and where voxel samples read it (1.5:1 voxels: both change the picture).
    { "central BtF Hanning voxel units", { c[0] + 50, c[1] - 60, c[2] + 110 }, false, 35, 4, false,
      2, 0, 1, vtkConfocalVolumeMapper::VOXEL_UNITS, true },
    { "parallel FtB Hanning at voxel centres", { c[0] + 60, c[1] + 40, c[2] + 120 }, true, 30, 5,
      true, 2, 1, 1, vtkConfocalVolumeMapper::PHYSICAL_UNITS, false },
  };
  for (const Case& k : cases)
  {
    vtkSmartPointer<vtkImageData> image = Cell(k.Channels);
    Scene scene(image);
    Aim(scene.Renderer->GetActiveCamera(), k.Position, c, k.Parallel, k.Angle, 40.0);
    scene.Renderer->ResetCameraClippingRange();
    scene.Mapper->SetMode(k.Mode);
    scene.Mapper->SetThreshold(0.1);
    scene.Mapper->SetTransparency(0.93);
    // Bright, barely saturated (the automatic exposure is tested on its own).
    scene.Mapper->SetExposure(k.Mode < vtkConfocalVolumeMapper::BACK_TO_FRONT ? 1.0 : 0.3);
    scene.Mapper->SetNeighbourhoodSize(k.Hanning);
    scene.Mapper->SetFilterMethod(k.Method);
    scene.Property->SetShade(k.Shade);
    scene.Property->SetAmbient(0.2);
    scene.Property->SetDiffuse(0.6);
    scene.Property->SetSpecular(0.3);
    if (k.Units != vtkConfocalVolumeMapper::PHYSICAL_UNITS || !k.Interpolate)
    {
      // The setting changes the filter's picture, or the comparison below would not test it.
      const FilterPicture defaults = Filtered(scene, image);
      scene.Mapper->SetFilterUnits(k.Units);
      scene.Mapper->SetFilterInterpolation(k.Interpolate);
      const Comparison change = Compare(Filtered(scene, image).Eight, defaults.Eight);
      EXPECT_GT(change.Rms, 1.0) << k.Name << ": the setting changes the picture by RMS "
                                 << change.Rms << "/255 only";
    }
    const Picture mapped = scene.Shot();
    const FilterPicture filtered = Filtered(scene, image);
    ASSERT_EQ(filtered.Eight.Rgb.size(), mapped.Rgb.size()) << k.Name;
    const Comparison d = Compare(mapped, filtered.Eight);
    Save(mapped, k.Name + " mapper");
    Save(filtered.Eight, k.Name + " filter");
    EXPECT_LE(d.Rms, 1.0) << k.Name << ": RMS " << d.Rms << "/255, largest " << d.Largest;
    EXPECT_LE(d.Largest, 8) << k.Name;
    // Not black: the comparison compares pictures.
    int lit = 0;
    for (int v : filtered.Eight.Rgb)
    {
      lit += v > 16 ? 1 : 0;
    }
    EXPECT_GT(lit, 300) << k.Name;
    std::cout << k.Name << ": RMS " << d.Rms << "/255, largest " << d.Largest << "/255\n";
  }
}

TEST(ConfocalVolumeMapper, OpaqueGeometryInFrontHidesItAndBehindDoesNot)
{
  vtkSmartPointer<vtkImageData> image = Phantom("sphere");
  double c[3], bounds[6];
  image->GetCenter(c);
  image->GetBounds(bounds);
  const double eye[3] = { c[0], c[1], c[2] + 200.0 };
  for (const double z : { bounds[5] + 30.0, bounds[4] - 30.0 }) // in front, behind
  {
    const bool front = z > c[2];
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(c[0], c[1], z);
    ball->SetRadius(12.0);
    ball->SetThetaResolution(48);
    ball->SetPhiResolution(48);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ball->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(ballMapper);
    actor->GetProperty()->SetColor(0.2, 0.4, 1.0);
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);

    Scene scene(image);
    Aim(scene.Renderer->GetActiveCamera(), eye, c, true, 30.0, 45.0);
    scene.Renderer->AddActor(actor);
    scene.Renderer->ResetCameraClippingRange();
    scene.Mapper->SetMode(vtkConfocalVolumeMapper::BACK_TO_FRONT);
    scene.Mapper->SetThreshold(0.2);
    scene.Mapper->SetTransparency(0.9);
    const Picture both = scene.Shot();
    // The ball alone, and the volume's own picture.
    scene.Volume->SetVisibility(0);
    const Picture ballOnly = scene.Shot();
    const FilterPicture volume = Filtered(scene, image);
    ASSERT_FALSE(volume.Rgba.empty());
    const double exposure = scene.Mapper->GetEffectiveExposure();
    int inside = 0, wrong = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const bool onBall = ballOnly.At(i, j, 2) > 200; // the ball's blue
        if (!onBall)
        {
          continue;
        }
        ++inside;
        const float* v = &volume.Rgba[static_cast<std::size_t>(4 * (j * Size + i))];
        for (int k = 0; k < 3; ++k)
        {
          // In front: the ball. Behind: the volume over the ball (premultiplied "over").
          const double expected = front ? ballOnly.At(i, j, k)
                                        : 255.0 *
              std::min(1.0,
                exposure * static_cast<double>(v[k]) +
                  (1.0 - static_cast<double>(v[3])) * ballOnly.At(i, j, k) / 255.0);
          wrong += std::abs(both.At(i, j, k) - expected) > 3.0 ? 1 : 0;
        }
      }
    }
    EXPECT_GT(inside, 200) << "the ball covers pixels";
    EXPECT_EQ(wrong, 0) << (front ? "in front" : "behind") << ": of " << inside << " pixels";
    if (!front)
    {
      // And the volume really is over it: the ball's centre pixel is not the ball's colour.
      EXPECT_NE(both.At(Size / 2, Size / 2, 0), ballOnly.At(Size / 2, Size / 2, 0));
    }
  }
}

TEST(ConfocalVolumeMapper, InteractiveFramesAreSmallerAndFaster)
{
  vtkSmartPointer<vtkImageData> image = Phantom("sphere");
  Scene scene(image);
  scene.Mapper->SetNeighbourhoodSize(1);
  scene.Mapper->SetFilterMethod(vtkConfocalVolumeMapper::EXACT_FILTER); // slow: a clear budget
  // The window's desired update rate gives the volume its render time (VTK's interactor sets
  // 0.0001 frames per second when still).
  scene.Window->SetDesiredUpdateRate(0.0001);
  scene.Shot();
  const int stillRays = scene.Mapper->GetLastImageSize()[0] * scene.Mapper->GetLastImageSize()[1];
  const double stillTime = scene.Mapper->GetLastCastTime();
  EXPECT_FALSE(scene.Mapper->GetLastFrameInteractive());
  EXPECT_EQ(scene.Mapper->GetLastImageSampleDistance(), 1.0);
  // A budget of a tenth of the still frame's cost: about ten times fewer rays.
  scene.Window->SetDesiredUpdateRate(10.0 / stillTime);
  scene.Shot();
  const int movingRays = scene.Mapper->GetLastImageSize()[0] * scene.Mapper->GetLastImageSize()[1];
  EXPECT_TRUE(scene.Mapper->GetLastFrameInteractive());
  EXPECT_GT(scene.Mapper->GetLastImageSampleDistance(), 2.0);
  EXPECT_LE(movingRays * 4, stillRays);
  EXPECT_LT(scene.Mapper->GetLastCastTime(), stillTime);
  // Still again: full resolution.
  scene.Window->SetDesiredUpdateRate(0.0001);
  scene.Shot();
  EXPECT_EQ(scene.Mapper->GetLastImageSize()[0] * scene.Mapper->GetLastImageSize()[1], stillRays);
}

TEST(ConfocalVolumeMapper, BoundsAreTheVoxelCellsItDraws)
{
  // IceT reads back only the part of a rank's picture inside its props' bounds, and the
  // renderer takes the clipping range from them: they must hold the voxels' cells (half a
  // spacing beyond the points), and for a piece only the voxels it owns.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 5, 6);
  image->SetOrigin(1.0, 2.0, 3.0);
  image->SetSpacing(0.5, 1.0, 2.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkConfocalVolumeMapper> mapper;
  mapper->SetInputData(image);
  const double cells[6] = { 0.75, 2.75, 1.5, 6.5, 2.0, 14.0 };
  const double* bounds = mapper->GetBounds();
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_DOUBLE_EQ(bounds[k], cells[k]) << k;
  }
  // The first z slab 0..3 of a whole volume 0..5: it owns 0..2 (slice 3 is the next piece's).
  vtkNew<vtkImageData> piece;
  piece->SetExtent(0, 3, 0, 4, 0, 3);
  piece->SetOrigin(1.0, 2.0, 3.0);
  piece->SetSpacing(0.5, 1.0, 2.0);
  piece->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  mapper->SetInputData(piece);
  const int whole[6] = { 0, 3, 0, 4, 0, 5 };
  mapper->SetWholeExtent(whole);
  const double own[6] = { 0.75, 2.75, 1.5, 6.5, 2.0, 8.0 };
  bounds = mapper->GetBounds();
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_DOUBLE_EQ(bounds[k], own[k]) << k;
  }
}

TEST(ConfocalVolumeMapper, RaysOnVoxelFacesDoNotFollowTheRoundingOfTheProjection)
{
  // An axis-aligned parallel view whose pixel centres fall on voxel faces (1 pixel = 1 voxel of
  // 0.25 um, the focal point on a voxel, an even image; mpi.pvbatch's set-up): each ray runs
  // along a plane of faces, and which voxels it takes must not follow the rounding of the
  // camera's matrices (it differs between 1 and N MPI ranks: their clipping ranges, IceT's
  // explicit projection). Random voxels, so that the neighbour column changes the picture;
  // without the snap to the faces this differs by RMS 14/255, in both voxel traversals.
  vtkNew<vtkImageData> image;
  image->SetDimensions(96, 80, 31);
  image->SetSpacing(0.25, 0.25, 1.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* v = static_cast<unsigned char*>(image->GetScalarPointer());
  unsigned state = 12345u;
  for (vtkIdType k = 0; k < 96 * 80 * 31; ++k)
  {
    state = state * 1664525u + 1013904223u;
    v[k] = static_cast<unsigned char>(state >> 24);
  }
  for (int traversal : { vtkConfocalVolumeMapper::EXACT, vtkConfocalVolumeMapper::BRESENHAM })
  {
    Scene scene(image);
    scene.Mapper->SetMode(vtkConfocalVolumeMapper::MAXIMUM_INTENSITY);
    scene.Mapper->SetTraversal(traversal);
    scene.Mapper->SetExposure(1.0);
    const double focal[3] = { 12.0, 10.0, 15.0 }, eye[3] = { 12.0, 10.0, 75.0 };
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    Aim(camera, eye, focal, true, 30.0, 0.25 * Size / 2);
    camera->SetClippingRange(44.0, 105.0);
    std::vector<Picture> pictures{ scene.Shot() };
    // The same projection rounded otherwise, as IceT's explicit matrix (its product with the
    // camera's) is under MPI: every entry times s, then divided by s.
    vtkNew<vtkMatrix4x4> projection, rounded;
    projection->DeepCopy(camera->GetProjectionTransformMatrix(1.0, -1.0, 1.0));
    for (const double scale : { 3.0, 7.0, 0.1, 11.0, 1.0 / 3.0 })
    {
      for (int r = 0; r < 4; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          rounded->SetElement(r, c, projection->GetElement(r, c) * scale / scale);
        }
      }
      camera->SetExplicitProjectionTransformMatrix(rounded);
      camera->UseExplicitProjectionTransformMatrixOn();
      pictures.push_back(scene.Shot());
    }
    camera->UseExplicitProjectionTransformMatrixOff();
    for (std::size_t k = 1; k < pictures.size(); ++k)
    {
      const Comparison c = Compare(pictures[0], pictures[k]);
      EXPECT_EQ(c.Largest, 0) << "traversal " << traversal << ", rounded projection " << k
                              << ": RMS " << c.Rms << "/255";
    }
    EXPECT_GT(*std::max_element(pictures[0].Rgb.begin(), pictures[0].Rgb.end()), 200);
  }
}

TEST(ConfocalVolumeMapper, BadInputIsReportedOnceAndDrawsNothing)
{
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 4);
  Scene scene(empty); // no scalars
  ErrorCount errors(scene.Mapper);
  const Picture a = scene.Shot();
  scene.Shot();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(*std::max_element(a.Rgb.begin(), a.Rgb.end()), 0);
}

TEST(ConfocalVolumeMapper, AutomaticExposureWhitensThe999thPercentileAndHoldsWhileTurning)
{
  vtkSmartPointer<vtkImageData> image = Cell(1);
  Scene scene(image);
  scene.Mapper->SetTransparency(0.95); // (rays reach values of about 20: far from white)
  const Picture still = scene.Shot();
  const double exposure = scene.Mapper->GetEffectiveExposure();
  EXPECT_GT(exposure, 0.0);
  EXPECT_LT(exposure, 1.0);
  int lit = 0, white = 0, brightest = 0;
  for (int k = 0; k < Size * Size; ++k)
  {
    const int b = std::max({ still.Rgb[3 * k], still.Rgb[3 * k + 1], still.Rgb[3 * k + 2] });
    lit += b > 0 ? 1 : 0;
    white += b == 255 ? 1 : 0;
    brightest = std::max(brightest, b);
  }
  EXPECT_GT(lit, 1000);
  EXPECT_EQ(brightest, 255);
  EXPECT_LE(white, lit / 500 + 2) << "about 0.1 % of the lit pixels saturate";
  // Turning (an interactive frame from another side) keeps the factor.
  scene.Renderer->GetActiveCamera()->Azimuth(60.0);
  scene.Window->SetDesiredUpdateRate(1000.0);
  scene.Shot();
  EXPECT_TRUE(scene.Mapper->GetLastFrameInteractive());
  EXPECT_EQ(scene.Mapper->GetEffectiveExposure(), exposure);
  // A fixed exposure is used as given.
  scene.Mapper->SetExposure(2.5);
  scene.Shot();
  EXPECT_EQ(scene.Mapper->GetEffectiveExposure(), 2.5);
}

namespace
{
/// The filter's picture of `image` with the scene's settings, colours set per channel.
Picture FilteredWithColours(Scene& scene, vtkImageData* image, const double (*colours)[3])
{
  vtkNew<vtkImageData> plain; // (the same voxels without the stack's colours)
  plain->ShallowCopy(image);
  plain->GetFieldData()->RemoveArray(vtkConfocalStackMetadata::ChannelColorsArrayName);
  const int nc = image->GetPointData()->GetScalars()->GetNumberOfComponents();
  vtkConfocalVolumeMapper* m = scene.Mapper;
  for (int c = 0; c < nc; ++c)
  {
    m->SetChannelColor(c, colours[c][0], colours[c][1], colours[c][2]);
  }
  scene.Mapper->SetInputData(plain);
  const Picture shot = scene.Shot();
  m->RemoveAllChannelColors();
  scene.Mapper->SetInputData(image);
  return shot;
}

int Lit(const Picture& p)
{
  int lit = 0;
  for (int v : p.Rgb)
  {
    lit += v > 16 ? 1 : 0;
  }
  return lit;
}
} // namespace

TEST(ConfocalVolumeMapper, ChannelsTakeTheStacksColoursAndThePropertysPerComponent)
{
  vtkSmartPointer<vtkImageData> image = Cell(2);
  double c[3];
  image->GetCenter(c);
  Scene scene(image);
  const double position[3] = { c[0] - 40, c[1] - 50, c[2] + 100 };
  Aim(scene.Renderer->GetActiveCamera(), position, c, false, 35.0, 40.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Mapper->SetThreshold(0.1);
  scene.Mapper->SetTransparency(0.93);
  scene.Mapper->SetExposure(0.3);
  const Picture defaults = scene.Shot();

  // The stack's colours (as the reader writes them from a LUT or an LSM record) replace the
  // defaults, and equal the same colours set by hand on the stack without them.
  const double stackColours[2][3] = { { 1, 0, 1 }, { 0, 1, 1 } };
  vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(image, 2);
  metadata.ChannelColors = { { 1, 0, 1 }, { 0, 1, 1 } };
  metadata.WriteTo(image);
  image->Modified();
  const Picture fromStack = scene.Shot();
  const Picture byHand = FilteredWithColours(scene, image, stackColours);
  const Comparison same = Compare(fromStack, byHand);
  EXPECT_EQ(same.Largest, 0) << "RMS " << same.Rms;
  EXPECT_GT(Compare(fromStack, defaults).Rms, 5.0);
  // Where the filter sees the same colours (its own copy of the core).
  scene.Mapper->SetInputData(image);
  const Comparison filter = Compare(fromStack, Filtered(scene, image).Eight);
  EXPECT_LE(filter.Rms, 1.0) << "largest " << filter.Largest;
  // SetChannelColor wins over the stack's.
  scene.Mapper->SetChannelColor(0, 1, 1, 0);
  EXPECT_GT(Compare(scene.Shot(), fromStack).Rms, 5.0);
  scene.Mapper->RemoveAllChannelColors();

  // The property's colour maps: component 0's alone (as ParaView sets it) leaves the channel
  // colours; one per component (independent components) colours each channel, in the
  // transfer-function model as the filter's per-channel functions over the same values.
  vtkNew<vtkColorTransferFunction> first, second;
  first->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  first->AddRGBPoint(4000.0, 1.0, 0.5, 0.0);
  second->AddRGBPoint(0.0, 0.0, 0.2, 0.0);
  second->AddRGBPoint(4000.0, 0.0, 0.4, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(4000.0, 0.2);
  scene.Mapper->SetValueRange(0.0, 4000.0);
  scene.Mapper->SetExposure(1.0);
  const Picture unmapped = scene.Shot();
  scene.Property->SetColor(0, first);
  EXPECT_EQ(Compare(scene.Shot(), unmapped).Largest, 0);
  scene.Property->SetColor(1, second);
  scene.Property->SetScalarOpacity(0, opacity);
  scene.Property->SetScalarOpacity(1, opacity);
  scene.Mapper->SetOpacityModel(vtkConfocalVolumeMapper::TRANSFER_FUNCTION_MODEL);
  const Picture mapped = scene.Shot();
  EXPECT_GT(Lit(mapped), 300);
  vtkNew<vtkColorTransferFunction> firstV, secondV; // (the filter's are over v = raw / 4000)
  firstV->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  firstV->AddRGBPoint(1.0, 1.0, 0.5, 0.0);
  secondV->AddRGBPoint(0.0, 0.0, 0.2, 0.0);
  secondV->AddRGBPoint(1.0, 0.0, 0.4, 1.0);
  vtkNew<vtkPiecewiseFunction> opacityV;
  opacityV->AddPoint(0.0, 0.0);
  opacityV->AddPoint(1.0, 0.2);
  vtkNew<vtkConfocalRayCastFilter> f;
  f->SetInputData(image);
  f->SetCamera(scene.Renderer->GetActiveCamera());
  f->SetOutputSize(Size, Size);
  f->SetMode(vtkConfocalRayCastFilter::BACK_TO_FRONT);
  f->SetValueRange(0.0, 4000.0);
  f->SetOpacityModelToTransferFunction();
  f->SetColorTransferFunction(0, firstV);
  f->SetColorTransferFunction(1, secondV);
  f->SetOpacityTransferFunction(0, opacityV);
  f->SetOpacityTransferFunction(1, opacityV);
  f->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("RGBA"));
  ASSERT_NE(rgba, nullptr);
  Picture expected;
  for (vtkIdType k = 0; k < rgba->GetNumberOfTuples(); ++k)
  {
    for (int q = 0; q < 3; ++q)
    {
      const float x = std::min(std::max(rgba->GetComponent(k, q), 0.0), 1.0);
      expected.Rgb.push_back(static_cast<int>(x * 255.0f + 0.5f));
    }
  }
  const Comparison d = Compare(mapped, expected);
  EXPECT_LE(d.Rms, 1.0) << "largest " << d.Largest;
  EXPECT_LE(d.Largest, 8);
  EXPECT_GT(Compare(mapped, unmapped).Rms, 5.0);
}

TEST(ConfocalVolumeMapper, TheArrayChosenByNameIsTheOneDrawn)
{
  vtkSmartPointer<vtkImageData> image = Cell(1);
  vtkSmartPointer<vtkImageData> other = Cell(2); // (its scalars differ: two channels)
  vtkNew<vtkUnsignedShortArray> second;
  second->DeepCopy(other->GetPointData()->GetScalars());
  second->SetName("Second");
  image->GetPointData()->AddArray(second);
  Scene scene(image);
  scene.Mapper->SetExposure(0.3);
  const Picture scalars = scene.Shot();
  scene.Mapper->SetScalarModeToUsePointFieldData();
  scene.Mapper->SelectScalarArray("Second");
  const Picture chosen = scene.Shot();
  Scene reference(other);
  reference.Mapper->SetExposure(0.3);
  const Comparison d = Compare(chosen, reference.Shot());
  EXPECT_EQ(d.Largest, 0) << "RMS " << d.Rms;
  EXPECT_GT(Compare(chosen, scalars).Rms, 5.0);
  // Cell data is refused, once, and draws nothing.
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(8, 8, 8);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetName("OnCells");
  values->SetNumberOfTuples(7 * 7 * 7);
  values->Fill(1000);
  cells->GetCellData()->SetScalars(values);
  Scene refused(cells);
  refused.Mapper->SetScalarModeToUseCellData();
  ErrorCount errors(refused.Mapper);
  const Picture none = refused.Shot();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(*std::max_element(none.Rgb.begin(), none.Rgb.end()), 0);
}

TEST(ConfocalVolumeMapper, BlendModesMapToTheProjections)
{
  vtkNew<vtkConfocalVolumeMapper> m;
  const struct
  {
    int Blend;
    int Mode;
  } pairs[] = {
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkConfocalVolumeMapper::MAXIMUM_INTENSITY },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkConfocalVolumeMapper::AVERAGE_INTENSITY },
    { vtkVolumeMapper::ADDITIVE_BLEND, vtkConfocalVolumeMapper::SUM_INTENSITY },
    { vtkVolumeMapper::COMPOSITE_BLEND, vtkConfocalVolumeMapper::BACK_TO_FRONT },
  };
  for (const auto& p : pairs)
  {
    m->SetBlendMode(p.Blend);
    EXPECT_EQ(m->GetMode(), p.Mode) << p.Blend;
  }
  m->SetMode(vtkConfocalVolumeMapper::FRONT_TO_BACK);
  m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  EXPECT_EQ(m->GetMode(), vtkConfocalVolumeMapper::FRONT_TO_BACK) << "COMPOSITE keeps FtB";
  ErrorCount errors(m);
  m->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(m->GetMode(), vtkConfocalVolumeMapper::FRONT_TO_BACK);
}

TEST(ConfocalVolumeMapper, UnitDistanceScalesOpacityAsItsClosedForm)
{
  // A uniform slab, 24 voxels thick along the view (parallel, axis-aligned): its picture in the
  // transfer-function model is v (1 - (1 - alpha)^(L / u)) for opacity alpha per unit distance u
  // and thickness L (the cells: 24 spacings), whatever the samples (the sum telescopes).
  vtkNew<vtkImageData> slab;
  slab->SetDimensions(20, 20, 24);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetName("Intensity");
  values->SetNumberOfTuples(20 * 20 * 24);
  values->Fill(3000);
  slab->GetPointData()->SetScalars(values);
  Scene scene(slab);
  double c[3];
  slab->GetCenter(c);
  const double position[3] = { c[0], c[1], c[2] + 200.0 };
  Aim(scene.Renderer->GetActiveCamera(), position, c, true, 30.0, 15.0);
  scene.Renderer->ResetCameraClippingRange();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.05);
  opacity->AddPoint(3000.0, 0.05);
  scene.Property->SetScalarOpacity(opacity);
  scene.Mapper->SetOpacityModel(vtkConfocalVolumeMapper::TRANSFER_FUNCTION_MODEL);
  scene.Mapper->SetValueRange(0.0, 3000.0); // (v = 1)
  scene.Mapper->SetExposure(1.0);
  for (const int traversal : { vtkConfocalVolumeMapper::BRESENHAM, vtkConfocalVolumeMapper::EXACT,
         vtkConfocalVolumeMapper::TRILINEAR })
  {
    for (const double unit : { 1.0, 4.0 })
    {
      scene.Mapper->SetTraversal(traversal);
      scene.Property->SetScalarOpacityUnitDistance(unit);
      const Picture p = scene.Shot();
      const double expected = 255.0 * (1.0 - std::pow(0.95, 24.0 / unit));
      const int centre = p.At(Size / 2, Size / 2, 0);
      EXPECT_NEAR(centre, expected, 1.0) << "traversal " << traversal << ", unit " << unit;
    }
  }
}

TEST(ConfocalVolumeMapper, AnAbortedFrameDrawsNothingAndTheNextOneIsWhole)
{
  vtkSmartPointer<vtkImageData> image = Cell(1);
  Scene scene(image);
  const Picture whole = scene.Shot();
  const double exposure = scene.Mapper->GetEffectiveExposure();
  ASSERT_GT(Lit(whole), 300);
  scene.Renderer->GetActiveCamera()->Azimuth(40.0);
  // The window asks its observers whether to stop (the interactor's abort check does this
  // when events wait); this one says yes at the first band of rows.
  int asked = 0;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(&asked);
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      ++*static_cast<int*>(data);
      static_cast<vtkRenderWindow*>(caller)->SetAbortRender(1);
    });
  const unsigned long tag = scene.Window->AddObserver(vtkCommand::AbortCheckEvent, abort);
  // (The window asks at most every 0.2 s.)
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  scene.Window->Render();
  scene.Window->RemoveObserver(tag);
  EXPECT_GE(asked, 1);
  // No automatic exposure was taken from the abandoned frame.
  EXPECT_EQ(scene.Mapper->GetEffectiveExposure(), exposure);
  const Picture turned = scene.Shot();
  EXPECT_GT(Lit(turned), 300);
  EXPECT_NE(scene.Mapper->GetEffectiveExposure(), exposure);
}

TEST(ConfocalVolumeMapper, CachesAreKeptAcrossFramesUntilTheyChange)
{
  vtkSmartPointer<vtkImageData> image = Cell(1);
  double c[3];
  image->GetCenter(c);
  Scene scene(image);
  const double position[3] = { c[0] + 60, c[1] + 40, c[2] + 120 };
  Aim(scene.Renderer->GetActiveCamera(), position, c, true, 30.0, 40.0);
  scene.Renderer->ResetCameraClippingRange();
  vtkConfocalVolumeMapper* m = scene.Mapper;
  m->SetNeighbourhoodSize(2); // (fast, parallel: one filtered volume per view direction)
  const Picture first = scene.Shot();
  EXPECT_EQ(m->GetNumberOfBlockGridBuilds(), 1);
  EXPECT_EQ(m->GetNumberOfFilteredVolumeStarts(), 1);
  // The same view again: both kept, the same picture.
  EXPECT_EQ(Compare(scene.Shot(), first).Largest, 0);
  EXPECT_EQ(m->GetNumberOfBlockGridBuilds(), 1);
  EXPECT_EQ(m->GetNumberOfFilteredVolumeStarts(), 1);
  // Turning, interactive: the preview reads the volume filtered for the last still direction.
  scene.Renderer->GetActiveCamera()->Azimuth(20.0);
  scene.Window->SetDesiredUpdateRate(1000.0);
  scene.Shot();
  ASSERT_TRUE(m->GetLastFrameInteractive());
  EXPECT_EQ(m->GetNumberOfBlockGridBuilds(), 1);
  EXPECT_EQ(m->GetNumberOfFilteredVolumeStarts(), 1);
  // Still at the new direction: filtered for it; the grid is the voxels' and stays.
  scene.Window->SetDesiredUpdateRate(0.0001);
  scene.Shot();
  EXPECT_FALSE(m->GetLastFrameInteractive());
  EXPECT_EQ(m->GetNumberOfBlockGridBuilds(), 1);
  EXPECT_EQ(m->GetNumberOfFilteredVolumeStarts(), 2);
  // New voxels: both again.
  image->GetPointData()->GetScalars()->Modified();
  scene.Shot();
  EXPECT_EQ(m->GetNumberOfBlockGridBuilds(), 2);
  EXPECT_EQ(m->GetNumberOfFilteredVolumeStarts(), 3);
}

// A volume rendered in pieces (the MPI ranks' boxes of voxels, with ghost voxels around them)
// and composed (confocalPieceCompositing.h) against the volume rendered whole: every mode, the
// three traversals, parallel and central cameras and one inside the volume, z slabs and blocks (and
// z slabs merged in steps, as a tree of ranks composes them),
// the Hanning filter (exact and fast, parallel and central) and shading, whose neighbourhoods
// reach across the cuts.
#include "confocalPieceCompositing.h"
#include "vtkConfocalRayCastEngine.h"

#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace cr = confocal::rendering;

namespace
{
constexpr int W = 40, H = 36;

/// Two smooth channels in 48 x 40 x 30 points, spacing 0.5 x 0.5 x 1.2.
vtkSmartPointer<vtkImageData> Cell()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, 47, 0, 39, 0, 29);
  image->SetSpacing(0.5, 0.5, 1.2);
  image->SetOrigin(3.0, -2.0, 1.0);
  vtkNew<vtkUnsignedShortArray> s;
  s->SetName("Intensity");
  s->SetNumberOfComponents(2);
  s->SetNumberOfTuples(48 * 40 * 30);
  unsigned short* p = s->GetPointer(0);
  for (int k = 0; k < 30; ++k)
  {
    for (int j = 0; j < 40; ++j)
    {
      for (int i = 0; i < 48; ++i)
      {
        const double x = i * 0.5, y = j * 0.5, z = k * 1.2;
        const double r2 =
          (x - 12) * (x - 12) / 64 + (y - 10) * (y - 10) / 49 + (z - 17) * (z - 17) / 144;
        *p++ = static_cast<unsigned short>(3000 * std::exp(-3 * r2) +
          500 * std::exp(-40 * (std::sqrt(r2) - 1) * (std::sqrt(r2) - 1)));
        *p++ = static_cast<unsigned short>(
          2000 * std::exp(-((x - 8) * (x - 8) + (y - 13) * (y - 13) + (z - 20) * (z - 20)) / 9));
      }
    }
  }
  image->GetPointData()->SetScalars(s);
  return image;
}

struct Result
{
  std::vector<float> Intensity, Rgba, Depth, Transmittance, ChannelRgb;
  int FilteredBricks = 0;
  double FastErrorBound = 0.0;

  /// A W x H target of the buffers allocated (the others null).
  cr::RenderTarget Target()
  {
    auto buffer = [](std::vector<float>& v) { return v.empty() ? nullptr : v.data(); };
    cr::RenderTarget target;
    target.Width = W;
    target.Height = H;
    target.Intensity = buffer(this->Intensity);
    target.Rgba = buffer(this->Rgba);
    target.Depth = buffer(this->Depth);
    target.Transmittance = buffer(this->Transmittance);
    target.ChannelRgb = buffer(this->ChannelRgb);
    return target;
  }
};

/// Renders `volume` (a piece if `own` is given) into a W x H image.
Result Render(vtkImageData* image, const cr::RayCamera& camera, const cr::RenderSettings& settings,
  const cr::ValueScale* scales, const int* own = nullptr, const int* whole = nullptr)
{
  vtkConfocalRayCastEngine engine;
  vtkConfocalRayCastEngine::Volume volume;
  EXPECT_EQ(
    vtkConfocalRayCastEngine::DescribeVolume(image, image->GetPointData()->GetScalars(), volume),
    "");
  if (own)
  {
    EXPECT_EQ(vtkConfocalRayCastEngine::SetPiece(volume, own, whole), "");
  }
  const int nc = volume.Channels;
  Result r;
  r.Intensity.assign(static_cast<std::size_t>(W) * H * nc, -1.0f);
  r.Rgba.assign(static_cast<std::size_t>(W) * H * 4, -1.0f);
  r.Depth.assign(static_cast<std::size_t>(W) * H, -2.0f);
  r.Transmittance.assign(static_cast<std::size_t>(W) * H * nc, -1.0f);
  r.ChannelRgb.assign(static_cast<std::size_t>(W) * H * nc * 3, -1.0f);
  EXPECT_TRUE(engine.Render(volume, camera, settings, scales, 0.0175, r.Target(), {}));
  r.FilteredBricks = engine.GetNumberOfFilteredBricks();
  r.FastErrorBound = engine.GetFastErrorBound();
  return r;
}

/// The channels' value scales: each channel's data range.
void DataScales(vtkImageData* image, cr::ValueScale scales[])
{
  for (int k = 0; k < image->GetPointData()->GetScalars()->GetNumberOfComponents(); ++k)
  {
    double range[2];
    image->GetPointData()->GetScalars()->GetFiniteRange(range, k);
    vtkConfocalRayCastEngine::AutomaticRange(range);
    scales[k] = cr::ValueScale::FromRange(range[0], range[1]);
  }
}

/// Renders the piece of `image` whose own voxels are `own` (extent), with the ghost voxels the
/// settings need around it, as an MPI rank holds it.
Result RenderPiece(vtkImageData* image, const int own[6], const cr::RayCamera& camera,
  const cr::RenderSettings& settings, const cr::ValueScale* scales)
{
  int whole[6], extent[6];
  image->GetExtent(whole);
  const int ghost = vtkConfocalRayCastEngine::GhostLevels(settings);
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(whole[2 * a], own[2 * a] - ghost);
    extent[2 * a + 1] = std::min(whole[2 * a + 1], own[2 * a + 1] + ghost);
  }
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(extent);
  voi->Update();
  return Render(voi->GetOutput(), camera, settings, scales, own, whole);
}

/// `image` rendered piece by piece, one piece per box of own voxels of `cut` (extents), and
/// composed: what N MPI ranks and rank 0 do. `merged`: the first two pieces merged into one
/// first (MergePieces), as a tree of ranks composes neighbouring z slabs.
Result RenderInPieces(vtkImageData* image, const cr::VolumeGeometry& geometry,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  const std::vector<std::array<int, 6>>& cut, bool merged = false)
{
  const cr::RenderSettings piecewise = cr::PieceSettings(s); // (no I0, AIP as SIP)
  std::vector<Result> results;
  std::vector<cr::PieceImage> pieces;
  for (const auto& own : cut)
  {
    results.push_back(RenderPiece(image, own.data(), camera, piecewise, scales));
  }
  for (std::size_t p = 0; p < results.size(); ++p)
  {
    cr::PieceImage piece;
    piece.Intensity = results[p].Intensity.data();
    piece.Transmittance = results[p].Transmittance.data();
    piece.ChannelRgb = results[p].ChannelRgb.data();
    piece.Depth = results[p].Depth.data();
    for (int a = 0; a < 3; ++a)
    {
      piece.Box[2 * a] = cut[p][2 * a] - 0.5;
      piece.Box[2 * a + 1] = cut[p][2 * a + 1] + 0.5;
    }
    pieces.push_back(piece);
  }
  const std::size_t pixels = static_cast<std::size_t>(W) * H;
  if (merged)
  {
    // In place, into the first piece's buffers, as the ranks do.
    double box[6];
    cr::MergePieces(geometry, camera, piecewise, pieces[0], pieces[1], results[0].Target(), box);
    std::copy(box, box + 6, pieces[0].Box);
    pieces.erase(pieces.begin() + 1);
  }
  Result composed;
  composed.Intensity.assign(pixels * s.Channels, -1.0f);
  composed.Rgba.assign(pixels * 4, -1.0f);
  composed.Depth.assign(pixels, -2.0f);
  cr::ComposePieces(geometry, camera, s, pieces, composed.Target());
  return composed;
}

struct Case
{
  std::string Name;
  cr::ProjectionMode Mode;
  cr::TraversalMethod Traversal;
  bool Parallel;
  double Eye[3];
  bool Shade;
  int Hanning;
  bool Fast;
  float Background;
};

/// The largest difference relative to the largest value of the whole rendering (or to `scale`
/// if that is larger: depths are all 0 with the eye inside).
double Relative(const std::vector<float>& a, const std::vector<float>& b, double scale = 1e-30)
{
  double largest = scale, d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    largest = std::max(largest, static_cast<double>(std::abs(a[k])));
    d = std::max(d, static_cast<double>(std::abs(a[k] - b[k])));
  }
  return d / largest;
}
} // namespace

TEST(RayCastPieces, ComposedPiecesAreTheWholeRendering)
{
  vtkSmartPointer<vtkImageData> image = Cell();
  cr::VolumeGeometry geometry;
  ASSERT_EQ(vtkConfocalRayCastEngine::ImageGeometry(image, geometry), "");
  double c[3];
  image->GetCenter(c);
  cr::ValueScale scales[cr::MaxChannels];
  DataScales(image, scales);
  using M = cr::ProjectionMode;
  using T = cr::TraversalMethod;
  const Case cases[] = {
    { "BtF Bresenham parallel", M::BackToFront, T::Bresenham, true, { 40, 30, 90 }, false, 0, false,
      0.2f },
    { "FtB exact central", M::FrontToBack, T::Exact, false, { -20, 35, 70 }, true, 0, false, 0.3f },
    { "BtF trilinear central shaded", M::BackToFront, T::Trilinear, false, { 30, -25, 60 }, true, 0,
      false, 0.0f },
    { "FtB Bresenham inside", M::FrontToBack, T::Bresenham, false, { 14, 8, 19 }, true, 0, false,
      0.1f },
    { "MIP trilinear central", M::MaximumIntensity, T::Trilinear, false, { 50, 20, -40 }, false, 0,
      false, 0.0f },
    { "MIP exact inside", M::MaximumIntensity, T::Exact, false, { 13, 9, 17 }, false, 0, false,
      0.0f },
    { "SIP exact parallel", M::SumIntensity, T::Exact, true, { 35, 40, 80 }, false, 0, false,
      0.0f },
    { "AIP trilinear central", M::AverageIntensity, T::Trilinear, false, { -30, 10, 50 }, false, 0,
      false, 0.0f },
    { "FIP Bresenham central", M::FirstIntensity, T::Bresenham, false, { 45, 35, 75 }, false, 0,
      false, 0.0f },
    { "BtF Hanning n=2 exact central", M::BackToFront, T::Bresenham, false, { 30, 30, 70 }, true, 2,
      false, 0.2f },
    { "BtF Hanning n=2 fast parallel", M::BackToFront, T::Bresenham, true, { 30, 30, 70 }, true, 2,
      true, 0.2f },
    { "FtB Hanning n=1 fast trilinear parallel", M::FrontToBack, T::Trilinear, true,
      { -25, 20, 65 }, false, 1, true, 0.0f },
    // Central projection, fast: every voxel must take the kernel of the whole volume's brick
    // whatever piece holds it (the cuts are not multiples of 8). Near: boxes down to voxels;
    // far: groups of bricks and sub-bricks.
    { "BtF Hanning n=2 fast central", M::BackToFront, T::Bresenham, false, { 30, 30, 70 }, true, 2,
      true, 0.2f },
    { "FtB Hanning n=2 fast trilinear central far", M::FrontToBack, T::Trilinear, false,
      { 160, 130, 420 }, true, 2, true, 0.0f },
  };
  // Cuts: three z slabs; blocks split along x and z.
  const std::vector<std::vector<std::array<int, 6>>> cuts = {
    { { 0, 47, 0, 39, 0, 9 }, { 0, 47, 0, 39, 10, 19 }, { 0, 47, 0, 39, 20, 29 } },
    { { 0, 23, 0, 39, 0, 14 }, { 24, 47, 0, 39, 0, 14 }, { 0, 47, 0, 39, 15, 29 } },
  };
  for (const Case& k : cases)
  {
    cr::ViewParameters view;
    view.Position = confocal::Vec3(k.Eye);
    view.FocalPoint = confocal::Vec3(c);
    view.ParallelProjection = k.Parallel;
    view.ParallelScale = 14.0;
    view.ViewAngle = k.Name.find("inside") != std::string::npos ? 80.0
      : k.Name.find("far") != std::string::npos                 ? 4.0
                                                                : 35.0;
    ASSERT_EQ(cr::RayCamera::Validate(view, W, H), "") << k.Name;
    const cr::RayCamera camera(view, W, H);
    cr::RenderSettings s;
    s.Mode = k.Mode;
    s.Traversal = k.Traversal;
    s.SampleDistance = 0.35;
    s.Threshold = 0.12f;
    s.Transparency = 0.9f;
    s.BackgroundIntensity = k.Background;
    s.Shade = k.Shade;
    cr::PhongLight light;
    light.Vector = -camera.GetForward();
    s.Lights.push_back(light);
    s.Channels = 2;
    s.ChannelColors[0] = cr::Rgb{ 1.0f, 0.0f, 0.0f };
    s.ChannelColors[1] = cr::Rgb{ 0.0f, 1.0f, 0.0f };
    s.Hanning.N = k.Hanning;
    s.Hanning.Radius = 1.5 * geometry.VoxelUnit;
    s.Hanning.Fast = k.Fast;
    const Result reference = Render(image, camera, s, scales);
    // The z slabs also as a tree of ranks composes them: the first two merged, then the third.
    for (std::size_t cut = 0; cut <= cuts.size(); ++cut)
    {
      const bool tree = cut == cuts.size();
      const Result composed =
        RenderInPieces(image, geometry, camera, s, scales, cuts[tree ? 0 : cut], tree);
      const std::string what = k.Name +
        (tree          ? ", z slabs merged"
            : cut == 0 ? ", z slabs"
                       : ", blocks");
      // Float sums in another order, and Bresenham samples whose lengths depend on the piece
      // (the transparency model is independent of them).
      const double tolerance =
        s.Mode == M::SumIntensity || s.Mode == M::AverageIntensity ? 2e-3 : 1e-4;
      EXPECT_LE(Relative(reference.Intensity, composed.Intensity), tolerance) << what;
      EXPECT_LE(Relative(reference.Rgba, composed.Rgba), tolerance) << what;
      if (s.Mode != M::MaximumIntensity)
      {
        EXPECT_LE(Relative(reference.Depth, composed.Depth, 1.0), 1e-6) << what;
      }
      int lit = 0;
      for (float v : reference.Intensity)
      {
        lit += v > 0.05f ? 1 : 0;
      }
      EXPECT_GT(lit, 200) << what << ": a picture to compare";
    }
  }
}

// The fast path with the eye inside the volume: bricks with a voxel within two voxel diagonals
// of the eye are evaluated exactly, the others filtered in boxes down to single voxels. AIP's
// values, means of filtered values, are within the fast path's bound of the exact path's (a
// vacuous 1 next to the eye) and near what was measured.
TEST(RayCastPieces, FastPathWithTheEyeInside)
{
  vtkSmartPointer<vtkImageData> image = Cell();
  double c[3];
  image->GetCenter(c);
  cr::ValueScale scales[cr::MaxChannels];
  DataScales(image, scales);
  cr::ViewParameters view;
  view.Position = confocal::Vec3(14.2, 8.1, 19.3);
  view.FocalPoint = confocal::Vec3(c);
  view.ViewAngle = 80.0;
  const cr::RayCamera camera(view, W, H);
  cr::RenderSettings s;
  s.Mode = cr::ProjectionMode::AverageIntensity;
  s.Traversal = cr::TraversalMethod::Bresenham;
  s.Channels = 2;
  s.Hanning.N = 2;
  s.Hanning.Radius = 1.5;
  s.Hanning.Fast = false;
  const Result exact = Render(image, camera, s, scales);
  s.Hanning.Fast = true;
  const Result fast = Render(image, camera, s, scales);
  EXPECT_GT(fast.FilteredBricks, 0);
  EXPECT_GT(fast.FastErrorBound, 0.0);
  double largest = 0.0, difference = 0.0, reference = 0.0;
  for (std::size_t k = 0; k < exact.Intensity.size(); ++k)
  {
    const double d =
      static_cast<double>(fast.Intensity[k]) - static_cast<double>(exact.Intensity[k]);
    largest = std::max(largest, std::abs(d));
    difference += d * d;
    const double e = static_cast<double>(exact.Intensity[k]);
    reference += e * e;
  }
  EXPECT_GT(largest, 0.0) << "filtered bricks, yet the exact image";
  EXPECT_LE(largest, fast.FastErrorBound + 1e-5);
  EXPECT_LE(std::sqrt(difference / reference), 3e-4); // (measured 6.0e-5)
  // A piece that holds the eye (the middle z slab) renders too: its exact bricks and boxes on
  // the whole volume's grid of bricks.
  const int own[6] = { 0, 47, 0, 39, 10, 19 };
  const Result piece = RenderPiece(image, own, camera, s, scales);
  EXPECT_GT(piece.FilteredBricks, 0);
}

// An axis-aligned parallel view whose pixel centres fall on voxel faces, the volume's boundary
// faces among them (1 pixel = 2 voxels), up to an offset of 1e-12, as the rounding of a camera's
// matrices leaves them (IceT's projection under MPI did, by more): the composition must see the
// rays the caster sees, or the boundary rows lose the light from behind (I0) and their voxels.
TEST(RayCastPieces, ComposedRaysOnVoxelFaces)
{
  vtkSmartPointer<vtkImageData> image = Cell();
  image->SetOrigin(3.1, -1.9, 1.0); // (x faces at 2.85 + 0.5 k, y faces at -2.15 + 0.5 k)
  const double rounding = 1e-12;
  cr::VolumeGeometry geometry;
  ASSERT_EQ(vtkConfocalRayCastEngine::ImageGeometry(image, geometry), "");
  cr::ValueScale scales[cr::MaxChannels];
  DataScales(image, scales);
  cr::ViewParameters view;
  // Pixel centres at x = 14.35 + (i - 19.5), y = 8.35 + (j - 17.5): the boundary faces
  // x = 2.85 (i = 8), x = 26.85 (i = 32), y = -2.15 (j = 7), y = 17.85 (j = 27).
  view.Position = confocal::Vec3(14.35 - rounding, 8.35 - rounding, 90.0);
  view.FocalPoint = confocal::Vec3(14.35 - rounding, 8.35 - rounding, 18.0);
  view.ViewUp = confocal::Vec3(0.0, 1.0, 0.0);
  view.ParallelProjection = true;
  view.ParallelScale = 0.5 * H;
  ASSERT_EQ(cr::RayCamera::Validate(view, W, H), "");
  const cr::RayCamera camera(view, W, H);
  const std::vector<std::array<int, 6>> slabs = { { 0, 47, 0, 39, 0, 9 }, { 0, 47, 0, 39, 10, 19 },
    { 0, 47, 0, 39, 20, 29 } };
  for (const cr::TraversalMethod traversal :
    { cr::TraversalMethod::Bresenham, cr::TraversalMethod::Exact })
  {
    cr::RenderSettings s;
    s.Mode = cr::ProjectionMode::BackToFront;
    s.Traversal = traversal;
    s.Threshold = 0.12f;
    s.Transparency = 0.9f;
    s.BackgroundIntensity = 0.2f;
    s.BackgroundEverywhere = false; // (as the volume mapper draws: I0 through the volume only)
    s.Channels = 2;
    s.ChannelColors[0] = cr::Rgb{ 1.0f, 0.0f, 0.0f };
    s.ChannelColors[1] = cr::Rgb{ 0.0f, 1.0f, 0.0f };
    const Result reference = Render(image, camera, s, scales);
    const Result composed = RenderInPieces(image, geometry, camera, s, scales, slabs);
    // The boundary rows and columns are in the picture, lit by I0 (0.2 of each channel); the
    // pixels beyond them are not.
    const std::size_t corner = (static_cast<std::size_t>(7) * W + 8) * 2;
    EXPECT_NEAR(reference.Intensity[corner], 0.2f, 1e-6);
    EXPECT_EQ(reference.Intensity[corner - 2], 0.0f);
    EXPECT_LE(Relative(reference.Intensity, composed.Intensity), 1e-4)
      << static_cast<int>(traversal);
    EXPECT_LE(Relative(reference.Rgba, composed.Rgba), 1e-4) << static_cast<int>(traversal);
  }
}

#include "confocalPhantomModel.h"

#include "confocalRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace confocal
{

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double WeightQuantum = 1.0 / 16777216.0; // 2^-24
constexpr int MaxIndexBits = 21;                   // voxel index packing of the noise streams

double RoundWeight(double w)
{
  return std::round(w / WeightQuantum) * WeightQuantum;
}

Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}

Vec3 Scale(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}

Vec3 Apply(const Mat3& r, const Vec3& v)
{
  return { r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
    r[6] * v[0] + r[7] * v[1] + r[8] * v[2] };
}

Vec3 Column(const Mat3& r, int j)
{
  return { r[static_cast<size_t>(j)], r[static_cast<size_t>(3 + j)],
    r[static_cast<size_t>(6 + j)] };
}

Vec3 Normalized(const Vec3& v)
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return n > 0 ? Scale(v, 1.0 / n) : Vec3{ 1, 0, 0 };
}

double Distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// A fixed set of points uniform in the unit ball: overlap estimates and containment checks
// (the same for every seed, so that they cost no random draws).
const std::vector<Vec3>& UnitBallPoints()
{
  static const std::vector<Vec3> points = []()
  {
    std::vector<Vec3> result;
    CounterRandom random(0x0BA11B0DULL);
    while (result.size() < 512)
    {
      const Vec3 p = { 2 * random.Uniform() - 1, 2 * random.Uniform() - 1,
        2 * random.Uniform() - 1 };
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 1)
      {
        result.push_back(p);
      }
    }
    return result;
  }();
  return points;
}

// A fixed set of points on the unit sphere (Fibonacci lattice).
const std::vector<Vec3>& UnitSpherePoints()
{
  static const std::vector<Vec3> points = []()
  {
    std::vector<Vec3> result;
    const int n = 96;
    for (int i = 0; i < n; ++i)
    {
      const double z = 1.0 - (2.0 * i + 1.0) / n;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = i * Pi * (3.0 - std::sqrt(5.0));
      result.push_back({ r * std::cos(phi), r * std::sin(phi), z });
    }
    return result;
  }();
  return points;
}

Vec3 MapToShape(const Shape& shape, const Vec3& unit)
{
  const Vec3& h = shape.GetHalfSize();
  return Add(shape.GetCenter(),
    Apply(shape.GetRotation(), { unit[0] * h[0], unit[1] * h[1], unit[2] * h[2] }));
}

double EllipsoidVolume(const Shape& e)
{
  const Vec3& h = e.GetHalfSize();
  return h[0] * h[1] * h[2];
}

// Fraction of the smaller ellipsoid's volume inside the other (512 sample points).
double OverlapFraction(const Shape& a, const Shape& b)
{
  const Shape& small = EllipsoidVolume(a) <= EllipsoidVolume(b) ? a : b;
  const Shape& large = &small == &a ? b : a;
  const std::vector<Vec3>& points = UnitBallPoints();
  int inside = 0;
  for (const Vec3& u : points)
  {
    inside += large.Contains(MapToShape(small, u)) ? 1 : 0;
  }
  return static_cast<double>(inside) / static_cast<double>(points.size());
}

// Levels of the structures per number of channels (docs/phantom.md). Index: kind.
struct Levels
{
  std::array<double, 3> Cytoplasm, Membrane, Nucleus, Micronucleus, Vacuole, Filament;
};

Levels LevelsFor(int channels)
{
  Levels l{};
  switch (channels)
  {
    case 1:
      l.Cytoplasm = { 0.12, 0, 0 };
      l.Membrane = { 0.55, 0, 0 };
      l.Nucleus = { 1.0, 0, 0 };
      l.Micronucleus = { 0.95, 0, 0 };
      l.Vacuole = { 0.03, 0, 0 };
      l.Filament = { 0.45, 0, 0 };
      break;
    case 2:
      l.Cytoplasm = { 0, 0.15, 0 };
      l.Membrane = { 0, 1.0, 0 };
      l.Nucleus = { 1.0, 0, 0 };
      l.Micronucleus = { 0.9, 0, 0 };
      l.Vacuole = { 0, 0.03, 0 };
      l.Filament = { 0, 0.7, 0 };
      break;
    default:
      l.Cytoplasm = { 0, 0.15, 0.04 };
      l.Membrane = { 0, 1.0, 0.04 };
      l.Nucleus = { 1.0, 0, 0 };
      l.Micronucleus = { 0.9, 0, 0 };
      l.Vacuole = { 0, 0.03, 0.8 };
      l.Filament = { 0, 0.7, 0 };
      break;
  }
  return l;
}

std::array<double, 3> Difference(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

std::vector<float> GaussianKernel(double sigmaVoxels, int& radius)
{
  if (!(sigmaVoxels > 0))
  {
    radius = 0;
    return { 1.0f };
  }
  radius = static_cast<int>(std::ceil(4.0 * sigmaVoxels));
  std::vector<double> w(static_cast<size_t>(2 * radius + 1));
  double sum = 0;
  for (int t = -radius; t <= radius; ++t)
  {
    w[static_cast<size_t>(t + radius)] = std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    sum += w[static_cast<size_t>(t + radius)];
  }
  std::vector<float> kernel;
  for (double v : w)
  {
    kernel.push_back(static_cast<float>(v / sum));
  }
  return kernel;
}

template <typename T>
T Quantize(double value);

template <>
float Quantize<float>(double value)
{
  return static_cast<float>(value);
}

template <>
unsigned char Quantize<unsigned char>(double value)
{
  return static_cast<unsigned char>(std::clamp(std::floor(value + 0.5), 0.0, 255.0));
}

template <>
unsigned short Quantize<unsigned short>(double value)
{
  return static_cast<unsigned short>(std::clamp(std::floor(value + 0.5), 0.0, 65535.0));
}

} // namespace

//------------------------------------------------------------------------------------------------
// Presets

const std::vector<std::string>& PhantomPresetNames()
{
  static const std::vector<std::string> names = { "paramecium-18", "tobacco-100", "paramecium-56",
    "euplotes-2x27", "sphere", "cube" };
  return names;
}

bool ApplyPhantomPreset(const std::string& name, PhantomParameters& parameters)
{
  PhantomParameters p; // every preset starts from the defaults
  if (name == "paramecium-18")
  {
    // Fig. 1: 18 cuts of 490 x 490, 8-bit grey; two Paramecium cells, overlapping anterior.
    p.Dimensions = { 490, 490, 18 };
    p.Spacing = { 0.4, 0.4, 2.5 };
    p.NumberOfChannels = 1;
    p.SampleType = PhantomParameters::UInt8;
    p.Scene = PhantomParameters::Cells;
    p.NumberOfCells = 2;
    p.Arrangement = PhantomParameters::Pair;
    p.CellSemiAxesMinimum = { 58, 16, 11 };
    p.CellSemiAxesMaximum = { 66, 19, 12.5 };
    p.MaximumTilt = 4;
    p.MembraneThickness = 1.2;
    p.VacuolesPerCell = 14;
    p.FilamentsPerCell = 12;
    p.FilamentRadius = 0.5;
    p.PsfSigmaXY = 0.5;
    p.PsfSigmaZ = 1.5;
    p.Subsamples = { 2, 2, 5 };
    p.Background = 12;
    p.Signal = 200;
    p.SNR = 8;
    p.ReadNoise = 2.5;
  }
  else if (name == "tobacco-100")
  {
    // Fig. 2: 100 cuts of 800 x 800, RGB; tobacco cells, very noisy.
    p.Dimensions = { 800, 800, 100 };
    p.Spacing = { 0.2, 0.2, 0.8 };
    p.NumberOfChannels = 3;
    p.SampleType = PhantomParameters::UInt8;
    p.Scene = PhantomParameters::Cells;
    p.NumberOfCells = 5;
    p.Arrangement = PhantomParameters::Random;
    p.CellSemiAxesMinimum = { 30, 14, 12 };
    p.CellSemiAxesMaximum = { 42, 18, 15 };
    p.MaximumTilt = 20;
    p.MaximumOverlap = 0.03;
    p.MembraneThickness = 1.0;
    p.VacuolesPerCell = 10;
    p.FilamentsPerCell = 14;
    p.FilamentRadius = 0.3;
    p.PsfSigmaXY = 0.25;
    p.PsfSigmaZ = 0.75;
    p.Subsamples = { 1, 1, 2 };
    p.Background = 8;
    p.Signal = 180;
    p.SNR = 2.5;
    p.ReadNoise = 3;
  }
  else if (name == "paramecium-56")
  {
    // Fig. 3: 56 cuts of 1600 x 1600, RGB; two Paramecium cells.
    p.Dimensions = { 1600, 1600, 56 };
    p.Spacing = { 0.15, 0.15, 0.9 };
    p.NumberOfChannels = 3;
    p.SampleType = PhantomParameters::UInt8;
    p.Scene = PhantomParameters::Cells;
    p.NumberOfCells = 2;
    p.Arrangement = PhantomParameters::Pair;
    p.CellSemiAxesMinimum = { 78, 21, 12 };
    p.CellSemiAxesMaximum = { 88, 25, 13.5 };
    p.MaximumTilt = 4;
    p.MembraneThickness = 1.0;
    p.VacuolesPerCell = 16;
    p.FilamentsPerCell = 14;
    p.FilamentRadius = 0.35;
    p.PsfSigmaXY = 0.2;
    p.PsfSigmaZ = 0.6;
    p.Subsamples = { 1, 1, 3 };
    p.Background = 10;
    p.Signal = 190;
    p.SNR = 10;
    p.ReadNoise = 2;
  }
  else if (name == "euplotes-2x27")
  {
    // Fig. 4: 2 x 27 cuts of 450 x 460, 16-bit; nucleus (channel 0), other structures (1).
    p.Dimensions = { 450, 460, 27 };
    p.Spacing = { 0.25, 0.25, 1.5 };
    p.NumberOfChannels = 2;
    p.SampleType = PhantomParameters::UInt16;
    p.Scene = PhantomParameters::Cells;
    p.NumberOfCells = 1;
    p.Arrangement = PhantomParameters::Random;
    p.CellSemiAxesMinimum = { 44, 32, 11 };
    p.CellSemiAxesMaximum = { 48, 35, 13 };
    p.MaximumTilt = 5;
    p.MembraneThickness = 0.8;
    p.VacuolesPerCell = 10;
    p.FilamentsPerCell = 16;
    p.FilamentRadius = 0.3;
    p.PsfSigmaXY = 0.3;
    p.PsfSigmaZ = 0.9;
    p.Subsamples = { 1, 1, 4 };
    p.Background = 100;
    p.Signal = 2500;
    p.SNR = 12;
    p.ReadNoise = 6;
  }
  else if (name == "sphere" || name == "cube")
  {
    // Analytic volumes: 64^3 uint8, 200 inside, 0 outside, no blur, no noise, spacing 1.
    p.Dimensions = { 64, 64, 64 };
    p.Spacing = { 1, 1, 1 };
    p.NumberOfChannels = 1;
    p.SampleType = PhantomParameters::UInt8;
    p.Scene = name == "sphere" ? PhantomParameters::Sphere : PhantomParameters::Cube;
    p.NumberOfCells = 0;
    p.PsfSigmaXY = 0;
    p.PsfSigmaZ = 0;
    p.Subsamples = { 1, 1, 1 };
    p.Background = 0;
    p.Signal = 200;
    p.Noise = false;
  }
  else
  {
    return false;
  }
  parameters = p;
  return true;
}

std::string ValidatePhantomParameters(const PhantomParameters& p)
{
  std::ostringstream why;
  double values = p.NumberOfChannels;
  for (int axis = 0; axis < 3; ++axis)
  {
    const size_t a = static_cast<size_t>(axis);
    if (p.Dimensions[a] < 1 || p.Dimensions[a] >= (1 << MaxIndexBits))
    {
      why << "dimension " << axis << " is " << p.Dimensions[a] << " (must be 1.."
          << (1 << MaxIndexBits) - 1 << ")";
      return why.str();
    }
    values *= p.Dimensions[a];
    if (!(p.Spacing[a] > 0) || !std::isfinite(p.Spacing[a]))
    {
      why << "spacing " << axis << " is " << p.Spacing[a] << " um (must be > 0)";
      return why.str();
    }
    if (p.Subsamples[a] < 1 || p.Subsamples[a] > 8)
    {
      why << "subsamples " << axis << " is " << p.Subsamples[a] << " (must be 1..8)";
      return why.str();
    }
    if (!std::isfinite(p.Origin[a]))
    {
      return "the origin is not finite";
    }
  }
  if (values > 8e9)
  {
    why << "the volume would hold " << values << " samples (at most 8e9)";
    return why.str();
  }
  if (p.NumberOfChannels < 1 || p.NumberOfChannels > 3)
  {
    why << "number of channels is " << p.NumberOfChannels << " (must be 1, 2 or 3)";
    return why.str();
  }
  const double sigmas[3] = { p.PsfSigmaXY / p.Spacing[0], p.PsfSigmaXY / p.Spacing[1],
    p.PsfSigmaZ / p.Spacing[2] };
  for (double s : sigmas)
  {
    if (!(s >= 0) || s > 64)
    {
      why << "the PSF sigma is " << s << " voxels (must be 0..64: sigma in um / spacing)";
      return why.str();
    }
  }
  if (!(p.Signal >= 0) || !(p.Background >= 0) || !(p.ReadNoise >= 0) || !(p.SNR > 0) ||
    !std::isfinite(p.Signal + p.Background + p.ReadNoise + p.SNR))
  {
    return "signal, background and read noise must be >= 0 and SNR > 0";
  }
  if (p.Scene == PhantomParameters::Cells)
  {
    if (p.NumberOfCells < 0 || p.NumberOfCells > 64)
    {
      return "number of cells must be 0..64";
    }
    for (size_t a = 0; a < 3; ++a)
    {
      if (!(p.CellSemiAxesMinimum[a] > 0) || p.CellSemiAxesMaximum[a] < p.CellSemiAxesMinimum[a])
      {
        return "cell semi-axes must satisfy 0 < minimum <= maximum";
      }
    }
    if (p.VacuolesPerCell < 0 || p.VacuolesPerCell > 200 || p.FilamentsPerCell < 0 ||
      p.FilamentsPerCell > 200)
    {
      return "vacuoles and filaments per cell must be 0..200";
    }
    if (!(p.FilamentRadius > 0) || !(p.MembraneThickness >= 0) || !(p.MaximumTilt >= 0) ||
      !(p.MaximumOverlap >= 0))
    {
      return "filament radius must be > 0; membrane thickness, tilt and overlap >= 0";
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------------------------
// Structures

bool PhantomStructure::Contains(const Vec3& p) const
{
  if (p[0] < this->Lower[0] || p[0] > this->Upper[0] || p[1] < this->Lower[1] ||
    p[1] > this->Upper[1] || p[2] < this->Lower[2] || p[2] > this->Upper[2])
  {
    return false;
  }
  for (const Shape& shape : this->Shapes)
  {
    if (shape.Contains(p))
    {
      return true;
    }
  }
  return false;
}

void PhantomStructure::Finish()
{
  for (double& w : this->Weight)
  {
    w = RoundWeight(w);
  }
  this->Lower = { 1e300, 1e300, 1e300 };
  this->Upper = { -1e300, -1e300, -1e300 };
  for (const Shape& shape : this->Shapes)
  {
    for (size_t a = 0; a < 3; ++a)
    {
      this->Lower[a] = std::min(this->Lower[a], shape.GetLower()[a]);
      this->Upper[a] = std::max(this->Upper[a], shape.GetUpper()[a]);
    }
  }
}

//------------------------------------------------------------------------------------------------
// Scene

PhantomModel::PhantomModel(const PhantomParameters& parameters)
  : Parameters(parameters)
{
  const PhantomParameters& p = this->Parameters;
  const double sigma[3] = { p.PsfSigmaXY / p.Spacing[0], p.PsfSigmaXY / p.Spacing[1],
    p.PsfSigmaZ / p.Spacing[2] };
  for (size_t a = 0; a < 3; ++a)
  {
    this->Kernels[a] = GaussianKernel(sigma[a], this->KernelRadius[a]);
  }
  if (p.Signal > 0)
  {
    this->Gain = std::max(0.0, p.Signal / (p.SNR * p.SNR) - p.ReadNoise * p.ReadNoise / p.Signal);
  }
  this->GeometryState = Mix64(p.Seed ^ 0x6A09E667F3BCC908ULL);

  double smallest = 1e300;
  Vec3 center{};
  for (size_t a = 0; a < 3; ++a)
  {
    smallest = std::min(smallest, p.Dimensions[a] * p.Spacing[a]);
    center[a] = p.Origin[a] + 0.5 * (p.Dimensions[a] - 1) * p.Spacing[a];
  }
  if (p.Scene == PhantomParameters::Sphere || p.Scene == PhantomParameters::Cube)
  {
    PhantomStructure solid;
    const Shape shape = p.Scene == PhantomParameters::Sphere
      ? Shape::MakeSphere(center, 0.375 * smallest)
      : Shape::MakeBox(
          center, { 0.25 * smallest, 0.25 * smallest, 0.25 * smallest }, IdentityMatrix);
    solid.Shapes.push_back(shape);
    solid.Weight = { 1.0, 1.0, 1.0 };
    solid.Finish();
    this->Structures.push_back(solid);
    this->Boundaries.push_back(shape);
    return;
  }
  this->BuildCells();
}

void PhantomModel::SetScene(std::vector<PhantomStructure> structures, std::vector<Shape> boundaries)
{
  this->Structures = std::move(structures);
  for (PhantomStructure& s : this->Structures)
  {
    s.Finish();
  }
  this->Boundaries = std::move(boundaries);
  this->Cells.clear();
}

namespace
{
// The geometry's own sequential stream (scene building is sequential and small).
double NextUniform(std::uint64_t& state)
{
  state += 0x9E3779B97F4A7C15ULL;
  return static_cast<double>(Mix64(state) >> 11) * 0x1.0p-53 + 0x1.0p-54;
}

double NextRange(std::uint64_t& state, double lo, double hi)
{
  return lo + (hi - lo) * NextUniform(state);
}

Vec3 NextInBall(std::uint64_t& state)
{
  for (;;)
  {
    const Vec3 p = { NextRange(state, -1, 1), NextRange(state, -1, 1), NextRange(state, -1, 1) };
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 1)
    {
      return p;
    }
  }
}
} // namespace

void PhantomModel::BuildCells()
{
  const PhantomParameters& p = this->Parameters;
  for (int index = 0; index < p.NumberOfCells; ++index)
  {
    PhantomCell cell;
    double rejections = 0;
    if (this->PlaceCell(index, cell, rejections))
    {
      this->Cells.push_back(cell);
    }
  }
  // Interiors once all bodies are final (a pair re-orients its first cell).
  for (size_t index = 0; index < this->Cells.size(); ++index)
  {
    this->BuildInterior(this->Cells[index]);
  }
  for (size_t index = 0; index < this->Cells.size(); ++index)
  {
    this->AddCellStructures(static_cast<int>(index), this->Cells[index]);
    this->Boundaries.push_back(this->Cells[index].Body);
  }
}

bool PhantomModel::PlaceCell(int index, PhantomCell& cell, double& rejections)
{
  const PhantomParameters& p = this->Parameters;
  std::uint64_t& state = this->GeometryState;
  Vec3 lo, hi;
  for (size_t a = 0; a < 3; ++a)
  {
    lo[a] = p.Origin[a];
    hi[a] = p.Origin[a] + (p.Dimensions[a] - 1) * p.Spacing[a];
  }
  const double tilt = p.MaximumTilt * Pi / 180.0;
  auto randomSemiAxes = [&]()
  {
    Vec3 s;
    for (size_t a = 0; a < 3; ++a)
    {
      s[a] = NextRange(state, p.CellSemiAxesMinimum[a], p.CellSemiAxesMaximum[a]);
    }
    return s;
  };

  if (p.Arrangement == PhantomParameters::Pair && index == 1 && !this->Cells.empty())
  {
    // Cell 1 lies beside cell 0, its anterior end over cell 0's anterior end, diverging from it
    // by 15..30 degrees (the paper's two Paramecium cells). Both get new orientations until
    // the pair fits in the field of view (else the best try is kept); the pair is then centred.
    const Shape first = this->Cells[0].Body;
    double bestOverflow = 1e300;
    for (int attempt = 0; attempt < 100 && bestOverflow > 0; ++attempt)
    {
      const Mat3 ra = RotationFromAngles(
        NextRange(state, 0, 2 * Pi), NextRange(state, -tilt, tilt), NextRange(state, -tilt, tilt));
      const Shape a = Shape::MakeEllipsoid(first.GetCenter(), first.GetHalfSize(), ra);
      const Vec3 semi = randomSemiAxes();
      const double side = NextUniform(state) < 0.5 ? -1.0 : 1.0;
      const double angle = NextRange(state, 15, 30) * Pi / 180.0;
      const double yawA = std::atan2(ra[3], ra[0]);
      const Mat3 rb = RotationFromAngles(
        yawA - side * angle, NextRange(state, -tilt, tilt), NextRange(state, -tilt, tilt));
      const Vec3 ua = Column(ra, 0);
      const Vec3 na = Normalized({ -ua[1], ua[0], 0 });
      const Vec3& ha = a.GetHalfSize();
      const Vec3 tip = Add(a.GetCenter(),
        Add(Scale(ua, 0.8 * ha[0]), Add(Scale(na, side * 0.6 * ha[1]), { 0, 0, 0.45 * ha[2] })));
      const Shape b =
        Shape::MakeEllipsoid(Add(tip, Scale(Column(rb, 0), -0.92 * semi[0])), semi, rb);
      Vec3 shift;
      double overflow = 0;
      for (size_t d = 0; d < 3; ++d)
      {
        const double low = std::min(a.GetLower()[d], b.GetLower()[d]);
        const double high = std::max(a.GetUpper()[d], b.GetUpper()[d]);
        shift[d] = 0.5 * (lo[d] + hi[d]) - 0.5 * (low + high);
        overflow = std::max(overflow, (high - low) - (hi[d] - lo[d]));
      }
      if (overflow < bestOverflow)
      {
        bestOverflow = overflow;
        this->Cells[0].Body =
          Shape::MakeEllipsoid(Add(a.GetCenter(), shift), a.GetHalfSize(), a.GetRotation());
        cell.Body = Shape::MakeEllipsoid(Add(b.GetCenter(), shift), semi, rb);
      }
      rejections += overflow > 0 ? 1 : 0;
    }
    return true;
  }

  // Random placement: inside the volume if it fits, overlapping earlier cells by at most
  // MaximumOverlap of the smaller one; after 400 attempts, the least overlapping candidate.
  Shape best;
  double bestOverlap = 1e300;
  for (int attempt = 0; attempt < 400; ++attempt)
  {
    const Vec3 semi = randomSemiAxes();
    const Mat3 r = RotationFromAngles(
      NextRange(state, 0, 2 * Pi), NextRange(state, -tilt, tilt), NextRange(state, -tilt, tilt));
    const Shape atOrigin = Shape::MakeEllipsoid({ 0, 0, 0 }, semi, r);
    Vec3 center;
    for (size_t d = 0; d < 3; ++d)
    {
      const double half = atOrigin.GetUpper()[d];
      const double u = NextUniform(state);
      center[d] = hi[d] - lo[d] > 2 * half ? lo[d] + half + u * (hi[d] - lo[d] - 2 * half)
                                           : 0.5 * (lo[d] + hi[d]);
    }
    // A single cell of a Pair arrangement is placed in the middle, the pair is centred later.
    const Shape candidate = Shape::MakeEllipsoid(center, semi, r);
    double overlap = 0;
    for (const PhantomCell& other : this->Cells)
    {
      overlap = std::max(overlap, OverlapFraction(candidate, other.Body));
    }
    if (overlap < bestOverlap)
    {
      best = candidate;
      bestOverlap = overlap;
    }
    if (overlap <= p.MaximumOverlap || (p.Arrangement == PhantomParameters::Pair && index == 0))
    {
      break;
    }
    rejections += 1;
  }
  cell.Body = best;
  return true;
}

void PhantomModel::BuildInterior(PhantomCell& cell)
{
  const PhantomParameters& p = this->Parameters;
  std::uint64_t& state = this->GeometryState;
  const Shape& body = cell.Body;
  const Vec3& semi = body.GetHalfSize();
  const Mat3& r = body.GetRotation();
  const double smallest = std::min(semi[0], std::min(semi[1], semi[2]));
  const double thickness = std::min(p.MembraneThickness, 0.5 * smallest);
  cell.Interior = Shape::MakeEllipsoid(
    body.GetCenter(), { semi[0] - thickness, semi[1] - thickness, semi[2] - thickness }, r);
  const Shape& interior = cell.Interior;
  const Vec3& inner = interior.GetHalfSize();
  const double gap = 0.03 * inner[1];
  auto toWorld = [&](const Vec3& local) { return Add(body.GetCenter(), Apply(r, local)); };
  auto insideInterior = [&](const Shape& s, double margin)
  {
    for (const Vec3& u : UnitSpherePoints())
    {
      if (interior.SignedDistance(MapToShape(s, u)) > -margin)
      {
        return false;
      }
    }
    return true;
  };

  // Nucleus: an ellipsoid of about a quarter of the cell's length near its middle.
  double shrink = 1.0;
  for (int attempt = 0; attempt < 60; ++attempt, shrink *= 0.95)
  {
    const Vec3 ns = { shrink * inner[0] * NextRange(state, 0.2, 0.26),
      shrink * inner[1] * NextRange(state, 0.4, 0.5),
      shrink * inner[2] * NextRange(state, 0.45, 0.55) };
    const Vec3 local = { NextRange(state, -0.2, 0.2) * inner[0],
      NextRange(state, -0.15, 0.15) * inner[1], NextRange(state, -0.1, 0.1) * inner[2] };
    const Mat3 rn = Multiply(r,
      RotationFromAngles(
        NextRange(state, -0.3, 0.3), NextRange(state, -0.15, 0.15), NextRange(state, -0.15, 0.15)));
    cell.Nucleus = Shape::MakeEllipsoid(toWorld(local), ns, rn);
    if (insideInterior(cell.Nucleus, gap))
    {
      break;
    }
  }
  const Shape& nucleus = cell.Nucleus;

  // Micronucleus: a small ellipsoid just outside the nucleus.
  const Vec3& nh = nucleus.GetHalfSize();
  double radius = 0.35 * std::min(nh[0], std::min(nh[1], nh[2]));
  for (int attempt = 0; attempt < 60; ++attempt, radius *= 0.97)
  {
    const double rm = radius * NextRange(state, 0.9, 1.1);
    const double phi = NextRange(state, 0, 2 * Pi);
    const Vec3 direction =
      Normalized(Apply(r, { std::cos(phi), std::sin(phi), NextRange(state, -0.3, 0.3) }));
    Vec3 center = nucleus.GetCenter();
    for (int step = 0; step < 400 && nucleus.SignedDistance(center) < 1.25 * rm; ++step)
    {
      center = Add(center, Scale(direction, 0.1 * rm));
    }
    const Mat3 rm3 =
      Multiply(r, RotationFromAngles(NextRange(state, 0, 2 * Pi), NextRange(state, -0.5, 0.5), 0));
    cell.Micronucleus = Shape::MakeEllipsoid(center, { rm, 0.85 * rm, 0.85 * rm }, rm3);
    if (insideInterior(cell.Micronucleus, gap))
    {
      break;
    }
  }
  const Shape& micronucleus = cell.Micronucleus;
  auto clearOfNuclei = [&](const Vec3& c, double margin)
  { return nucleus.SignedDistance(c) >= margin && micronucleus.SignedDistance(c) >= margin; };

  // Filaments: random smooth curves (capsule chains) through the cytoplasm.
  const double fr = p.FilamentRadius;
  for (int f = 0; f < p.FilamentsPerCell; ++f)
  {
    Vec3 start{};
    bool found = false;
    for (int attempt = 0; attempt < 40 && !found; ++attempt)
    {
      const Vec3 u = NextInBall(state);
      start = toWorld({ 0.8 * u[0] * inner[0], 0.8 * u[1] * inner[1], 0.8 * u[2] * inner[2] });
      found = interior.SignedDistance(start) <= -(fr + gap) && clearOfNuclei(start, fr + gap);
    }
    if (!found)
    {
      continue;
    }
    Vec3 direction = Normalized(Apply(
      r, { 2 * NextRange(state, -1, 1), NextRange(state, -1, 1), 0.5 * NextRange(state, -1, 1) }));
    const int segments = 12;
    const double step = NextRange(state, 0.35, 0.8) * inner[0] / segments;
    std::vector<Vec3> points = { start };
    for (int s = 0; s < segments; ++s)
    {
      direction = Normalized(Add(direction,
        { 0.35 * NextRange(state, -1, 1), 0.35 * NextRange(state, -1, 1),
          0.35 * NextRange(state, -1, 1) }));
      const Vec3 next = Add(points.back(), Scale(direction, step));
      if (interior.SignedDistance(next) > -(fr + gap) || !clearOfNuclei(next, fr + gap))
      {
        break;
      }
      points.push_back(next);
    }
    if (points.size() >= 3)
    {
      cell.Filaments.push_back(points);
    }
  }

  // Vacuoles: spheres in the cytoplasm, clear of nuclei, filaments and each other. The first
  // two are larger (contractile vacuoles), the others food vacuoles.
  for (int v = 0; v < p.VacuolesPerCell; ++v)
  {
    for (int attempt = 0; attempt < 40; ++attempt)
    {
      const double rv =
        inner[1] * (v < 2 ? NextRange(state, 0.17, 0.22) : NextRange(state, 0.05, 0.13));
      const Vec3 u = NextInBall(state);
      const Vec3 c = toWorld({ u[0] * inner[0], u[1] * inner[1], u[2] * inner[2] });
      bool ok = interior.SignedDistance(c) <= -(rv + gap) && clearOfNuclei(c, rv + gap);
      for (size_t o = 0; ok && o < cell.Vacuoles.size(); ++o)
      {
        ok = Distance(c, cell.Vacuoles[o].GetCenter()) >= rv + cell.Vacuoles[o].GetRadius() + gap;
      }
      for (size_t f = 0; ok && f < cell.Filaments.size(); ++f)
      {
        const std::vector<Vec3>& line = cell.Filaments[f];
        for (size_t s = 0; ok && s + 1 < line.size(); ++s)
        {
          ok = Shape::MakeCapsule(line[s], line[s + 1], fr).SignedDistance(c) >= rv + gap;
        }
      }
      if (ok)
      {
        Shape sphere = Shape::MakeSphere(c, rv);
        cell.Vacuoles.push_back(sphere);
        break;
      }
    }
  }
}

void PhantomModel::AddCellStructures(int index, const PhantomCell& cell)
{
  const Levels l = LevelsFor(this->Parameters.NumberOfChannels);
  auto add =
    [&](PhantomStructure::Kind kind, std::vector<Shape> shapes, const std::array<double, 3>& weight)
  {
    PhantomStructure s;
    s.Type = kind;
    s.Cell = index;
    s.Shapes = std::move(shapes);
    s.Weight = weight;
    s.Finish();
    this->Structures.push_back(std::move(s));
  };
  add(PhantomStructure::CellBody, { cell.Body }, l.Membrane);
  add(PhantomStructure::CellInterior, { cell.Interior }, Difference(l.Cytoplasm, l.Membrane));
  add(PhantomStructure::Nucleus, { cell.Nucleus }, Difference(l.Nucleus, l.Cytoplasm));
  add(
    PhantomStructure::Micronucleus, { cell.Micronucleus }, Difference(l.Micronucleus, l.Cytoplasm));
  for (const Shape& vacuole : cell.Vacuoles)
  {
    add(PhantomStructure::Vacuole, { vacuole }, Difference(l.Vacuole, l.Cytoplasm));
  }
  for (const std::vector<Vec3>& line : cell.Filaments)
  {
    std::vector<Shape> capsules;
    for (size_t s = 0; s + 1 < line.size(); ++s)
    {
      capsules.push_back(Shape::MakeCapsule(line[s], line[s + 1], this->Parameters.FilamentRadius));
    }
    add(PhantomStructure::Filament, std::move(capsules), l.Filament);
  }
}

//------------------------------------------------------------------------------------------------
// Queries

std::vector<std::string> PhantomModel::ChannelNames(int numberOfChannels)
{
  switch (numberOfChannels)
  {
    case 1:
      return { "intensity" };
    case 2:
      return { "nucleus", "structures" };
    default:
      return { "nucleus", "structures", "vacuoles" };
  }
}

Vec3 PhantomModel::VoxelCenter(int i, int j, int k) const
{
  const PhantomParameters& p = this->Parameters;
  return { p.Origin[0] + i * p.Spacing[0], p.Origin[1] + j * p.Spacing[1],
    p.Origin[2] + k * p.Spacing[2] };
}

double PhantomModel::Density(int channel, const Vec3& p) const
{
  double density = 0;
  for (const PhantomStructure& s : this->Structures)
  {
    if (s.Weight[static_cast<size_t>(channel)] != 0 && s.Contains(p))
    {
      density += s.Weight[static_cast<size_t>(channel)];
    }
  }
  return density;
}

double PhantomModel::CleanIntensity(int channel, const Vec3& p) const
{
  return this->Parameters.Background + this->Parameters.Signal * this->Density(channel, p);
}

double PhantomModel::SignedDistance(const Vec3& p) const
{
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (const Shape& boundary : this->Boundaries)
  {
    const double d = boundary.SignedDistance(p);
    inside = inside || d <= 0;
    nearest = std::min(nearest, std::fabs(d));
  }
  return inside ? -nearest : nearest;
}

double PhantomModel::NoiseStandardDeviation(double signal) const
{
  return std::sqrt(this->Gain * signal + this->Parameters.ReadNoise * this->Parameters.ReadNoise);
}

int PhantomModel::SuggestedRowsPerBlock() const
{
  return std::clamp(8 * this->KernelRadius[1], 16, 64);
}

//------------------------------------------------------------------------------------------------
// Generation

void PhantomModel::RasterizeRow(int j, int k, long long firstVoxel, int width,
  const std::vector<int>& candidates, float* const* rows, Workspace& ws) const
{
  const PhantomParameters& p = this->Parameters;
  const int channels = p.NumberOfChannels;
  const int nx = p.Subsamples[0], ny = p.Subsamples[1], nz = p.Subsamples[2];
  const size_t stride = static_cast<size_t>(width) + 2;
  ws.Accumulator.assign(stride * static_cast<size_t>(channels), 0.0);
  // Fine (sub-sample) x index g of position x: x_g = ox + ((g + 0.5) / nx - 0.5) sx.
  const long long gMin = firstVoxel * nx;
  const double gLast = static_cast<double>(width) * nx - 1;
  const double toFine = nx / p.Spacing[0];
  const double fineOffset = 0.5 * nx - 0.5 - static_cast<double>(gMin);

  for (int my = 0; my < ny; ++my)
  {
    const double y = p.Origin[1] + (j + (my + 0.5) / ny - 0.5) * p.Spacing[1];
    for (int mz = 0; mz < nz; ++mz)
    {
      const double z = p.Origin[2] + (k + (mz + 0.5) / nz - 0.5) * p.Spacing[2];
      for (int index : candidates)
      {
        const PhantomStructure& s = this->Structures[static_cast<size_t>(index)];
        if (y < s.Lower[1] || y > s.Upper[1] || z < s.Lower[2] || z > s.Upper[2])
        {
          continue;
        }
        ws.Ranges.clear();
        for (const Shape& shape : s.Shapes)
        {
          double x0, x1;
          if (!shape.RowInBounds(y, z) || !shape.IntersectRow(y, z, x0, x1))
          {
            continue;
          }
          const double a = std::max(0.0, std::ceil((x0 - p.Origin[0]) * toFine + fineOffset));
          const double b = std::min(gLast, std::floor((x1 - p.Origin[0]) * toFine + fineOffset));
          if (a <= b)
          {
            ws.Ranges.push_back({ static_cast<long long>(a), static_cast<long long>(b) });
          }
        }
        if (ws.Ranges.size() > 1)
        {
          // Union of the shapes: merge overlapping or adjacent sub-sample ranges.
          std::sort(ws.Ranges.begin(), ws.Ranges.end());
          size_t last = 0;
          for (size_t r = 1; r < ws.Ranges.size(); ++r)
          {
            if (ws.Ranges[r][0] <= ws.Ranges[last][1] + 1)
            {
              ws.Ranges[last][1] = std::max(ws.Ranges[last][1], ws.Ranges[r][1]);
            }
            else
            {
              ws.Ranges[++last] = ws.Ranges[r];
            }
          }
          ws.Ranges.resize(last + 1);
        }
        for (int c = 0; c < channels; ++c)
        {
          const double w = s.Weight[static_cast<size_t>(c)];
          if (w == 0)
          {
            continue;
          }
          double* acc = ws.Accumulator.data() + stride * static_cast<size_t>(c);
          // Difference form: voxel i receives w times its number of sub-samples in the range.
          for (const auto& range : ws.Ranges)
          {
            const long long g0 = range[0], g1 = range[1];
            const long long i0 = g0 / nx, i1 = g1 / nx;
            if (i0 == i1)
            {
              const double add = w * static_cast<double>(g1 - g0 + 1);
              acc[i0] += add;
              acc[i0 + 1] -= add;
            }
            else
            {
              const double first = w * static_cast<double>((i0 + 1) * nx - g0);
              const double full = w * nx;
              const double end = w * static_cast<double>(g1 - i1 * nx + 1);
              acc[i0] += first;
              acc[i0 + 1] += full - first;
              acc[i1] += end - full;
              acc[i1 + 1] -= end;
            }
          }
        }
      }
    }
  }
  const double norm = 1.0 / (static_cast<double>(nx) * ny * nz);
  for (int c = 0; c < channels; ++c)
  {
    const double* acc = ws.Accumulator.data() + stride * static_cast<size_t>(c);
    float* row = rows[c];
    double sum = 0;
    for (int i = 0; i < width; ++i)
    {
      sum += acc[i];
      row[i] = static_cast<float>(sum * norm);
    }
  }
}

template <typename T>
void PhantomModel::GenerateRows(
  const int extent[6], int firstRow, int lastRow, T* out, Workspace& ws) const
{
  const PhantomParameters& p = this->Parameters;
  const int channels = p.NumberOfChannels;
  const int nx = extent[1] - extent[0] + 1;
  const int ny = extent[3] - extent[2] + 1;
  const int nz = extent[5] - extent[4] + 1;
  const int rows = lastRow - firstRow + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0 || rows <= 0)
  {
    return;
  }
  const int rx = this->KernelRadius[0], ry = this->KernelRadius[1], rz = this->KernelRadius[2];
  const int wx = nx + 2 * rx, wy = rows + 2 * ry, wz = nz + 2 * rz;
  const size_t plane = static_cast<size_t>(wx) * static_cast<size_t>(wy);
  const size_t channelSize = plane * static_cast<size_t>(wz);
  ws.Density.resize(channelSize * static_cast<size_t>(channels));

  // Structures that can meet this block (rows with margins, all slices with margins).
  const double yLow = p.Origin[1] + (firstRow - ry - 0.5) * p.Spacing[1];
  const double yHigh = p.Origin[1] + (lastRow + ry + 0.5) * p.Spacing[1];
  const double zLow = p.Origin[2] + (extent[4] - rz - 0.5) * p.Spacing[2];
  const double zHigh = p.Origin[2] + (extent[5] + rz + 0.5) * p.Spacing[2];
  ws.Candidates.clear();
  for (size_t s = 0; s < this->Structures.size(); ++s)
  {
    const PhantomStructure& structure = this->Structures[s];
    if (structure.Upper[1] >= yLow && structure.Lower[1] <= yHigh && structure.Upper[2] >= zLow &&
      structure.Lower[2] <= zHigh)
    {
      ws.Candidates.push_back(static_cast<int>(s));
    }
  }

  // 1. Sub-sampled density, rows with margins of the kernel radii.
  float* rowPointers[3] = { nullptr, nullptr, nullptr };
  for (int zz = 0; zz < wz; ++zz)
  {
    for (int yy = 0; yy < wy; ++yy)
    {
      for (int c = 0; c < channels; ++c)
      {
        rowPointers[c] = ws.Density.data() + channelSize * static_cast<size_t>(c) +
          plane * static_cast<size_t>(zz) + static_cast<size_t>(wx) * static_cast<size_t>(yy);
      }
      this->RasterizeRow(firstRow - ry + yy, extent[4] - rz + zz,
        static_cast<long long>(extent[0]) - rx, wx, ws.Candidates, rowPointers, ws);
    }
  }

  // 2. Blur along x in place: the first nx values of each row become the blurred ones.
  const std::vector<float>& kx = this->Kernels[0];
  const std::vector<float>& ky = this->Kernels[1];
  const std::vector<float>& kz = this->Kernels[2];
  ws.Row.resize(static_cast<size_t>(wx));
  float* tmp = ws.Row.data();
  if (rx > 0)
  {
    const size_t allRows = static_cast<size_t>(wy) * static_cast<size_t>(wz) * channels;
    for (size_t r = 0; r < allRows; ++r)
    {
      float* row = ws.Density.data() + static_cast<size_t>(wx) * r;
      std::copy(row, row + wx, tmp);
      std::fill(row, row + nx, 0.0f);
      for (int t = 0; t <= 2 * rx; ++t)
      {
        const float w = kx[static_cast<size_t>(t)];
        const float* src = tmp + t;
        for (int i = 0; i < nx; ++i)
        {
          row[i] += w * src[i];
        }
      }
    }
  }

  // 3. Blur along y into Blurred, 4. along z into one row, then noise and quantisation.
  const size_t blurredPlane = static_cast<size_t>(rows) * static_cast<size_t>(nx);
  ws.Blurred.resize(blurredPlane * static_cast<size_t>(wz));
  const std::uint64_t seedKey = Mix64(p.Seed ^ 0xBB67AE8584CAA73BULL);
  const size_t outRow = static_cast<size_t>(nx) * static_cast<size_t>(channels);
  for (int c = 0; c < channels; ++c)
  {
    const float* density = ws.Density.data() + channelSize * static_cast<size_t>(c);
    for (int zz = 0; zz < wz; ++zz)
    {
      for (int yo = 0; yo < rows; ++yo)
      {
        float* dst = ws.Blurred.data() + blurredPlane * static_cast<size_t>(zz) +
          static_cast<size_t>(nx) * static_cast<size_t>(yo);
        std::fill(dst, dst + nx, 0.0f);
        for (int t = 0; t <= 2 * ry; ++t)
        {
          const float w = ky[static_cast<size_t>(t)];
          const float* src = density + plane * static_cast<size_t>(zz) +
            static_cast<size_t>(wx) * static_cast<size_t>(yo + t);
          for (int i = 0; i < nx; ++i)
          {
            dst[i] += w * src[i];
          }
        }
      }
    }
    const std::uint64_t family =
      Mix64(seedKey + static_cast<std::uint64_t>(c + 1) * 0xD1B54A32D192ED03ULL);
    for (int zo = 0; zo < nz; ++zo)
    {
      for (int yo = 0; yo < rows; ++yo)
      {
        std::fill(tmp, tmp + nx, 0.0f);
        for (int t = 0; t <= 2 * rz; ++t)
        {
          const float w = kz[static_cast<size_t>(t)];
          const float* src = ws.Blurred.data() + blurredPlane * static_cast<size_t>(zo + t) +
            static_cast<size_t>(nx) * static_cast<size_t>(yo);
          for (int i = 0; i < nx; ++i)
          {
            tmp[i] += w * src[i];
          }
        }
        const int j = firstRow + yo;
        const int k = extent[4] + zo;
        T* dst = out +
          outRow *
            (static_cast<size_t>(zo) * static_cast<size_t>(ny) +
              static_cast<size_t>(j - extent[2])) +
          static_cast<size_t>(c);
        const std::uint64_t rowIndex = (static_cast<std::uint64_t>(k) << (2 * MaxIndexBits)) |
          (static_cast<std::uint64_t>(j) << MaxIndexBits);
        for (int i = 0; i < nx; ++i)
        {
          const double signal = p.Signal * static_cast<double>(tmp[i]);
          double value = p.Background + signal;
          if (p.Noise)
          {
            CounterRandom random(
              StreamKey(family, rowIndex | static_cast<std::uint64_t>(extent[0] + i)));
            if (this->Gain > 0)
            {
              value = p.Background +
                this->Gain *
                  static_cast<double>(random.Poisson(std::max(0.0, signal) / this->Gain));
            }
            if (p.ReadNoise > 0)
            {
              value += p.ReadNoise * random.Normal();
            }
          }
          dst[static_cast<size_t>(i) * static_cast<size_t>(channels)] = Quantize<T>(value);
        }
      }
    }
  }
}

template void PhantomModel::GenerateRows<unsigned char>(
  const int[6], int, int, unsigned char*, Workspace&) const;
template void PhantomModel::GenerateRows<unsigned short>(
  const int[6], int, int, unsigned short*, Workspace&) const;
template void PhantomModel::GenerateRows<float>(const int[6], int, int, float*, Workspace&) const;

} // namespace confocal

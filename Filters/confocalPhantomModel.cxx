#include "confocalPhantomModel.h"

#include "confocalRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace confocal::filters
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

/// v / |v|, or +x for the zero vector (a direction is always needed).
Vec3 UnitVector(const Vec3& v)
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
      l.Cytoplasm = { 0.2, 0, 0 };
      l.Membrane = { 0.6, 0, 0 };
      l.Nucleus = { 1.0, 0, 0 };
      l.Micronucleus = { 0.95, 0, 0 };
      l.Vacuole = { 0.03, 0, 0 };
      l.Filament = { 0.6, 0, 0 };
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

// The reduction of one axis from n sub-samples per voxel to voxels (confocalPhantomModel.h).
PhantomModel::AxisKernel MakeAxisKernel(double sigma, double spacing, int n)
{
  PhantomModel::AxisKernel kernel;
  std::vector<double> w;
  if (!(sigma > 0))
  {
    kernel.First = 0;
    kernel.Last = n - 1;
    w.assign(static_cast<size_t>(n), 1.0);
  }
  else
  {
    // Sub-sample i * n + t lies (t - (n - 1) / 2) h from the centre of voxel i, h = spacing / n.
    const double h = spacing / n;
    const double center = 0.5 * (n - 1);
    kernel.First = static_cast<int>(std::floor(center - 4.0 * sigma / h));
    kernel.Last = static_cast<int>(std::ceil(center + 4.0 * sigma / h));
    for (int t = kernel.First; t <= kernel.Last; ++t)
    {
      const double d = (t - center) * h;
      w.push_back(std::exp(-0.5 * d * d / (sigma * sigma)));
    }
  }
  double sum = 0;
  for (double v : w)
  {
    sum += v;
  }
  kernel.Weights.clear();
  for (double v : w)
  {
    kernel.Weights.push_back(static_cast<float>(v / sum));
  }
  return kernel;
}

// CDF of the standard normal truncated to [-4, 4] (0 below, 1 above): a table of 16385
// values with linear interpolation (error < 1e-8).
double TruncatedNormalCdf(double t)
{
  constexpr int n = 16384;
  static const std::vector<double> table = []()
  {
    std::vector<double> v(n + 1);
    const double low = 0.5 * std::erfc(4.0 / std::sqrt(2.0));
    for (int i = 0; i <= n; ++i)
    {
      const double x = -4.0 + 8.0 * i / n;
      v[static_cast<size_t>(i)] = (0.5 * std::erfc(-x / std::sqrt(2.0)) - low) / (1.0 - 2.0 * low);
    }
    v[0] = 0.0;
    v[n] = 1.0;
    return v;
  }();
  if (t <= -4.0)
  {
    return 0.0;
  }
  if (t >= 4.0)
  {
    return 1.0;
  }
  const double u = (t + 4.0) * (n / 8.0);
  const int i = std::min(n - 1, static_cast<int>(u));
  const double f = u - i;
  return table[static_cast<size_t>(i)] +
    f * (table[static_cast<size_t>(i) + 1] - table[static_cast<size_t>(i)]);
}

// floor(a / b) for b > 0 and any a.
int FloorDivide(int a, int b)
{
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

template <typename T>
T Quantize(double value);

template <>
float Quantize<float>(double value)
{
  return static_cast<float>(value);
}

// Rounds half up and clamps to [0, top]: floor(value + 0.5) without calling floor (for
// v >= 0 the truncating conversion is floor).
template <typename T>
T RoundAndClamp(double value, double top)
{
  const double v = value + 0.5;
  if (!(v > 0.0))
  {
    return 0;
  }
  return v >= top ? static_cast<T>(top) : static_cast<T>(static_cast<long long>(v));
}

template <>
unsigned char Quantize<unsigned char>(double value)
{
  return RoundAndClamp<unsigned char>(value, 255.0);
}

template <>
unsigned short Quantize<unsigned short>(double value)
{
  return RoundAndClamp<unsigned short>(value, 65535.0);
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
    p.VacuolesPerCell = 18;
    p.FilamentsPerCell = 30;
    p.FilamentRadius = 0.5;
    p.PsfSigmaXY = 0.5;
    p.PsfSigmaZ = 1.5;
    p.Subsamples = { 2, 2, 1 }; // z is integrated exactly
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
    p.NumberOfCells = 7;
    p.Arrangement = PhantomParameters::Random;
    p.CellSemiAxesMinimum = { 28, 13, 11 };
    p.CellSemiAxesMaximum = { 38, 16, 14 };
    p.MaximumTilt = 25;
    p.MaximumOverlap = 0.03;
    p.MembraneThickness = 1.0;
    p.VacuolesPerCell = 10;
    p.FilamentsPerCell = 24;
    p.FilamentRadius = 0.3;
    p.PsfSigmaXY = 0.25;
    p.PsfSigmaZ = 0.75;
    p.Subsamples = { 1, 1, 1 };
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
    p.VacuolesPerCell = 20;
    p.FilamentsPerCell = 30;
    p.FilamentRadius = 0.35;
    p.PsfSigmaXY = 0.2;
    p.PsfSigmaZ = 0.6;
    p.Subsamples = { 1, 1, 1 };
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
    p.Arrangement = PhantomParameters::Pair; // a single cell: centred
    p.CellSemiAxesMinimum = { 44, 32, 11 };
    p.CellSemiAxesMaximum = { 48, 35, 13 };
    p.MaximumTilt = 5;
    p.MembraneThickness = 0.8;
    p.VacuolesPerCell = 12;
    p.FilamentsPerCell = 30;
    p.FilamentRadius = 0.3;
    p.PsfSigmaXY = 0.3;
    p.PsfSigmaZ = 0.9;
    p.Subsamples = { 1, 1, 1 };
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
  const double sigma[3] = { p.PsfSigmaXY, p.PsfSigmaXY, p.PsfSigmaZ };
  for (size_t a = 0; a < 3; ++a)
  {
    this->Kernels[a] = MakeAxisKernel(sigma[a], p.Spacing[a], p.Subsamples[a]);
  }
  this->ZSigma = p.PsfSigmaZ;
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
    this->PlaceCell(index, cell);
    this->Cells.push_back(cell);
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

void PhantomModel::PlaceCell(int index, PhantomCell& cell)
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
      const Vec3 na = UnitVector({ -ua[1], ua[0], 0 });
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
    }
    return;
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
      if (p.Arrangement == PhantomParameters::Pair && index == 0)
      {
        // The first cell of a pair (or a single cell) is centred; a pair is centred later.
        center[d] = 0.5 * (lo[d] + hi[d]);
      }
    }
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
  }
  cell.Body = best;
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
      UnitVector(Apply(r, { std::cos(phi), std::sin(phi), NextRange(state, -0.3, 0.3) }));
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
    Vec3 direction = UnitVector(Apply(
      r, { 2 * NextRange(state, -1, 1), NextRange(state, -1, 1), 0.15 * NextRange(state, -1, 1) }));
    const int segments = 12;
    const double step = NextRange(state, 0.35, 0.8) * inner[0] / segments;
    std::vector<Vec3> points = { start };
    for (int s = 0; s < segments; ++s)
    {
      direction = UnitVector(Add(direction,
        { 0.35 * NextRange(state, -1, 1), 0.35 * NextRange(state, -1, 1),
          0.1 * NextRange(state, -1, 1) }));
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
  const AxisKernel& k = this->Kernels[1];
  const int n = this->Parameters.Subsamples[1];
  const int margin = (std::max(-k.First, k.Last - (n - 1)) + n - 1) / n; // voxels
  return std::clamp(8 * margin, 16, 64);
}

//------------------------------------------------------------------------------------------------
// Generation

void PhantomModel::RasterizeFineRow(double y, long long fxFirst, int fxCount, int zFirst, int nz,
  const std::vector<int>& candidates, float* reduced, std::array<int, 2>* ranges,
  Workspace& ws) const
{
  // Adds this fine row's z-blurred density to `reduced`, which is all zeros on entry, and
  // returns the span of columns it wrote per channel and slice in `ranges`. Every coordinate
  // comes from absolute sub-sample and slice indices, so that a voxel's value does not depend
  // on the extent being generated.
  const PhantomParameters& p = this->Parameters;
  const size_t ch = static_cast<size_t>(p.NumberOfChannels);
  const size_t row = static_cast<size_t>(fxCount);
  std::fill(ranges, ranges + ch * static_cast<size_t>(nz), std::array<int, 2>{ 0, 0 });
  if (candidates.empty())
  {
    return;
  }
  const int nx = p.Subsamples[0];
  const double toFineX = nx / p.Spacing[0];
  // Absolute fine x index of a position (before rounding); x of an absolute fine index.
  auto fineX = [&](double x) { return (x - p.Origin[0]) * toFineX + 0.5 * nx - 0.5; };
  auto xOf = [&](long long g)
  { return p.Origin[0] + ((static_cast<double>(g) + 0.5) / nx - 0.5) * p.Spacing[0]; };
  const double reach = this->ZSigma > 0 ? 4.0 * this->ZSigma : 0.5 * p.Spacing[2];
  const double sliceStep = p.Spacing[2];
  // Columns and slices the candidates can reach (one more on each side against rounding).
  double xLow = 1e300, xHigh = -1e300, zLow = 1e300, zHigh = -1e300;
  for (int index : candidates)
  {
    const PhantomStructure& s = this->Structures[static_cast<size_t>(index)];
    xLow = std::min(xLow, s.Lower[0]);
    xHigh = std::max(xHigh, s.Upper[0]);
    zLow = std::min(zLow, s.Lower[2]);
    zHigh = std::max(zHigh, s.Upper[2]);
  }
  auto clampIndex = [](double v, int lo, int hi)
  { return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi))); };
  const int gLow =
    clampIndex(std::ceil(fineX(xLow)) - 1 - static_cast<double>(fxFirst), 0, fxCount);
  const int gHigh =
    clampIndex(std::floor(fineX(xHigh)) + 1 - static_cast<double>(fxFirst), -1, fxCount - 1);
  const int kLow =
    clampIndex(std::ceil((zLow - reach - p.Origin[2]) / sliceStep) - 1 - zFirst, 0, nz);
  const int kHigh =
    clampIndex(std::floor((zHigh + reach - p.Origin[2]) / sliceStep) + 1 - zFirst, -1, nz - 1);
  if (gLow > gHigh || kLow > kHigh)
  {
    return;
  }
  // Structure by structure (so every voxel sums them in index order), column by column.
  const int nzSub = p.Subsamples[2];
  for (int index : candidates)
  {
    const PhantomStructure& s = this->Structures[static_cast<size_t>(index)];
    const int first =
      clampIndex(std::ceil(fineX(s.Lower[0])) - 1 - static_cast<double>(fxFirst), gLow, gHigh + 1);
    const int last =
      clampIndex(std::floor(fineX(s.Upper[0])) + 1 - static_cast<double>(fxFirst), gLow - 1, gHigh);
    for (int g = first; g <= last; ++g)
    {
      const double x = xOf(fxFirst + g);
      if (x < s.Lower[0] || x > s.Upper[0])
      {
        continue;
      }
      const Vec3 point = { x, y, 0.0 };
      ws.Intervals.clear();
      for (const Shape& shape : s.Shapes)
      {
        double z0, z1;
        if (shape.LineInBounds(2, point) && shape.IntersectLine(2, point, z0, z1))
        {
          ws.Intervals.push_back({ z0, z1 });
        }
      }
      if (ws.Intervals.empty())
      {
        continue;
      }
      if (ws.Intervals.size() > 1)
      {
        // A union of shapes: merge overlapping closed intervals.
        std::sort(ws.Intervals.begin(), ws.Intervals.end());
        size_t kept = 0;
        for (size_t r = 1; r < ws.Intervals.size(); ++r)
        {
          if (ws.Intervals[r][0] <= ws.Intervals[kept][1])
          {
            ws.Intervals[kept][1] = std::max(ws.Intervals[kept][1], ws.Intervals[r][1]);
          }
          else
          {
            ws.Intervals[++kept] = ws.Intervals[r];
          }
        }
        ws.Intervals.resize(kept + 1);
      }
      for (const auto& interval : ws.Intervals)
      {
        const double z0 = interval[0], z1 = interval[1];
        const int k0 = clampIndex(
          std::ceil((z0 - reach - p.Origin[2]) / sliceStep) - 1 - zFirst, kLow, kHigh + 1);
        const int k1 = clampIndex(
          std::floor((z1 + reach - p.Origin[2]) / sliceStep) + 1 - zFirst, kLow - 1, kHigh);
        for (int k = k0; k <= k1; ++k)
        {
          const double zk = p.Origin[2] + (zFirst + k) * sliceStep;
          double v;
          if (this->ZSigma > 0)
          {
            // Exact integral of the truncated Gaussian over [z0, z1].
            v = TruncatedNormalCdf((z1 - zk) / this->ZSigma) -
              TruncatedNormalCdf((z0 - zk) / this->ZSigma);
          }
          else
          {
            // Mean over the slice's sub-samples zk + ((m + 0.5) / n - 0.5) sliceStep.
            const double m0 = std::max(0.0, std::ceil(((z0 - zk) / sliceStep + 0.5) * nzSub - 0.5));
            const double m1 =
              std::min(nzSub - 1.0, std::floor(((z1 - zk) / sliceStep + 0.5) * nzSub - 0.5));
            v = m1 >= m0 ? (m1 - m0 + 1) / nzSub : 0.0;
          }
          if (v == 0)
          {
            continue;
          }
          float* dst = reduced + static_cast<size_t>(k) * row + static_cast<size_t>(g);
          for (size_t c = 0; c < ch; ++c)
          {
            const double w = s.Weight[c];
            if (w != 0)
            {
              dst[c * static_cast<size_t>(nz) * row] += static_cast<float>(w * v);
              std::array<int, 2>& r = ranges[c * static_cast<size_t>(nz) + static_cast<size_t>(k)];
              if (r[0] >= r[1])
              {
                r = { g, g + 1 };
              }
              else
              {
                r = { std::min(r[0], g), std::max(r[1], g + 1) };
              }
            }
          }
        }
      }
    }
  }
}

template <typename T>
bool PhantomModel::GenerateRows(const int extent[6], int firstRow, int lastRow, T* out,
  Workspace& ws, const std::function<bool()>& stop) const
{
  const PhantomParameters& p = this->Parameters;
  const size_t ch = static_cast<size_t>(p.NumberOfChannels);
  const int nx = extent[1] - extent[0] + 1;
  const int ny = extent[3] - extent[2] + 1;
  const int nz = extent[5] - extent[4] + 1;
  const int rows = lastRow - firstRow + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0 || rows <= 0)
  {
    return true;
  }
  const AxisKernel& kx = this->Kernels[0];
  const AxisKernel& ky = this->Kernels[1];
  const int sx = p.Subsamples[0], sy = p.Subsamples[1];
  const int lx = kx.Last - kx.First + 1, ly = ky.Last - ky.First + 1;
  // Voxel i of x (y) reads sub-samples i * n + [First, Last].
  const long long fxFirst = static_cast<long long>(extent[0]) * sx + kx.First;
  const int fxCount = (nx - 1) * sx + lx;
  const long long fyFirst = static_cast<long long>(firstRow) * sy + ky.First;
  const int fyCount = (rows - 1) * sy + ly;

  const size_t fineRow = static_cast<size_t>(fxCount);
  const size_t slices = static_cast<size_t>(nz);
  // Reduced is all zeros between fine rows (RasterizeFineRow adds, the x pass clears).
  ws.Reduced.resize(ch * slices * fineRow, 0.0f);
  ws.ReducedRanges.resize(ch * slices);
  const size_t blockRow = static_cast<size_t>(nx);
  ws.Block.resize(ch * static_cast<size_t>(fyCount) * slices * blockRow);
  ws.BlockRanges.resize(ch * static_cast<size_t>(fyCount) * slices);
  ws.Row.resize(blockRow);

  // Structures that can meet the block.
  auto yOf = [&p, sy](long long g)
  { return p.Origin[1] + ((static_cast<double>(g) + 0.5) / sy - 0.5) * p.Spacing[1]; };
  const double yLow = yOf(fyFirst), yHigh = yOf(fyFirst + fyCount - 1);
  const double reach = this->ZSigma > 0 ? 4.0 * this->ZSigma : 0.5 * p.Spacing[2];
  const double zLow = p.Origin[2] + extent[4] * p.Spacing[2] - reach;
  const double zHigh = p.Origin[2] + extent[5] * p.Spacing[2] + reach;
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

  // Fine y-row by fine y-row: z-columns at every fine x (exact along z), then along x.
  // Buffers are read only inside their non-zero spans [first, last) (empty: first == last).
  for (int fy = 0; fy < fyCount; ++fy)
  {
    if (stop && stop())
    {
      std::fill(ws.Reduced.begin(), ws.Reduced.end(), 0.0f); // (all zeros between fine rows)
      return false;
    }
    const double y = yOf(fyFirst + fy);
    ws.RowCandidates.clear();
    for (int index : ws.Candidates)
    {
      const PhantomStructure& s = this->Structures[static_cast<size_t>(index)];
      if (y >= s.Lower[1] && y <= s.Upper[1])
      {
        ws.RowCandidates.push_back(index);
      }
    }
    this->RasterizeFineRow(y, fxFirst, fxCount, extent[4], nz, ws.RowCandidates, ws.Reduced.data(),
      ws.ReducedRanges.data(), ws);
    // Along x: voxel i reads fine samples i * sx + u, u = 0..lx-1 (relative to fxFirst).
    for (size_t c = 0; c < ch; ++c)
    {
      for (size_t k = 0; k < slices; ++k)
      {
        const std::array<int, 2>& r = ws.ReducedRanges[c * slices + k];
        const size_t blockIndex =
          (c * static_cast<size_t>(fyCount) + static_cast<size_t>(fy)) * slices + k;
        std::array<int, 2>& blockRange = ws.BlockRanges[blockIndex];
        // Voxels that read a sample in [r0, r1): r0 - lx < i * sx < r1.
        const int iLow = std::max(0, FloorDivide(r[0] - lx + sx, sx));
        const int iHigh = std::min(nx, FloorDivide(r[1] - 1, sx) + 1);
        if (r[0] >= r[1])
        {
          blockRange = { 0, 0 };
          continue;
        }
        blockRange = { iLow, iHigh };
        const float* src = ws.Reduced.data() + (c * slices + k) * fineRow;
        float* dst = ws.Block.data() + blockIndex * blockRow;
        std::fill(dst + iLow, dst + iHigh, 0.0f);
        // Outside [r0, r1) the buffer is zero, so reading there adds exact zeros.
        for (int u = 0; u < lx; ++u)
        {
          const float w = kx.Weights[static_cast<size_t>(u)];
          const float* s = src + u;
          if (sx == 1)
          {
            for (int i = iLow; i < iHigh; ++i)
            {
              dst[i] += w * s[i];
            }
          }
          else
          {
            for (int i = iLow; i < iHigh; ++i)
            {
              dst[i] += w * s[static_cast<size_t>(i) * static_cast<size_t>(sx)];
            }
          }
        }
        // Back to all zeros for the next fine row.
        std::fill(ws.Reduced.data() + (c * slices + k) * fineRow + r[0],
          ws.Reduced.data() + (c * slices + k) * fineRow + r[1], 0.0f);
      }
    }
  }

  // Along y (row j reads fine rows (j - firstRow) * sy + u), then noise and quantisation.
  const std::uint64_t seedKey =
    Mix64(Mix64(p.Seed ^ 0xBB67AE8584CAA73BULL) + p.NoiseRealization * 0x3C6EF372FE94F82BULL);
  const size_t outRow = static_cast<size_t>(nx) * ch;
  float* tmp = ws.Row.data();
  for (size_t c = 0; c < ch; ++c)
  {
    const std::uint64_t family = Mix64(seedKey + (c + 1) * 0xD1B54A32D192ED03ULL);
    for (int zo = 0; zo < nz; ++zo)
    {
      for (int yo = 0; yo < rows; ++yo)
      {
        std::fill(tmp, tmp + nx, 0.0f);
        for (int u = 0; u < ly; ++u)
        {
          const size_t blockIndex =
            (c * static_cast<size_t>(fyCount) + static_cast<size_t>(yo * sy + u)) * slices +
            static_cast<size_t>(zo);
          const std::array<int, 2>& r = ws.BlockRanges[blockIndex];
          const float w = ky.Weights[static_cast<size_t>(u)];
          const float* src = ws.Block.data() + blockIndex * blockRow;
          for (int i = r[0]; i < r[1]; ++i)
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
          c;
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
          dst[static_cast<size_t>(i) * ch] = Quantize<T>(value);
        }
      }
    }
  }
  return true;
}

template bool PhantomModel::GenerateRows<unsigned char>(
  const int[6], int, int, unsigned char*, Workspace&, const std::function<bool()>&) const;
template bool PhantomModel::GenerateRows<unsigned short>(
  const int[6], int, int, unsigned short*, Workspace&, const std::function<bool()>&) const;
template bool PhantomModel::GenerateRows<float>(
  const int[6], int, int, float*, Workspace&, const std::function<bool()>&) const;

} // namespace confocal::filters

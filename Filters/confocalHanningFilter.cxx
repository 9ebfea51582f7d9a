#include "confocalHanningFilter.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

// The tap loop is the filter's inner loop: with GCC on x86-64 it is also compiled for AVX2 and
// chosen at load time. Both versions do the same IEEE multiplications and additions in the same
// order (no FMA contraction), so they give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define CONFOCAL_HANNING_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CONFOCAL_HANNING_CLONES
#endif

namespace confocal::filters
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

void IndexToWorld(const double m[3][3], int i, int j, int k, double v[3])
{
  for (int r = 0; r < 3; ++r)
  {
    v[r] = m[r][0] * i + m[r][1] * j + m[r][2] * k;
  }
}
} // namespace

namespace
{
/// The eigenvalues of the symmetric 3 x 3 matrix a, in no order (the trigonometric solution).
void SymmetricEigenvalues(const double a[3][3], double e[3])
{
  const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  if (off == 0.0)
  {
    e[0] = a[0][0];
    e[1] = a[1][1];
    e[2] = a[2][2];
    return;
  }
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) +
    (a[2][2] - q) * (a[2][2] - q) + 2.0 * off;
  const double p = std::sqrt(p2 / 6.0);
  double b[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      b[r][c] = (a[r][c] - (r == c ? q : 0.0)) / p;
    }
  }
  const double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
    b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
    b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
  const double phi = std::acos(std::min(std::max(det / 2.0, -1.0), 1.0)) / 3.0;
  e[0] = q + 2.0 * p * std::cos(phi);
  e[2] = q + 2.0 * p * std::cos(phi + 2.0 * Pi / 3.0);
  e[1] = 3.0 * q - e[0] - e[2];
}
} // namespace

HanningMetric HanningMetric::Make(
  HanningUnits units, const double indexToWorld[3][3], const double worldToIndex[3][3])
{
  HanningMetric metric;
  if (units == HanningUnits::Physical)
  {
    std::copy(&indexToWorld[0][0], &indexToWorld[0][0] + 9, &metric.Matrix[0][0]);
    return metric;
  }
  std::copy(&worldToIndex[0][0], &worldToIndex[0][0] + 9, &metric.FromWorld[0][0]);
  // The condition number of FromWorld: the square root of the ratio of the extreme eigenvalues
  // of FromWorld^T FromWorld.
  double ata[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      ata[r][c] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        ata[r][c] += worldToIndex[k][r] * worldToIndex[k][c];
      }
    }
  }
  double e[3];
  SymmetricEigenvalues(ata, e);
  const double largest = std::max({ e[0], e[1], e[2] }), smallest = std::min({ e[0], e[1], e[2] });
  metric.Stretch = smallest > 0.0 ? std::max(1.0, std::sqrt(largest / smallest)) : HUGE_VAL;
  return metric;
}

void HanningMetric::Direction(const double p[3], double q[3]) const
{
  for (int r = 0; r < 3; ++r)
  {
    q[r] =
      this->FromWorld[r][0] * p[0] + this->FromWorld[r][1] * p[1] + this->FromWorld[r][2] * p[2];
  }
}

double HanningWeight(double d, double r)
{
  return d < r ? 0.5 * (1.0 + std::cos(Pi * d / r)) : 0.0;
}

double HanningDistance(const double p[3], const double m[3][3], int i, int j, int k)
{
  double v[3];
  IndexToWorld(m, i, j, k, v);
  const double c[3] = { p[1] * v[2] - p[2] * v[1], p[2] * v[0] - p[0] * v[2],
    p[0] * v[1] - p[1] * v[0] };
  const double pn = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / pn;
}

void HanningWindow(int n, double radius, const double p[3], const double m[3][3], double* w)
{
  for (int k = -n; k <= n; ++k)
  {
    for (int j = -n; j <= n; ++j)
    {
      for (int i = -n; i <= n; ++i)
      {
        w[HanningWindowIndex(n, i, j, k)] = HanningWeight(HanningDistance(p, m, i, j, k), radius);
      }
    }
  }
}

void HanningWindow(int n, double radius, const HanningMetric& metric, const double p[3], double* w)
{
  // (the same weights as HanningWindow of the metric's direction and matrix, in half the work:
  // the exact path builds a window per ray in central projection)
  HanningWindowAndBound(n, radius, metric, p, 0.0, w);
}

double HanningDirectionErrorBound(
  int n, double radius, const HanningMetric& metric, const double u[3], double angle)
{
  double q[3];
  metric.Direction(u, q);
  return HanningDirectionErrorBound(
    n, radius, q, metric.Matrix, std::min(angle * metric.Stretch, 0.5 * Pi));
}

double HanningDirectionErrorBound(
  int n, double radius, const double u[3], const double m[3][3], double angle)
{
  if (!(radius > 0.0) || !(angle > 0.0))
  {
    return 0.0;
  }
  const double sine = std::sin(std::min(angle, 0.5 * Pi)), cosine = std::cos(angle);
  double changes = 0.0, weights = 0.0;
  for (int k = -n; k <= n; ++k)
  {
    for (int j = -n; j <= n; ++j)
    {
      for (int i = -n; i <= n; ++i)
      {
        double v[3];
        IndexToWorld(m, i, j, k, v);
        const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        const double d = std::min(HanningDistance(u, m, i, j, k), length);
        const double c = HanningWeight(d, radius);
        weights += c;
        // d = |v| sin(a), a the angle between v and the line in [0, pi/2]; turning the line by
        // at most `angle` keeps a within [a - angle, a + angle], and the window is monotone in
        // d: the extreme distances are |v| sin(a -+ angle), clamped to [0, |v|].
        const double along = std::sqrt(std::max(length * length - d * d, 0.0)); // |v| cos(a)
        const double nearest = d <= length * sine ? 0.0 : d * cosine - along * sine;
        const double farthest = along * cosine <= d * sine ? length : d * cosine + along * sine;
        if (nearest >= radius)
        {
          continue; // no weight for any direction
        }
        changes +=
          std::max(HanningWeight(nearest, radius) - c, c - HanningWeight(farthest, radius));
      }
    }
  }
  return weights > 0.0 ? changes / weights : 0.0;
}

double HanningWindowAndBound(
  int n, double radius, const HanningMetric& metric, const double p[3], double angle, double* w)
{
  double q[3];
  metric.Direction(p, q);
  const double(&m)[3][3] = metric.Matrix;
  angle = std::min(angle * metric.Stretch, 0.5 * Pi);
  const bool bound = radius > 0.0 && angle > 0.0;
  const double sine = std::sin(angle), cosine = std::cos(angle);
  // The arithmetic of HanningDistance and HanningWeight, with what does not change from one
  // neighbour to the next computed once: the same weights, bit for bit.
  const double pn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  // The neighbours at o and -o are as far from the line (the arithmetic is odd in o, bit for
  // bit): half the window is computed, up to the centre, and mirrored (HanningWindowIndex(-o) =
  // side^3 - 1 - HanningWindowIndex(o)); their terms of the bound count twice.
  const int side = 2 * n + 1, last = side * side * side - 1;
  double changes = 0.0, weights = 0.0;
  for (int index = 0; 2 * index <= last; ++index)
  {
    const int i = index % side - n, j = index / side % side - n, k = index / (side * side) - n;
    const double twice = 2 * index == last ? 1.0 : 2.0; // (the centre counts once)
    double v[3];
    IndexToWorld(m, i, j, k, v);
    const double c3[3] = { q[1] * v[2] - q[2] * v[1], q[2] * v[0] - q[0] * v[2],
      q[0] * v[1] - q[1] * v[0] };
    const double distance = std::sqrt(c3[0] * c3[0] + c3[1] * c3[1] + c3[2] * c3[2]) / pn;
    const double weight = HanningWeight(distance, radius);
    w[index] = weight;
    w[last - index] = weight;
    if (!bound)
    {
      continue;
    }
    // As HanningDirectionErrorBound.
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double d = std::min(distance, length);
    const double c = d == distance ? weight : HanningWeight(d, radius);
    weights += twice * c;
    const double along = std::sqrt(std::max(length * length - d * d, 0.0));
    const double nearest = d <= length * sine ? 0.0 : d * cosine - along * sine;
    const double farthest = along * cosine <= d * sine ? length : d * cosine + along * sine;
    if (nearest >= radius)
    {
      continue;
    }
    changes +=
      twice * std::max(HanningWeight(nearest, radius) - c, c - HanningWeight(farthest, radius));
  }
  return weights > 0.0 ? changes / weights : 0.0;
}

//------------------------------------------------------------------------------
void HanningKernel::Build(int n, const double* window)
{
  this->N = n;
  this->SeparableAxis = -1;
  for (int axis = 0; axis < 3 && this->SeparableAxis < 0; ++axis)
  {
    bool invariant = true;
    for (int k = -n; k <= n && invariant; ++k)
    {
      for (int j = -n; j <= n && invariant; ++j)
      {
        for (int i = -n; i <= n && invariant; ++i)
        {
          int o[3] = { i, j, k };
          const double w = window[HanningWindowIndex(n, o[0], o[1], o[2])];
          o[axis] = 0;
          invariant = w == window[HanningWindowIndex(n, o[0], o[1], o[2])];
        }
      }
    }
    if (invariant)
    {
      this->SeparableAxis = axis;
    }
  }
  this->Rows.clear();
  this->Dx.clear();
  this->W.clear();
  const int a = this->SeparableAxis;
  for (int k = -n; k <= n; ++k)
  {
    for (int j = -n; j <= n; ++j)
    {
      if ((a == 2 && k != 0) || (a == 1 && j != 0))
      {
        continue;
      }
      const int begin = static_cast<int>(this->W.size());
      for (int i = -n; i <= n; ++i)
      {
        if (a == 0 && i != 0)
        {
          continue;
        }
        const float w = static_cast<float>(window[HanningWindowIndex(n, i, j, k)]);
        if (w > 0.0f)
        {
          this->Dx.push_back(i);
          this->W.push_back(w);
        }
      }
      const int end = static_cast<int>(this->W.size());
      if (end > begin)
      {
        this->Rows.push_back(Row{ j, k, begin, end });
      }
    }
  }
  // The sums of HanningAccumulate on a field of ones (box sums of 2n + 1 ones when separable).
  const float box = a >= 0 ? static_cast<float>(2 * n + 1) : 1.0f;
  float sum = 0.0f;
  for (const float w : this->W)
  {
    sum += w * box;
  }
  this->InteriorWeightSum = sum;
  for (auto& reach : this->Reach)
  {
    reach[0] = reach[1] = 0;
  }
  for (const Row& row : this->Rows)
  {
    const int offsets[3][2] = { { this->Dx[row.Begin], this->Dx[row.End - 1] }, { row.Dy, row.Dy },
      { row.Dz, row.Dz } };
    for (int b = 0; b < 3; ++b)
    {
      this->Reach[b][0] = std::min(this->Reach[b][0], offsets[b][0]);
      this->Reach[b][1] = std::max(this->Reach[b][1], offsets[b][1]);
    }
  }
  if (a >= 0)
  {
    this->Reach[a][0] = -n;
    this->Reach[a][1] = n;
  }
  static std::atomic<unsigned long long> built{ 0 };
  this->Id = ++built;
}

//------------------------------------------------------------------------------
// The sums of the box's rows of an 8 x 8 plane of a brick at once: one lane of eight floats per
// row, every tap's weight loaded once for the rows. Each voxel still
// adds the taps in the kernel's order, one IEEE multiplication and addition each, so the bits
// do not depend on the vector width (GCC's vector extensions; plain loops elsewhere).
#if defined(__GNUC__)
typedef float HanningLane __attribute__((vector_size(4 * HanningBrick)));
#endif

CONFOCAL_HANNING_CLONES
void HanningAccumulate(
  const HanningKernel& kernel, const float* s, const int b0[3], const int b1[3], float* out)
{
  const int n = kernel.N;
  const std::ptrdiff_t side = HanningBrick + 2 * n;
  const HanningKernel::Row* rows = kernel.Rows.data();
  const std::size_t rowCount = kernel.Rows.size();
  const int* dx = kernel.Dx.data();
  const float* w = kernel.W.data();
  for (int z = b0[2]; z < b1[2]; ++z)
  {
#if defined(__GNUC__)
    HanningLane a[HanningBrick] = {};
#else
    float a[HanningBrick][HanningBrick] = {};
#endif
    for (std::size_t r = 0; r < rowCount; ++r)
    {
      const float* row = s + ((z + n + rows[r].Dz) * side + (n + rows[r].Dy)) * side + n;
      for (int t = rows[r].Begin; t < rows[r].End; ++t)
      {
        const float wt = w[t];
        const float* q = row + dx[t] + b0[1] * side;
        for (int y = b0[1]; y < b1[1]; ++y, q += side) // (only the box's rows: sub-bricks)
        {
#if defined(__GNUC__)
          HanningLane v;
          std::memcpy(&v, q, sizeof(v));
          a[y] += wt * v;
#else
          for (int x = 0; x < HanningBrick; ++x)
          {
            a[y][x] += wt * q[x];
          }
#endif
        }
      }
    }
    for (int y = b0[1]; y < b1[1]; ++y)
    {
      float* o = out + (z * HanningBrick + y) * HanningBrick;
      for (int x = b0[0]; x < b1[0]; ++x)
      {
        o[x] = a[y][x];
      }
    }
  }
}

void HanningSumAlongAxis(int n, int axis, const float* s, float* sums)
{
  const std::ptrdiff_t side = HanningBrick + 2 * n;
  const std::ptrdiff_t stride[3] = { 1, side, side * side };
  int lo[3] = { 0, 0, 0 },
      hi[3] = { static_cast<int>(side), static_cast<int>(side), static_cast<int>(side) };
  lo[axis] = n;
  hi[axis] = n + HanningBrick;
  const std::ptrdiff_t step = stride[axis];
  for (int z = lo[2]; z < hi[2]; ++z)
  {
    for (int y = lo[1]; y < hi[1]; ++y)
    {
      const std::ptrdiff_t base = z * stride[2] + y * stride[1];
      for (int x = lo[0]; x < hi[0]; ++x)
      {
        const float* p = s + base + x;
        float sum = 0.0f;
        for (int k = -n; k <= n; ++k)
        {
          sum += p[k * step];
        }
        sums[base + x] = sum;
      }
    }
  }
}

//------------------------------------------------------------------------------
void HanningBrickFilter::Configure(const int dims[3], int n)
{
  this->N = n;
  std::copy(dims, dims + 3, this->Dims);
  const std::size_t side = static_cast<std::size_t>(HanningBrick + 2 * n);
  this->Field.resize(side * side * side);
  this->Ones.resize(side * side * side);
  this->Sums.resize(side * side * side);
  this->Wide.resize((side + 2) * (side + 2) * (side + 2));
  this->Accumulator.resize(HanningBrickVoxels);
}

void HanningBrickFilter::WeightSums(
  const HanningKernel& kernel, const int origin[3], const int b0[3], const int b1[3], float* sums)
{
  const int n = this->N, side = HanningBrick + 2 * n;
  // Inside when the taps' reach stays in the volume: every neighbour read is a one.
  bool inside = true;
  for (int a = 0; a < 3; ++a)
  {
    inside = inside && origin[a] + b0[a] + kernel.Reach[a][0] >= 0 &&
      origin[a] + b1[a] + kernel.Reach[a][1] <= this->Dims[a];
  }
  if (inside)
  {
    for (int z = b0[2]; z < b1[2]; ++z)
    {
      for (int y = b0[1]; y < b1[1]; ++y)
      {
        float* o = sums + (z * HanningBrick + y) * HanningBrick;
        std::fill(o + b0[0], o + b1[0], kernel.InteriorWeightSum);
      }
    }
    return;
  }
  // Near a face: the same sums over the indicator of the volume, which depend on the box and on
  // the points of the neighbourhood cube inside the volume only.
  int key[12];
  for (int a = 0; a < 3; ++a)
  {
    key[a] = b0[a];
    key[3 + a] = b1[a];
    key[6 + a] = std::min(std::max(n - origin[a], 0), side);
    key[9 + a] = std::min(std::max(this->Dims[a] - origin[a] + n, 0), side);
  }
  const auto box = [&](const float* from)
  {
    for (int z = b0[2]; z < b1[2]; ++z)
    {
      for (int y = b0[1]; y < b1[1]; ++y)
      {
        const int row = (z * HanningBrick + y) * HanningBrick;
        std::copy(from + row + b0[0], from + row + b1[0], sums + row + b0[0]);
      }
    }
  };
  for (const CachedSums& cached : this->SumsCache)
  {
    if (cached.Kernel == kernel.Id && std::equal(key, key + 12, cached.Key))
    {
      box(cached.Sums);
      return;
    }
  }
  // (only the part of the cube the kernel reads)
  float* field = this->Ones.data();
  for (int z = n + kernel.Reach[2][0]; z < n + HanningBrick + kernel.Reach[2][1]; ++z)
  {
    for (int y = n + kernel.Reach[1][0]; y < n + HanningBrick + kernel.Reach[1][1]; ++y)
    {
      const bool row = z >= key[8] && z < key[11] && y >= key[7] && y < key[10];
      float* o = field + (static_cast<std::ptrdiff_t>(z) * side + y) * side;
      for (int x = n + kernel.Reach[0][0]; x < n + HanningBrick + kernel.Reach[0][1]; ++x)
      {
        o[x] = row && x >= key[6] && x < key[9] ? 1.0f : 0.0f;
      }
    }
  }
  const float* s = field;
  if (kernel.SeparableAxis >= 0)
  {
    HanningSumAlongAxis(n, kernel.SeparableAxis, s, this->Sums.data());
    s = this->Sums.data();
  }
  HanningAccumulate(kernel, s, b0, b1, this->Accumulator.data());
  box(this->Accumulator.data());
  constexpr std::size_t cacheSize = 64; // a few kernels' worth of faces, edges and corners
  if (this->SumsCache.size() >= cacheSize)
  {
    this->SumsCache.clear();
  }
  this->SumsCache.emplace_back();
  CachedSums& cached = this->SumsCache.back();
  cached.Kernel = kernel.Id;
  std::copy(key, key + 12, cached.Key);
  std::copy(this->Accumulator.data(), this->Accumulator.data() + HanningBrickVoxels, cached.Sums);
}

void HanningBrickFilter::GradientField(int axis, const int origin[3])
{
  const int n = this->N, side = HanningBrick + 2 * n, wide = side + 2;
  const int count = this->Dims[axis];
  const std::ptrdiff_t wideStride[3] = { 1, wide, static_cast<std::ptrdiff_t>(wide) * wide };
  const std::ptrdiff_t s = wideStride[axis];
  const float* f = this->Wide.data();
  float* g = this->Field.data();
  // The x range of voxels inside the volume (the same for every row).
  const int x0 = std::min(std::max(n - origin[0], 0), side);
  const int x1 = std::max(std::min(this->Dims[0] - origin[0] + n, side), x0);
  for (int z = 0; z < side; ++z)
  {
    const int Z = origin[2] - n + z;
    for (int y = 0; y < side; ++y, g += side)
    {
      const int Y = origin[1] - n + y;
      if (count < 2 || Z < 0 || Z >= this->Dims[2] || Y < 0 || Y >= this->Dims[1])
      {
        std::fill(g, g + side, 0.0f);
        continue;
      }
      std::fill(g, g + x0, 0.0f);
      std::fill(g + x1, g + side, 0.0f);
      const float* row = f + (z + 1) * wideStride[2] + (y + 1) * wideStride[1] + 1;
      const int Q = axis == 1 ? Y : Z; // the row's coordinate along y or z
      if (axis != 0 && Q > 0 && Q < count - 1)
      {
        for (int x = x0; x < x1; ++x) // central differences along y or z
        {
          g[x] = (row[x + s] - row[x - s]) * 0.5f;
        }
        continue;
      }
      // Eq. 13 as confocal::rendering::VoxelGradient: central differences, one-sided on the faces.
      for (int x = x0; x < x1; ++x)
      {
        const int at = axis == 0 ? origin[0] - n + x : Q;
        const int lo = std::max(at - 1, 0), hi = std::min(at + 1, count - 1);
        const float difference = row[x + (hi - at) * s] - row[x + (lo - at) * s];
        g[x] = hi - lo == 2 ? difference * 0.5f : difference;
      }
    }
  }
}

void HanningBrickFilter::Finish(const HanningKernel& kernel, const float* field, const int b0[3],
  const int b1[3], const float* sums, float lo, float hi, float* out)
{
  const int n = this->N;
  const std::ptrdiff_t side = HanningBrick + 2 * n;
  const float* s = field;
  if (kernel.SeparableAxis >= 0)
  {
    HanningSumAlongAxis(n, kernel.SeparableAxis, field, this->Sums.data());
    s = this->Sums.data();
  }
  HanningAccumulate(kernel, s, b0, b1, this->Accumulator.data());
  const float* acc = this->Accumulator.data();
  for (int z = b0[2]; z < b1[2]; ++z)
  {
    for (int y = b0[1]; y < b1[1]; ++y)
    {
      const int row = (z * HanningBrick + y) * HanningBrick;
      const float* centre = field + ((z + n) * side + (y + n)) * side + n;
      for (int x = b0[0]; x < b1[0]; ++x)
      {
        const float w = sums[row + x];
        const float v = w > 0.0f ? acc[row + x] / w : centre[x];
        out[row + x] = std::min(std::max(v, lo), hi);
      }
    }
  }
}

} // namespace confocal::filters

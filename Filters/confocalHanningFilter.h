/**
 * @file confocalHanningFilter.h
 * @brief The paper's neighbourhood filter (§3.2, eq. 14-16) for one line direction: Hanning
 * weights of the (2n+1)^3 neighbours of a voxel by their distance from the line through it, and
 * the weighted mean of a field over them, brick by brick.
 *
 * Definitions (docs/hanning.md):
 * - P a voxel, V = P + o a neighbour, o in [-n, n]^3 (index offsets), v = m o the vector from P
 *   to V in the space the distances are measured in, p the line direction in that space:
 *   d_V = |p x v| / |p| (eq. 14), c_V = 1/2 (1 + cos(pi d_V / r)) if d_V < r, else 0 (eq. 15),
 *   r the activity radius in the units of that space. HanningMetric gives m and p for the two
 *   units (HanningUnits): physical distances (m = M = D diag(spacing), the index-to-world matrix,
 *   p the world direction, r in world units) or distances between voxel indices (m = identity,
 *   p = M^-1 p_world, r in voxels: eq. 14 applied to the indices literally).
 * - The filtered field at P is sum_V c_V f(V) / sum_V c_V (eq. 16) over the neighbours inside
 *   the volume: the neighbourhood is clipped at the volume's faces and the weights renormalised.
 * - The centre has d = 0, so the weight sum is >= 1 whenever r > 0; with r = 0 every weight
 *   vanishes and the result is defined as the voxel's own value (the limit r -> 0).
 *
 * The weights depend on the direction only, so for a fixed direction the filter is a
 * convolution (with renormalisation at the faces). HanningBrickFilter computes it on bricks of
 * 8^3 voxels: the field is gathered on the brick's neighbourhood (side 8 + 2n, zero outside the
 * volume), and every voxel sums the kernel's non-zero taps in one fixed order, vectorised along
 * x. When the weights do not change along an axis (a line parallel to it) the sum is separable:
 * box sums of 2n + 1 voxels along that axis, then the taps of the perpendicular plane. A voxel's
 * result depends on nothing but the volume, the kernel and its position, so any brick order,
 * any split into threads and any caller (vtkHanningLineFilter, the ray caster's fast path) give
 * the same bits. VTK-free.
 */
#ifndef confocalHanningFilter_h
#define confocalHanningFilter_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace confocal::filters
{

/// The largest neighbourhood size n: (2n + 1)^3 = 4913 neighbours.
constexpr int HanningMaximumSize = 8;
/// The filter computes bricks of HanningBrick^3 voxels (the ray caster's block size).
constexpr int HanningBrick = 8;
constexpr int HanningBrickVoxels = HanningBrick * HanningBrick * HanningBrick;

/// The units of eq. 14's distances and of the activity radius r_max.
enum class HanningUnits : int
{
  Physical = 0, ///< world distances (a neighbour one slice away is s_z away), r in world units
  Voxel = 1     ///< distances between voxel indices (one slice away is 1 away), r in voxels
};

/**
 * The space eq. 14 measures distances in: the neighbour at index offset o is at v = Matrix o,
 * and a line of world direction p has the direction FromWorld p = Matrix M^-1 p there (M the
 * index-to-world matrix). Physical: Matrix = M, FromWorld = identity. Voxel: Matrix = identity,
 * FromWorld = M^-1. Stretch bounds how much FromWorld can widen angles: two world directions
 * an angle a apart are at most Stretch * a apart in the metric space (the condition number of
 * FromWorld, s_max / s_min for an axis-aligned anisotropic stack; 1 for Physical).
 */
struct HanningMetric
{
  double Matrix[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double FromWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double Stretch = 1.0;

  /// The metric of `units` for the index-to-world matrix m and its inverse.
  static HanningMetric Make(
    HanningUnits units, const double indexToWorld[3][3], const double worldToIndex[3][3]);
  /// A world direction in the metric space.
  void Direction(const double p[3], double q[3]) const;
};

/// Eq. 15: the Hanning window at distance d for the activity radius r (0 for d >= r).
double HanningWeight(double d, double r);

/// Eq. 14: the distance of the neighbour at index offset (i, j, k) from the line through the
/// centre with direction p (world, non-zero), for the index-to-world matrix m (v = m o).
double HanningDistance(const double p[3], const double m[3][3], int i, int j, int k);

/// Index of the offset (i, j, k) in a window of size n.
inline int HanningWindowIndex(int n, int i, int j, int k)
{
  const int s = 2 * n + 1;
  return ((k + n) * s + j + n) * s + i + n;
}

/// Eq. 14-15 for every neighbour: w[HanningWindowIndex(n, i, j, k)], (2n + 1)^3 values, for the
/// line direction p and the offsets' vectors v = m o in one space, radius in its units. The
/// exact path's weights (double).
void HanningWindow(int n, double radius, const double p[3], const double m[3][3], double* w);

/// The same for a world direction p in the space of `metric` (radius in the metric's units).
void HanningWindow(int n, double radius, const HanningMetric& metric, const double p[3], double* w);

/**
 * A worst-case bound on |F_u - F_p| / (value range) when a window is built for the direction u
 * instead of the true direction p, with angle(u, p) <= angle (radians), at a voxel whose
 * neighbourhood is not clipped. F_u - F_p = sum_o (c_o(u) - c_o(p)) (f_o - F_u) / sum_o c_o(u)
 * and |f_o - F_u| <= the value range; a neighbour at distance |v_o| from the centre is at
 * d = |v_o| sin(a_o) from the line, and turning the line by at most `angle` keeps a_o within
 * [a_o - angle, a_o + angle], so |c_o(u) - c_o(p)| <= the largest change of the (monotone)
 * window over that range of distances. The bound is the sum of these changes over sum_o c_o(u).
 */
double HanningDirectionErrorBound(
  int n, double radius, const double u[3], const double m[3][3], double angle);

/// The same for a world direction u and a world angle, in the space of `metric` (the angle
/// widened by its Stretch).
double HanningDirectionErrorBound(
  int n, double radius, const HanningMetric& metric, const double u[3], double angle);

/// HanningWindow and HanningDirectionErrorBound of a world direction and angle in the space of
/// `metric` in one pass (the fast path's kernels in central projection): fills w, returns the
/// bound (0 when angle is 0).
double HanningWindowAndBound(
  int n, double radius, const HanningMetric& metric, const double p[3], double angle, double* w);

/**
 * The fast path's form of a window: its non-zero weights as float taps in rows of constant
 * (j, k) offset, in the order of the sums (k, then j, then i ascending). When the weights do not
 * change along an axis (a line parallel to it), SeparableAxis is that axis and the taps are
 * those of the plane through the centre perpendicular to it, to be applied to sums of 2n + 1
 * voxels along it (mathematically the same sum, fewer operations).
 */
class HanningKernel
{
public:
  struct Row
  {
    int Dy, Dz;     ///< the row's offset
    int Begin, End; ///< its taps [Begin, End)
  };

  void Build(int n, const double* window);

  int N = 0;
  int SeparableAxis = -1;
  std::vector<Row> Rows;
  std::vector<int> Dx;
  std::vector<float> W;
  /// The weight sum of a neighbourhood inside the volume, in the arithmetic of the sums.
  float InteriorWeightSum = 0.0f;
  /// The offsets the sums read along each axis, [Reach[a][0], Reach[a][1]] within [-n, n] (the
  /// centre included; the separable axis' box sums all of [-n, n]): of a brick's neighbourhood
  /// cube only the brick grown by these is read. A line oblique to anisotropic voxels reaches
  /// one slice on either side where the cube has n.
  int Reach[3][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 } };
  /// Tells kernels apart (every Build gives a new one): the key of the cached weight sums.
  unsigned long long Id = 0;
};

/// out[(z * 8 + y) * 8 + x] = sum over the taps of w_t s(P + o_t) for the voxels (x, y, z) of
/// the box [b0, b1) of a brick; s is the field on the brick's neighbourhood cube (side 8 + 2n,
/// origin at the brick's origin - n), or for a separable kernel its sums along the axis.
void HanningAccumulate(
  const HanningKernel& kernel, const float* s, const int b0[3], const int b1[3], float* out);

/// The sums of 2n + 1 voxels along `axis` of a field on a cube of side 8 + 2n, for the points of
/// the cube whose coordinate along the axis is in [n, n + 8) (the others are left as they are).
void HanningSumAlongAxis(int n, int axis, const float* s, float* sums);

/// How a raw voxel value becomes the filtered field. The normalised map is the ray caster's
/// (confocal::rendering::ValueScale): v = clamp((raw - Low) Scale, 0, 1), NaN read as 0; the raw
/// map keeps the value (NaN read as 0).
struct HanningValueMap
{
  float Low = 0.0f;
  float Scale = 1.0f;
  bool Normalise = false;

  /// [low, high] -> [0, 1], exactly as confocal::rendering::ValueScale::FromRange.
  static HanningValueMap FromRange(double low, double high)
  {
    HanningValueMap m;
    m.Normalise = true;
    m.Low = static_cast<float>(low);
    const double width = high - low;
    m.Scale =
      width > 0.0 && std::isfinite(width) ? static_cast<float>(1.0 / width) : 3.40282347e38f;
    return m;
  }
  float operator()(float raw) const
  {
    if (!this->Normalise)
    {
      return raw == raw ? raw : 0.0f;
    }
    float v = (raw - this->Low) * this->Scale;
    v = v > 0.0f ? v : 0.0f; // also maps NaN to 0
    return v < 1.0f ? v : 1.0f;
  }
};

/// A typed volume in place: element strides Inc (Inc[0] = number of channels).
template <typename T>
struct HanningSource
{
  const T* Data = nullptr;
  int Dims[3] = { 1, 1, 1 };
  std::ptrdiff_t Inc[3] = { 1, 1, 1 };
};

/**
 * Eq. 16 on bricks, with the workspace of one thread. For a brick whose first voxel is `origin`
 * and a box [b0, b1) in it (brick coordinates, within [0, 8]):
 * - WeightSums: the denominators sum_V c_V (the neighbourhood clipped to the volume);
 * - Values: the weighted mean of a channel's mapped values (Map: float(float raw), e.g.
 *   HanningValueMap or the ray caster's ValueScale), clamped to [lo, hi] (rounding could step
 *   just outside the values' range); a zero weight sum gives the voxel's own value;
 * - Gradient: the weighted mean of the neighbours' eq. 13 gradients along `axis` (value per
 *   index step: central differences, one-sided on the faces, 0 along an axis of one voxel), the
 *   normal of eq. 16 component by component.
 * Outputs are brick-local, out[(z * 8 + y) * 8 + x]; voxels outside the box are not written.
 */
class HanningBrickFilter
{
public:
  void Configure(const int dims[3], int n);

  void WeightSums(const HanningKernel& kernel, const int origin[3], const int b0[3],
    const int b1[3], float* sums);

  template <typename T, class Map>
  void Values(const HanningSource<T>& volume, int c, const Map& map, const HanningKernel& kernel,
    const int origin[3], const int b0[3], const int b1[3], const float* sums, float lo, float hi,
    float* out)
  {
    this->GatherValues(volume, c, map, origin, kernel.Reach);
    this->FinishValues(kernel, b0, b1, sums, lo, hi, out);
  }

  template <typename T, class Map>
  void Gradient(const HanningSource<T>& volume, int c, const Map& map, const HanningKernel& kernel,
    int axis, const int origin[3], const int b0[3], const int b1[3], const float* sums, float* out)
  {
    this->GatherGradient(volume, c, map, axis, origin);
    this->FinishGradient(kernel, b0, b1, sums, out);
  }

  ///@{
  /// Values and Gradient in two steps, for boxes of one brick with kernels of their own (central
  /// projection): the Gather step reads the brick's neighbourhood once (the part of it within
  /// `reach`, HanningKernel::Reach or the union of the boxes' kernels' reaches), then each box's
  /// Finish step filters it with the box's kernel. WeightSums may be called in between.
  template <typename T, class Map>
  void GatherValues(const HanningSource<T>& volume, int c, const Map& map, const int origin[3],
    const int reach[3][2])
  {
    const int n = this->N, side = HanningBrick + 2 * n;
    const int lower[3] = { origin[0] - n, origin[1] - n, origin[2] - n };
    int first[3], count[3];
    for (int a = 0; a < 3; ++a)
    {
      first[a] = n + reach[a][0];
      count[a] = HanningBrick + reach[a][1] - reach[a][0];
    }
    Gather(volume, c, map, lower, side, first, count, this->Field.data());
  }
  void FinishValues(const HanningKernel& kernel, const int b0[3], const int b1[3],
    const float* sums, float lo, float hi, float* out)
  {
    this->Finish(kernel, this->Field.data(), b0, b1, sums, lo, hi, out);
  }
  template <typename T, class Map>
  void GatherGradient(
    const HanningSource<T>& volume, int c, const Map& map, int axis, const int origin[3])
  {
    const int n = this->N, side = HanningBrick + 2 * n, wide = side + 2;
    const int lower[3] = { origin[0] - n - 1, origin[1] - n - 1, origin[2] - n - 1 };
    const int first[3] = { 0, 0, 0 }, count[3] = { wide, wide, wide };
    Gather(volume, c, map, lower, wide, first, count, this->Wide.data());
    this->GradientField(axis, origin);
  }
  void FinishGradient(
    const HanningKernel& kernel, const int b0[3], const int b1[3], const float* sums, float* out)
  {
    const float infinity = std::numeric_limits<float>::infinity();
    this->Finish(kernel, this->Field.data(), b0, b1, sums, -infinity, infinity, out);
  }
  ///@}

  /// Channel c of the cube [lower, lower + side)^3 through `map`, zero outside the volume, at
  /// the points [first, first + count) of the cube (the others are left as they are).
  template <typename T, class Map>
  static void Gather(const HanningSource<T>& volume, int c, const Map& map, const int lower[3],
    int side, const int first[3], const int count[3], float* out)
  {
    const int* dims = volume.Dims;
    const int begin = first[0], end = first[0] + count[0];
    const int x0 = std::min(std::max(-lower[0], begin), end);
    const int x1 = std::max(std::min(dims[0] - lower[0], end), x0);
    // 8-bit voxels: the map of all 256 values once (the same floats, fewer operations).
    constexpr bool bytes = sizeof(T) == 1 && std::is_integral<T>::value;
    float table[bytes ? 256 : 1];
    if constexpr (bytes)
    {
      for (int v = 0; v < 256; ++v)
      {
        table[v] = map(static_cast<float>(static_cast<T>(v)));
      }
    }
    const std::ptrdiff_t inc = volume.Inc[0];
    for (int z = first[2]; z < first[2] + count[2]; ++z)
    {
      const int Z = lower[2] + z;
      for (int y = first[1]; y < first[1] + count[1]; ++y)
      {
        const int Y = lower[1] + y;
        float* o = out + (static_cast<std::ptrdiff_t>(z) * side + y) * side;
        if (Z < 0 || Z >= dims[2] || Y < 0 || Y >= dims[1])
        {
          std::fill(o + begin, o + end, 0.0f);
          continue;
        }
        const T* row = volume.Data + Y * volume.Inc[1] + Z * volume.Inc[2] + c;
        std::fill(o + begin, o + x0, 0.0f);
        // (a stride known at compile time for one and two channels: the loop is vectorised)
        const auto convert = [&](auto stride)
        {
          const std::ptrdiff_t step = decltype(stride)::value ? decltype(stride)::value : inc;
          for (int x = x0; x < x1; ++x)
          {
            if constexpr (bytes)
            {
              o[x] = table[static_cast<unsigned char>(row[(lower[0] + x) * step])];
            }
            else
            {
              o[x] = map(static_cast<float>(row[(lower[0] + x) * step]));
            }
          }
        };
        if (inc == 1)
        {
          convert(std::integral_constant<std::ptrdiff_t, 1>());
        }
        else if (inc == 2)
        {
          convert(std::integral_constant<std::ptrdiff_t, 2>());
        }
        else
        {
          convert(std::integral_constant<std::ptrdiff_t, 0>());
        }
        std::fill(o + x1, o + end, 0.0f);
      }
    }
  }

private:
  void GradientField(int axis, const int origin[3]);
  void Finish(const HanningKernel& kernel, const float* field, const int b0[3], const int b1[3],
    const float* sums, float lo, float hi, float* out);

  int N = 0;
  int Dims[3] = { 1, 1, 1 };
  std::vector<float> Field; ///< side^3: the field on the neighbourhood cube
  std::vector<float> Ones;  ///< side^3: WeightSums' indicator of the volume
  std::vector<float> Wide;  ///< (side + 2)^3: values for the gradient field
  std::vector<float> Sums;  ///< side^3: sums along the separable axis
  std::vector<float> Accumulator;
  /// WeightSums of bricks near a face, by kernel and by how the faces clip the neighbourhood:
  /// the bricks along a face share them (the same bits as computing them again).
  struct CachedSums
  {
    unsigned long long Kernel;
    int Key[12]; ///< b0, b1, and per axis the cube's points inside the volume
    float Sums[HanningBrickVoxels];
  };
  std::vector<CachedSums> SumsCache;
};

} // namespace confocal::filters

#endif

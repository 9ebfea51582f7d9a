/**
 * @file confocalVoxelTraversal.h
 * @brief The three ways a ray visits a volume: 3D Bresenham (§3.1, eq. 8-10), the exact voxel
 * walk (the paper's "intersection algorithm", Amanatides-Woo) and uniform trilinear samples.
 *
 * All three work in continuous index space (voxel i covers [i - 1/2, i + 1/2]) on a ray already
 * clipped to the volume box, IndexRay: the point where it enters (Entry, index space), its
 * direction (index change per unit of world length) and the world distances T0 < T1 from the
 * ray's start where it enters and leaves. Every length handed out is a world length, so
 * anisotropic spacing is respected.
 *
 * Each traversal calls a visitor for its samples in front-to-back order:
 *   bool Visit(const VoxelSample& or const PointSample&)  -- false ends the ray;
 *   bool CanSkipBlock(int block)  -- asked once when the walk enters a block of the block
 *     layout (when one is given); true means no sample of the block can change the pixel, and
 *     the walk jumps to the first sample outside the block. The jump lands exactly where the
 *     unskipped walk would be (it is computed in closed form and then verified sample by sample
 *     with the same formulas that generate the samples), so skipping changes nothing;
 *   int SkipReach(int block)  -- asked when the walk enters a skippable block: r > 0 says
 *     that every block within r blocks of it along each axis can be skipped too, and the walk
 *     jumps past that cube of (2r + 1)^3 blocks at once;
 *   bool CanSkipRegion(int region)  -- else, when the layout has regions, asked once per region
 *     of blocks the walk enters, at its first skippable block; true must imply CanSkipBlock()
 *     of every block of the region, and the walk then jumps past the whole region at once.
 *   (Most of a ray is often empty space: one jump instead of one per block.)
 * Visitors are templates: no virtual call or std::function per sample. VTK-free.
 */
#ifndef confocalVoxelTraversal_h
#define confocalVoxelTraversal_h

#include "confocalRayBox.h"
#include "confocalVec3.h"
#include "confocalVolumeSampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace confocal::rendering
{

/// A ray clipped to the volume box, in index space (see the file comment).
struct IndexRay
{
  Vec3 Entry;     ///< index-space point at T0
  Vec3 Direction; ///< index change per unit of world length along the ray
  double T0 = 0.0;
  double T1 = 0.0;
  /// When the data is a piece of a larger volume (Piece): where the ray starts (index space,
  /// t = 0) and the part [WholeT0, WholeT1] of it inside the whole volume.
  bool Piece = false;
  Vec3 Origin;
  double WholeT0 = 0.0;
  double WholeT1 = 0.0;
};

/// A sample that is one voxel (Bresenham and exact traversals).
struct VoxelSample
{
  int Index[3];
  double Length;   ///< the world length of ray the sample stands for
  double Distance; ///< world distance from the ray's start to the sample (see each traversal)
};

/// A sample at a point (trilinear traversal), with its interpolation cell (see LocateCell),
/// which the traversal needs for block skipping and the evaluator for the sample.
struct PointSample
{
  double Position[3]; ///< continuous index
  double Length;
  double Distance;
  TrilinearCell Cell;
};

/// Blocks of (1 << Shift)^3 voxels for empty-space skipping: voxel i is in block i >> Shift;
/// and, when RegionShift > 0, regions of (1 << RegionShift)^3 blocks: block b is in region
/// b >> RegionShift.
struct BlockLayout
{
  int Shift = 3;
  int Dims[3] = { 1, 1, 1 };
  int RegionShift = 0;
  int RegionDims[3] = { 1, 1, 1 };

  int Index(const int b[3]) const { return b[0] + this->Dims[0] * (b[1] + this->Dims[1] * b[2]); }
  int RegionIndex(const int r[3]) const
  {
    return r[0] + this->RegionDims[0] * (r[1] + this->RegionDims[1] * r[2]);
  }
  /// Gives the layout regions of (1 << regionShift)^3 blocks (0: none).
  void SetRegions(int regionShift)
  {
    this->RegionShift = regionShift;
    for (int a = 0; a < 3; ++a)
    {
      this->RegionDims[a] = ((this->Dims[a] - 1) >> regionShift) + 1;
    }
  }
};

/// A box of whole blocks a walk jumps past: voxels (cells for trilinear samples) Lo[a] <= i <
/// End[a], not clipped to the volume (each walk clips as its samples do).
struct SkipBox
{
  int Lo[3];
  int End[3];
  bool Contains(const int ijk[3]) const
  {
    return ijk[0] >= this->Lo[0] && ijk[0] < this->End[0] && ijk[1] >= this->Lo[1] &&
      ijk[1] < this->End[1] && ijk[2] >= this->Lo[2] && ijk[2] < this->End[2];
  }
};

/**
 * Whether a walk of the ray can visit a voxel (a cell for trilinear samples) of the box: false
 * means that every sample of the ray is outside it. Conservative by a voxel and more on each
 * side, which covers the half-voxel of a voxel's extent, the Bresenham line's distance from the
 * ray (within one voxel, with its clamped ends), a cell's extent and the rounding of the test.
 * For a piece, the whole ray's part in the whole volume counts too (the walks of pieces follow
 * the whole ray).
 */
inline bool RayMayMeetBox(const IndexRay& ray, const SkipBox& box)
{
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    if (box.End[a] <= box.Lo[a])
    {
      return false;
    }
    lo[a] = box.Lo[a] - 2.0;
    hi[a] = box.End[a] + 1.5;
  }
  double t0 = ray.T0, t1 = ray.T1;
  if (ray.Piece)
  {
    t0 = std::min(t0, ray.WholeT0);
    t1 = std::max(t1, ray.WholeT1);
  }
  const Vec3 origin = ray.Entry - ray.T0 * ray.Direction;
  return ClipRayToBox(origin.V, ray.Direction.V, lo, hi, t0, t1);
}

/**
 * Asked when a walk enters a skippable block `block` at b (block coordinates): the box to jump
 * past. The cube of blocks around b that the visitor says are all skippable
 * (SkipReach(block) > 0: that many blocks on each side), or else b's region when it was not
 * asked before and can be skipped, or else the block itself.
 */
template <class Visitor>
SkipBox SkippedBox(
  Visitor& visitor, const BlockLayout& blocks, int block, const int b[3], int& lastRegion)
{
  int first[3] = { b[0], b[1], b[2] }, last[3] = { b[0], b[1], b[2] };
  if (const int reach = visitor.SkipReach(block))
  {
    for (int a = 0; a < 3; ++a)
    {
      first[a] = std::max(b[a] - reach, 0);
      last[a] = std::min(b[a] + reach, blocks.Dims[a] - 1);
    }
  }
  else if (blocks.RegionShift > 0)
  {
    const int r[3] = { b[0] >> blocks.RegionShift, b[1] >> blocks.RegionShift,
      b[2] >> blocks.RegionShift };
    const int region = blocks.RegionIndex(r);
    if (region != lastRegion)
    {
      lastRegion = region;
      if (visitor.CanSkipRegion(region))
      {
        for (int a = 0; a < 3; ++a)
        {
          first[a] = r[a] << blocks.RegionShift;
          last[a] = std::min(((r[a] + 1) << blocks.RegionShift) - 1, blocks.Dims[a] - 1);
        }
      }
    }
  }
  SkipBox box;
  for (int a = 0; a < 3; ++a)
  {
    box.Lo[a] = first[a] << blocks.Shift;
    box.End[a] = (last[a] + 1) << blocks.Shift;
  }
  return box;
}

/**
 * 3D Bresenham, the paper's generalisation (§3.1): the driving axis a is the one along which
 * the ray moves fastest; the walk takes one integer step along it per sample, from the voxel
 * where the ray enters to the voxel where it leaves, and two 2D Bresenham error terms, in the
 * coordinate planes (a, b) and (a, c) (the projections p_ab, p_ac of eq. 10), decide the minor
 * coordinates. The error terms are fixed-point integers (FractionBits bits), which makes the
 * walk exact integer arithmetic: the minor coordinate at step k is, in closed form,
 *   y_k = floor(y_0 + k m + 1/2), with y_0 the ray's y on the plane of the first driving voxel
 *   centre and m = D_b / |D_a| (|m| <= 1), clamped to the volume,
 * so the visited voxels form a 26-connected line within 1/2 voxel of the true ray (up to the
 * clamp at the first and last step, where the ray may be outside the voxel-centre planes).
 * Every visited voxel is a sample of length L / n (L = T1 - T0, n the number of steps); its
 * Distance is where the ray crosses the voxel's centre plane along a (clamped to [T0, T1]).
 */
class BresenhamTraversal
{
public:
  static constexpr int FractionBits = 40;

  /**
   * A piece of a larger volume (VolumeGeometry::SetPiece): the whole volume's box and this
   * piece's own box (index space, lo and hi per axis, points +/- 1/2). Setup() then takes the
   * whole ray and Walk() visits the whole ray's voxels that are this piece's own: the voxels
   * and sample lengths of the whole volume's walk, wherever the piece is cut. Call before Setup.
   */
  void SetPiece(const double whole[6], const double own[6])
  {
    this->Piece = true;
    for (int a = 0; a < 3; ++a)
    {
      this->ClampLo[a] = static_cast<int>(std::lround(whole[2 * a] + 0.5));
      this->ClampHi[a] = static_cast<int>(std::lround(whole[2 * a + 1] - 0.5));
      this->OwnLo[a] = static_cast<int>(std::lround(own[2 * a] + 0.5));
      this->OwnHi[a] = static_cast<int>(std::lround(own[2 * a + 1] - 0.5));
    }
  }

  void Setup(const IndexRay& ray, const int dims[3])
  {
    const Vec3& d = ray.Direction;
    this->A = 0;
    for (int axis = 1; axis < 3; ++axis)
    {
      if (std::abs(d[axis]) > std::abs(d[this->A]))
      {
        this->A = axis;
      }
    }
    const int a = this->A;
    this->Minor[0] = (a + 1) % 3;
    this->Minor[1] = (a + 2) % 3;
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Dims[axis] = dims[axis];
      if (!this->Piece)
      {
        this->ClampLo[axis] = 0;
        this->ClampHi[axis] = dims[axis] - 1;
      }
    }
    this->SA = d[a] > 0.0 ? 1 : -1;
    const double exitA = ray.Entry[a] + (ray.T1 - ray.T0) * d[a];
    // The voxel the ray is in just after entering and just before leaving (voxel i covers
    // [i - 1/2, i + 1/2]; which side of a boundary counts depends on the direction).
    int first = this->SA > 0 ? static_cast<int>(std::floor(ray.Entry[a] + 0.5))
                             : static_cast<int>(std::ceil(ray.Entry[a] - 0.5));
    int last = this->SA > 0 ? static_cast<int>(std::ceil(exitA - 0.5))
                            : static_cast<int>(std::floor(exitA + 0.5));
    first = std::min(std::max(first, this->ClampLo[a]), this->ClampHi[a]);
    last = std::min(std::max(last, this->ClampLo[a]), this->ClampHi[a]);
    this->First = first;
    this->Steps = std::max<std::int64_t>(1, this->SA * (last - first) + 1);
    constexpr double one = static_cast<double>(std::int64_t(1) << FractionBits);
    for (int m = 0; m < 2; ++m)
    {
      const int b = this->Minor[m];
      const double y0 = ray.Entry[b] + (first - ray.Entry[a]) * (d[b] / d[a]);
      this->Y0[m] = std::llround(y0 * one) + (std::int64_t(1) << (FractionBits - 1));
      this->M[m] = std::llround(d[b] / std::abs(d[a]) * one);
    }
    this->T0 = ray.T0;
    this->T1 = ray.T1;
    this->EntryA = ray.Entry[a];
    this->InverseDA = 1.0 / d[a];
    this->Length = (ray.T1 - ray.T0) / static_cast<double>(this->Steps);
  }

  std::int64_t GetSteps() const { return this->Steps; }
  int GetDrivingAxis() const { return this->A; }
  /// L / n: the world length of every sample.
  double GetSampleLength() const { return this->Length; }

  /// The voxel of step k (closed form).
  void Voxel(std::int64_t k, int ijk[3]) const
  {
    ijk[this->A] = this->First + this->SA * static_cast<int>(k);
    for (int m = 0; m < 2; ++m)
    {
      ijk[this->Minor[m]] = this->MinorIndex(m, this->Y0[m] + k * this->M[m]);
    }
  }

  double Distance(std::int64_t k) const
  {
    const double t =
      this->T0 + (this->First + this->SA * static_cast<double>(k) - this->EntryA) * this->InverseDA;
    return std::min(std::max(t, this->T0), this->T1);
  }

  template <class Visitor>
  void Walk(Visitor& visitor, const BlockLayout* blocks) const
  {
    // Two loops: the test of a piece's own voxels, in the loop of a whole volume, cost 20 % of
    // an unfiltered Bresenham rendering (BenchmarkHanning's n0 rows).
    if (this->Piece)
    {
      this->WalkVoxels<true>(visitor, blocks);
    }
    else
    {
      this->WalkVoxels<false>(visitor, blocks);
    }
  }

private:
  template <bool OfAPiece, class Visitor>
  void WalkVoxels(Visitor& visitor, const BlockLayout* blocks) const
  {
    VoxelSample sample;
    sample.Length = this->Length;
    std::int64_t y[2] = { this->Y0[0], this->Y0[1] }; // fixed point: y * 2^F + error term
    // The block of a voxel from its three indices as computed (not read back from sample.Index,
    // whose stores at run-time positions the load could not be forwarded from).
    int shift = 0, strideA = 0, strideB = 0, strideC = 0;
    if (blocks)
    {
      const int stride[3] = { 1, blocks->Dims[0], blocks->Dims[0] * blocks->Dims[1] };
      shift = blocks->Shift;
      strideA = stride[this->A];
      strideB = stride[this->Minor[0]];
      strideC = stride[this->Minor[1]];
    }
    int lastBlock = -1, lastRegion = -1;
    for (std::int64_t k = 0; k < this->Steps;)
    {
      const int ia = this->First + this->SA * static_cast<int>(k);
      const int ib = this->MinorIndex(0, y[0]);
      const int ic = this->MinorIndex(1, y[1]);
      // Stored at fixed positions (selects: A, Minor[0], Minor[1] are a permutation of the
      // axes), so that the evaluators' loads of the indices are forwarded from these stores:
      // stored at run-time positions, a read of two of them at once stalled the fast Hanning
      // path's read at the ray's point.
      int* ijk = sample.Index;
      ijk[0] = this->A == 0 ? ia : this->Minor[0] == 0 ? ib : ic;
      ijk[1] = this->A == 1 ? ia : this->Minor[0] == 1 ? ib : ic;
      ijk[2] = this->A == 2 ? ia : this->Minor[0] == 2 ? ib : ic;
      // Another piece's voxel is outside this piece's block layout: step over it first.
      if (OfAPiece && !this->Own(ijk))
      {
        ++k;
        y[0] += this->M[0];
        y[1] += this->M[1];
        continue;
      }
      if (blocks)
      {
        const int block =
          (ia >> shift) * strideA + (ib >> shift) * strideB + (ic >> shift) * strideC;
        if (block != lastBlock)
        {
          lastBlock = block;
          if (visitor.CanSkipBlock(block))
          {
            int b[3];
            b[this->A] = ia >> shift;
            b[this->Minor[0]] = ib >> shift;
            b[this->Minor[1]] = ic >> shift;
            k = this->ExitStep(k, SkippedBox(visitor, *blocks, block, b, lastRegion));
            y[0] = this->Y0[0] + k * this->M[0];
            y[1] = this->Y0[1] + k * this->M[1];
            continue;
          }
        }
      }
      sample.Distance = this->Distance(k);
      if (!visitor.Visit(sample))
      {
        return;
      }
      ++k;
      y[0] += this->M[0];
      y[1] += this->M[1];
    }
  }

  int MinorIndex(int m, std::int64_t fixedPoint) const
  {
    // Arithmetic shift: floor division by 2^F, also for negative values.
    const std::int64_t v = fixedPoint >> FractionBits;
    const int axis = this->Minor[m];
    return static_cast<int>(
      std::min<std::int64_t>(std::max<std::int64_t>(v, this->ClampLo[axis]), this->ClampHi[axis]));
  }

  bool Own(const int ijk[3]) const
  {
    return ijk[0] >= this->OwnLo[0] && ijk[0] <= this->OwnHi[0] && ijk[1] >= this->OwnLo[1] &&
      ijk[1] <= this->OwnHi[1] && ijk[2] >= this->OwnLo[2] && ijk[2] <= this->OwnHi[2];
  }

  bool InBox(std::int64_t k, const SkipBox& box) const
  {
    int ijk[3];
    this->Voxel(k, ijk);
    return box.Contains(ijk);
  }

  /// The first step after k whose voxel is outside the box (or Steps).
  std::int64_t ExitStep(std::int64_t k, const SkipBox& box) const
  {
    const std::int64_t never = std::numeric_limits<std::int64_t>::max();
    int ijk[3];
    this->Voxel(k, ijk);
    // Driving axis: the box's last voxel in the direction of the walk.
    const int a = this->A;
    const int lo = box.Lo[a], hi = std::min(box.End[a] - 1, this->Dims[a] - 1);
    std::int64_t exit = k + 1 + (this->SA > 0 ? hi - ijk[a] : ijk[a] - lo);
    // Minor axes: the first step at which floor(y_k) leaves [lo, hi] (never through a face
    // of the volume: the clamp keeps the walk in the border block).
    for (int m = 0; m < 2; ++m)
    {
      const int axis = this->Minor[m];
      const int mlo = box.Lo[axis];
      const int mhi = std::min(box.End[axis] - 1, this->Dims[axis] - 1);
      std::int64_t km = never;
      if (this->M[m] > 0 && mhi < this->Dims[axis] - 1)
      {
        const std::int64_t target = (std::int64_t(mhi) + 1) << FractionBits; // y_k >= mhi + 1
        km = CeilDiv(target - this->Y0[m], this->M[m]);
      }
      else if (this->M[m] < 0 && mlo > 0)
      {
        const std::int64_t target = std::int64_t(mlo) << FractionBits; // y_k < mlo
        km = FloorDiv(this->Y0[m] - target, -this->M[m]) + 1;
      }
      exit = std::min(exit, km);
    }
    exit = std::min(std::max(exit, k + 1), this->Steps);
    // Verify with the generating formula: the skipped steps are exactly those in the box.
    while (exit - 1 > k && !this->InBox(exit - 1, box))
    {
      --exit;
    }
    while (exit < this->Steps && this->InBox(exit, box))
    {
      ++exit;
    }
    return exit;
  }

  static std::int64_t FloorDiv(std::int64_t n, std::int64_t d) // d > 0
  {
    const std::int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
  }
  static std::int64_t CeilDiv(std::int64_t n, std::int64_t d) // d > 0
  {
    return -FloorDiv(-n, d);
  }

  int A = 0;
  int Minor[2] = { 1, 2 };
  int SA = 1;
  int First = 0;
  int Dims[3] = { 1, 1, 1 };
  bool Piece = false;
  int ClampLo[3] = { 0, 0, 0 }, ClampHi[3] = { 0, 0, 0 }; ///< the whole volume's voxels
  int OwnLo[3] = { 0, 0, 0 }, OwnHi[3] = { 0, 0, 0 };     ///< a piece's own voxels
  std::int64_t Steps = 1;
  std::int64_t Y0[2] = { 0, 0 }; ///< minor coordinates at step 0, fixed point, + 1/2
  std::int64_t M[2] = { 0, 0 };  ///< their increments per step, fixed point
  double T0 = 0.0, T1 = 0.0, EntryA = 0.0, InverseDA = 0.0, Length = 0.0;
};

/**
 * The exact voxel walk (Amanatides and Woo 1987): every voxel the ray crosses, in order, with
 * the length of ray inside it (the paper's intersection algorithm, IA). The crossing of the
 * k-th voxel boundary along axis a is at t = TFirst[a] + k TDelta[a], a closed form used both
 * by the walk and by the block skip, so the two agree exactly. A voxel's Distance is where the
 * ray enters it. Zero-length visits (a ray through an edge or a corner crosses two boundaries
 * at once) and chords shorter than 1e-9 of the nominal length are not samples.
 */
class ExactTraversal
{
public:
  void Setup(const IndexRay& ray, const int dims[3])
  {
    double fastest = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
      const double e = ray.Entry[a], d = ray.Direction[a];
      fastest = std::max(fastest, std::abs(d));
      if (d > 0.0)
      {
        this->S[a] = 1;
        this->I0[a] = Clamp(static_cast<int>(std::floor(e + 0.5)), dims[a]);
        this->TFirst[a] = ray.T0 + (this->I0[a] + 0.5 - e) / d;
        this->TDelta[a] = 1.0 / d;
      }
      else if (d < 0.0)
      {
        this->S[a] = -1;
        this->I0[a] = Clamp(static_cast<int>(std::ceil(e - 0.5)), dims[a]);
        this->TFirst[a] = ray.T0 + (this->I0[a] - 0.5 - e) / d;
        this->TDelta[a] = -1.0 / d;
      }
      else
      {
        this->S[a] = 0;
        this->I0[a] = Clamp(static_cast<int>(std::floor(e + 0.5)), dims[a]);
        this->TFirst[a] = std::numeric_limits<double>::infinity();
        this->TDelta[a] = 0.0;
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Speed[a] = std::abs(ray.Direction[a]);
    }
    this->T0 = ray.T0;
    this->T1 = ray.T1;
    this->Nominal = fastest > 0.0 ? 1.0 / fastest : 0.0;
    this->MinimumLength = 1e-9 * this->Nominal;
  }

  /// 1 / max|D_a|: the longest chord of a voxel along the ray (one step of the driving axis).
  double GetNominalLength() const { return this->Nominal; }

  double Crossing(int a, std::int64_t k) const
  {
    return this->S[a] != 0 ? this->TFirst[a] + static_cast<double>(k) * this->TDelta[a]
                           : std::numeric_limits<double>::infinity();
  }

  template <class Visitor>
  void Walk(Visitor& visitor, const BlockLayout* blocks) const
  {
    VoxelSample sample;
    int* ijk = sample.Index;
    std::int64_t k[3] = { 0, 0, 0 }; // boundaries crossed along each axis
    for (int a = 0; a < 3; ++a)
    {
      ijk[a] = this->I0[a];
    }
    double t = this->T0;
    int lastBlock = -1, lastRegion = -1;
    while (true)
    {
      if (blocks)
      {
        int b[3] = { ijk[0] >> blocks->Shift, ijk[1] >> blocks->Shift, ijk[2] >> blocks->Shift };
        const int block = blocks->Index(b);
        if (block != lastBlock)
        {
          lastBlock = block;
          if (visitor.CanSkipBlock(block))
          {
            if (!this->JumpPast(SkippedBox(visitor, *blocks, block, b, lastRegion), k, ijk, t))
            {
              return;
            }
            continue;
          }
        }
      }
      const double c0 = this->Crossing(0, k[0]), c1 = this->Crossing(1, k[1]),
                   c2 = this->Crossing(2, k[2]);
      const int axis = c0 <= c1 ? (c0 <= c2 ? 0 : 2) : (c1 <= c2 ? 1 : 2);
      const double next = std::min(std::min(std::min(c0, c1), c2), this->T1);
      const double length = next - t;
      if (length > this->MinimumLength)
      {
        sample.Length = length;
        sample.Distance = t;
        if (!visitor.Visit(sample))
        {
          return;
        }
      }
      if (next >= this->T1)
      {
        return;
      }
      t = next;
      ++k[axis];
      // The indices stepped at fixed positions (see the Bresenham walk: loads of indices stored
      // at run-time positions are not forwarded).
      ijk[0] += axis == 0 ? this->S[0] : 0;
      ijk[1] += axis == 1 ? this->S[1] : 0;
      ijk[2] += axis == 2 ? this->S[2] : 0;
      if (ijk[axis] < 0 || ijk[axis] >= this->Dims[axis])
      {
        return;
      }
    }
  }

private:
  static int Clamp(int i, int n) { return std::min(std::max(i, 0), n - 1); }

  /// Moves the walk state past the box: every crossing up to the box's exit is done at once.
  /// Returns false when the ray ends inside the box.
  bool JumpPast(const SkipBox& box, std::int64_t k[3], int ijk[3], double& t) const
  {
    double exitTime = this->T1;
    for (int a = 0; a < 3; ++a)
    {
      if (this->S[a] == 0)
      {
        continue;
      }
      const int lo = box.Lo[a], hi = std::min(box.End[a] - 1, this->Dims[a] - 1);
      const int crossings = this->S[a] > 0 ? hi - ijk[a] + 1 : ijk[a] - lo + 1;
      exitTime = std::min(exitTime, this->Crossing(a, k[a] + crossings - 1));
    }
    if (exitTime >= this->T1)
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (this->S[a] == 0)
      {
        continue;
      }
      // The number of crossings at or before exitTime, by the same formula as the walk.
      std::int64_t n = k[a];
      const double estimate = std::floor((exitTime - this->TFirst[a]) * this->Speed[a]) + 1.0;
      if (estimate > static_cast<double>(n))
      {
        n = static_cast<std::int64_t>(std::min(estimate, 1e15));
      }
      while (n > k[a] && this->Crossing(a, n - 1) > exitTime)
      {
        --n;
      }
      while (this->Crossing(a, n) <= exitTime)
      {
        ++n;
      }
      k[a] = n;
      ijk[a] = this->I0[a] + this->S[a] * static_cast<int>(n);
      if (ijk[a] < 0 || ijk[a] >= this->Dims[a])
      {
        return false;
      }
    }
    t = exitTime;
    return true;
  }

  int Dims[3] = { 1, 1, 1 };
  int I0[3] = { 0, 0, 0 };
  int S[3] = { 0, 0, 0 };
  double TFirst[3] = { 0, 0, 0 };
  double TDelta[3] = { 0, 0, 0 };
  double Speed[3] = { 0, 0, 0 }; ///< |D_a| = 1 / TDelta[a]: for estimates only
  double T0 = 0.0, T1 = 0.0, Nominal = 0.0, MinimumLength = 0.0;
};

/**
 * Uniform samples for trilinear interpolation: the segment [T0, T1] is cut into pieces of the
 * step length Δ from T0 (the last piece is shorter); each piece is one sample at its midpoint
 * (midpoint rule), of the piece's length. Distance is the midpoint's.
 */
class UniformTraversal
{
public:
  /// Samples every `step` from the ray's entry into the whole volume (WholeT0), so that the
  /// pieces of a volume sample where the whole would; a piece takes the samples whose midpoints
  /// lie in its part [T0, T1) of the ray (the last one of the whole ray is the shorter rest).
  void Setup(const IndexRay& ray, double step, const int dims[3])
  {
    this->Ray = ray;
    this->Step = step;
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] = dims[a];
    }
    const bool piece = ray.Piece && (ray.WholeT0 != ray.T0 || ray.WholeT1 != ray.T1);
    if (piece)
    {
      // The whole ray's samples, from its entry into the whole volume.
      this->Ray.T0 = ray.WholeT0;
      this->Ray.T1 = ray.WholeT1;
      this->Ray.Entry = ray.Origin + ray.WholeT0 * ray.Direction;
    }
    // Reciprocals for ExitSample()'s estimates only (the exit itself is verified sample by
    // sample), which are the cost of skipping in empty space.
    this->InverseStep = 1.0 / step;
    for (int a = 0; a < 3; ++a)
    {
      const double d = this->Ray.Direction[a];
      this->InverseDirection[a] = d != 0.0 ? 1.0 / d : 0.0;
    }
    const double length = this->Ray.T1 - this->Ray.T0;
    double n = std::ceil(length / step);
    n = std::max(n, 1.0);
    if ((n - 1.0) * step >= length && n > 1.0)
    {
      n -= 1.0;
    }
    this->Count = static_cast<std::int64_t>(n);
    this->First = 0;
    if (piece)
    {
      // The samples whose midpoints are in [T0, T1).
      auto firstAtOrAfter = [this](double t)
      {
        std::int64_t k = static_cast<std::int64_t>(
          std::max(0.0, std::floor((t - this->Ray.T0) / this->Step - 0.5)));
        double sampleLength;
        while (k < this->Count && this->Ray.T0 + this->Midpoint(k, sampleLength) < t)
        {
          ++k;
        }
        return k;
      };
      this->First = firstAtOrAfter(ray.T0);
      this->End = ray.T1 >= ray.WholeT1 ? this->Count : firstAtOrAfter(ray.T1);
    }
    else
    {
      this->End = this->Count;
    }
  }

  std::int64_t GetCount() const { return this->End - this->First; }
  double GetStep() const { return this->Step; }

  /// Sample k: whole steps have Length == Step exactly (the transparency model relies on it).
  void Sample(std::int64_t k, PointSample& sample) const
  {
    const double s = this->Midpoint(k, sample.Length);
    for (int a = 0; a < 3; ++a)
    {
      sample.Position[a] = this->Ray.Entry[a] + s * this->Ray.Direction[a];
    }
    sample.Distance = this->Ray.T0 + s;
    sample.Cell = LocateCell(this->Dims, sample.Position);
  }

  template <class Visitor>
  void Walk(Visitor& visitor, const BlockLayout* blocks) const
  {
    PointSample sample;
    int lastBlock = -1, lastRegion = -1;
    for (std::int64_t k = this->First; k < this->End;)
    {
      this->Sample(k, sample);
      if (blocks)
      {
        int b[3];
        this->BlockOf(sample, blocks->Shift, b);
        const int block = blocks->Index(b);
        if (block != lastBlock)
        {
          lastBlock = block;
          if (visitor.CanSkipBlock(block))
          {
            k = this->ExitSample(k, SkippedBox(visitor, *blocks, block, b, lastRegion));
            continue;
          }
        }
      }
      if (!visitor.Visit(sample))
      {
        return;
      }
      ++k;
    }
  }

private:
  /// The distance of sample k's midpoint from the entry, and the sample's length.
  double Midpoint(std::int64_t k, double& length) const
  {
    if (k + 1 < this->Count)
    {
      length = this->Step;
      return (static_cast<double>(k) + 0.5) * this->Step;
    }
    const double s0 = static_cast<double>(k) * this->Step;
    length = (this->Ray.T1 - this->Ray.T0) - s0;
    return s0 + 0.5 * length;
  }

  /// The block of the cell a sample interpolates in.
  static void BlockOf(const PointSample& sample, int shift, int b[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      b[a] = sample.Cell.I0[a] >> shift;
    }
  }

  /// Whether sample k's cell is in the box: the position by Sample()'s formula, the cell by
  /// LocateCell()'s (CellIndex), without the rest of the sample.
  bool InBox(std::int64_t k, const SkipBox& box) const
  {
    double length;
    const double s = this->Midpoint(k, length);
    for (int a = 0; a < 3; ++a)
    {
      const double p = this->Ray.Entry[a] + s * this->Ray.Direction[a];
      const int cell = CellIndex(p, this->Dims[a]);
      if (cell < box.Lo[a] || cell >= box.End[a])
      {
        return false;
      }
    }
    return true;
  }

  /// The first sample after k whose cell is outside the box (or End).
  std::int64_t ExitSample(std::int64_t k, const SkipBox& box) const
  {
    double exitTime = this->Ray.T1;
    for (int a = 0; a < 3; ++a)
    {
      const double d = this->Ray.Direction[a];
      const int lo = box.Lo[a], hiEnd = box.End[a];
      if (d > 0.0 && hiEnd <= this->Dims[a] - 1)
      {
        exitTime = std::min(
          exitTime, this->Ray.T0 + (hiEnd - this->Ray.Entry[a]) * this->InverseDirection[a]);
      }
      else if (d < 0.0 && lo > 0)
      {
        exitTime =
          std::min(exitTime, this->Ray.T0 + (lo - this->Ray.Entry[a]) * this->InverseDirection[a]);
      }
    }
    double estimate = std::ceil((exitTime - this->Ray.T0) * this->InverseStep - 0.5);
    estimate =
      std::min(std::max(estimate, static_cast<double>(k + 1)), static_cast<double>(this->End));
    std::int64_t exit = static_cast<std::int64_t>(estimate);
    while (exit - 1 > k && !this->InBox(exit - 1, box))
    {
      --exit;
    }
    while (exit < this->End && this->InBox(exit, box))
    {
      ++exit;
    }
    return exit;
  }

  IndexRay Ray;
  double Step = 1.0;
  double InverseStep = 1.0;
  double InverseDirection[3] = { 0.0, 0.0, 0.0 };
  int Dims[3] = { 1, 1, 1 };
  std::int64_t Count = 1; ///< samples of the whole ray
  std::int64_t First = 0; ///< this piece's samples: [First, End)
  std::int64_t End = 1;
};

} // namespace confocal::rendering

#endif

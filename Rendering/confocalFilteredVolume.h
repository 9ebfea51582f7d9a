/**
 * @file confocalFilteredVolume.h
 * @brief The fast path of the Hanning filter (eq. 14-16): the volume filtered along the view
 * direction once, brick by brick, then sampled by the rays.
 *
 * In parallel projection every ray has the same direction p, so the filter at a sample is the
 * same convolution everywhere: FilteredVolume holds its result F (float, normalised values, per
 * stored channel) for the 8^3 bricks (the block grid's blocks) that a rendering can sample, and
 * the rays read F instead of summing (2n+1)^3 neighbours. The construction is exact: F is what
 * the exact path computes, up to float rounding (confocalHanningFilter.h computes it, the same
 * code as vtkHanningLineFilter).
 *
 * Normals (eq. 16, the weighted mean of the neighbours' eq. 13 gradients): along an axis a, at
 * a voxel at least n + 1 voxels from both a-faces, the weighted mean of the central differences
 * is exactly the central difference of F (the neighbourhoods of P - e_a, P, P + e_a are clipped
 * alike and no neighbour is on an a-face), so no more than F is stored there. Within n voxels of
 * an a-face (the "a-shell") the a-component is filtered on its own and stored with the brick
 * ("shell" arrays), only when shading and only for the bricks that touch the shell.
 *
 * In central projection the direction of the ray through a point x is (x - eye) / |x - eye|, up
 * to how far from the voxel's centre the ray passes (Reach). A box of voxels can be filtered
 * with the direction from the eye to its centre when the angle between any ray sampling it and
 * that direction stays below Tolerance: asin((rho + Reach) / D) <= Tolerance with rho the box's
 * half-diagonal and D its distance from the eye. Each brick takes the kernel of the largest
 * aligned group of 8^3, 4^3, 2^3 bricks (or of itself) that passes, else is split into 4^3 or
 * 2^3 sub-bricks with their own kernels. Nearer to the eye (D below about (rho + Reach) /
 * Tolerance: 57 voxel diagonals at 1 degree, all of a small stack in ParaView's default view)
 * even 2^3 fails; the brick is then split into boxes, down to single voxels, for which only the
 * directions to the voxels' centres stay within Tolerance (Reach not counted: a voxel's own
 * kernel is the direction to its centre). Only bricks with a voxel within Reach of the eye are
 * marked Exact: their samples are evaluated by the exact path. (Before, every brick that failed
 * 2^3 was exact, and a small stack in ParaView took 35 s a frame instead of 0.2 s.)
 * filters::HanningDirectionErrorBound() bounds the resulting value error, for the angle that
 * Reach adds too; the largest bound of the kernels built is kept.
 *
 * Bricks are computed on demand, when a ray first reads them (Tuple, ShellTuple), so only what
 * the rays reach is filtered: with early ray termination, far less than the volume. Threads
 * share the bricks: the first to need one computes it under the block's lock, the others wait
 * for it; a brick's values depend on nothing but the volume and the key, so the image is the
 * same for any number of threads. They stay until Reset() (the caller's cache decides).
 *
 * A brick's boxes are filtered from one read of its neighbourhood per channel (and shell axis).
 *
 * Memory: 4 bytes per voxel and stored channel for every brick computed (512 voxels), plus,
 * when shading, as much again per axis for the bricks that touch a shell; per block a pointer
 * per array and two bytes of state. A memory limit bounds it (the renderer calls Trim): between
 * two bands of image rows, when no thread reads, the bricks computed first are freed until the
 * bricks hold at most the limit less the most a band has added, so that the next band stays
 * within the limit too. A freed brick is computed again if a ray needs it, with the same values:
 * the limit costs time, never a different image. (Without one, paramecium-56 shaded held
 * 2.2 GB, 5 times the raw volume: rays reach most of its bricks.) VTK-free.
 */
#ifndef confocalFilteredVolume_h
#define confocalFilteredVolume_h

#include "confocalHanningFilter.h"
#include "confocalVec3.h"
#include "confocalVolumeGeometry.h"
#include "confocalVolumeSampler.h"
#include "confocalVoxelTraversal.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace confocal::rendering
{

/// The directions the bricks are filtered with (see the file comment).
struct FilterDirections
{
  int N = 0;
  double Radius = 0.0; ///< r_max, in the units of Metric
  filters::HanningUnits Units = filters::HanningUnits::Physical;
  filters::HanningMetric Metric; ///< of Units for the volume's geometry
  bool Parallel = true;
  Vec3 Direction;         ///< parallel: the view direction (unit, world)
  Vec3 Eye;               ///< central: the eye
  double Tolerance = 0.0; ///< central: the largest angle allowed, radians
  double Reach = 0.0;     ///< central: how far from a voxel's centre a ray sampling it passes
  /// central: a brick with a voxel nearer the eye than this (world, at least Reach) is exact
  double ExactDistance = 0.0;
};

/// The largest world length of a voxel's diagonal, max |M (+-1, +-1, +-1)|.
inline double VoxelDiagonal(const VolumeGeometry& geometry)
{
  double largest = 0.0;
  for (int signs = 0; signs < 4; ++signs)
  {
    const Vec3 v(1.0, signs & 1 ? -1.0 : 1.0, signs & 2 ? -1.0 : 1.0);
    largest = std::max(largest, Norm(VolumeGeometry::Apply(geometry.IndexToWorld, v)));
  }
  return largest;
}

/// A box [B0, B1) of a brick (brick coordinates) filtered with one kernel (an index into the
/// workspace's BoxKernels; -1: the shared kernel of parallel projection).
struct BrickBox
{
  int B0[3], B1[3];
  int Kernel;
};

/// One thread's workspace for computing bricks.
struct FilteredBrickWorkspace
{
  filters::HanningBrickFilter Filter;
  bool Configured = false;
  std::vector<double> Window;
  filters::HanningKernel Kernel;
  float Sums[filters::HanningBrickVoxels];
  float Scratch[filters::HanningBrickVoxels];
  double ErrorBound = 0.0; ///< the largest bound of the kernels this thread built
  /// Central projection: Kernel's group of bricks (its size in bricks per axis, its first voxel).
  int Group[6] = { 0, 0, 0, 0, 0, 0 };
  /// The boxes of the brick being computed (brick coordinates) and, in central projection, their
  /// kernels.
  std::vector<BrickBox> Boxes;
  std::vector<filters::HanningKernel> BoxKernels;
};

class FilteredVolume
{
public:
  /// Forgets every brick. `stored` has a bit per channel to filter (the others are read
  /// unfiltered: see the ray caster); `geometry` and `directions` must outlive the bricks'
  /// computation.
  void Reset(const VolumeGeometry& geometry, int channels, std::uint8_t stored,
    const FilterDirections& directions)
  {
    this->Geometry = geometry;
    for (int a = 0; a < 3; ++a)
    {
      this->Offset[a] = -static_cast<int>(std::lround(geometry.Whole[2 * a] + 0.5));
      this->WholeDims[a] =
        static_cast<int>(std::lround(geometry.Whole[2 * a + 1] - geometry.Whole[2 * a]));
    }
    this->Directions = directions;
    this->Channels = channels;
    this->StoredMask = stored;
    this->Stored = 0;
    for (int c = 0; c < MaxChannels; ++c)
    {
      this->Slot[c] = c < channels && (stored >> c & 1u) ? this->Stored++ : -1;
    }
    this->AllStored = this->Stored == channels;
    this->Layout = LayoutOf(geometry);
    const std::size_t blocks =
      static_cast<std::size_t>(this->Layout.Dims[0]) * this->Layout.Dims[1] * this->Layout.Dims[2];
    this->Values.clear();
    this->Values.resize(blocks);
    for (auto& shell : this->Shells)
    {
      shell.clear();
      shell.resize(blocks);
    }
    this->State.reset(new std::atomic<std::uint8_t>[blocks]);
    this->Lock.reset(new std::atomic<std::uint8_t>[blocks]);
    for (std::size_t b = 0; b < blocks; ++b)
    {
      this->State[b].store(0, std::memory_order_relaxed);
      this->Lock[b].store(0, std::memory_order_relaxed);
    }
    this->ErrorBound = 0.0;
    this->Held.store(0, std::memory_order_relaxed);
    this->Computed.clear();
    this->FreedBricks = 0;
    for (int a = 0; a < 3; ++a)
    {
      const Vec3 column(
        geometry.IndexToWorld[0][a], geometry.IndexToWorld[1][a], geometry.IndexToWorld[2][a]);
      this->AxisLength[a] = Norm(column);
    }
    this->Shared = filters::HanningKernel();
    if (directions.Parallel)
    {
      const int n = directions.N, side = 2 * n + 1;
      std::vector<double> window(static_cast<std::size_t>(side * side * side));
      filters::HanningWindow(
        n, directions.Radius, directions.Metric, directions.Direction.V, window.data());
      this->Shared.Build(n, window.data());
    }
  }

  /// Frees every brick and the per-block state (Reset() starts again).
  void Release()
  {
    this->Values.clear();
    this->Values.shrink_to_fit();
    for (auto& shell : this->Shells)
    {
      shell.clear();
      shell.shrink_to_fit();
    }
    this->State.reset();
    this->Lock.reset();
    this->Held.store(0, std::memory_order_relaxed);
    this->Computed.clear();
  }

  /// The bricks of a volume: the block grid's blocks.
  static BlockLayout LayoutOf(const VolumeGeometry& geometry)
  {
    BlockLayout layout;
    layout.Shift = 3;
    for (int a = 0; a < 3; ++a)
    {
      layout.Dims[a] = (geometry.Dims[a] + filters::HanningBrick - 1) / filters::HanningBrick;
    }
    return layout;
  }
  const BlockLayout& GetLayout() const { return this->Layout; }
  int GetNumberOfBlocks() const { return static_cast<int>(this->Values.size()); }
  int GetStoredChannels() const { return this->Stored; }
  std::uint8_t GetStoredMask() const { return this->StoredMask; }
  bool AreAllChannelsStored() const { return this->AllStored; }
  /// The stored channel of channel c, -1 if it is read unfiltered.
  int GetSlot(int c) const { return this->Slot[c]; }
  int GetN() const { return this->Directions.N; }
  const FilterDirections& GetDirections() const { return this->Directions; }

  int BlockOf(int i, int j, int k) const
  {
    return (i >> 3) + this->Layout.Dims[0] * ((j >> 3) + this->Layout.Dims[1] * (k >> 3));
  }
  static int Local(int i, int j, int k) { return (((k & 7) << 3 | (j & 7)) << 3) | (i & 7); }

  /// The stored channels of voxel (i, j, k), computing its brick on first use; null when the
  /// brick is evaluated exactly (central projection next to the eye).
  template <typename T>
  const float* Tuple(
    int i, int j, int k, const VolumeView<T>& view, FilteredBrickWorkspace& workspace)
  {
    const int block = this->BlockOf(i, j, k);
    this->Ensure(block, ValuesReady, view, workspace);
    const float* brick = this->Values[static_cast<std::size_t>(block)].get();
    return brick ? brick + Local(i, j, k) * this->Stored : nullptr;
  }
  /// The stored channels of the brick of block `block` (voxel Local(i, j, k) at Local * stored
  /// channels), computing it on first use; null when the brick is evaluated exactly.
  template <typename T>
  const float* Brick(int block, const VolumeView<T>& view, FilteredBrickWorkspace& workspace)
  {
    this->Ensure(block, ValuesReady, view, workspace);
    return this->Values[static_cast<std::size_t>(block)].get();
  }
  int BlockOfBrick(int bi, int bj, int bk) const
  {
    return bi + this->Layout.Dims[0] * (bj + this->Layout.Dims[1] * bk);
  }
  /// The filtered eq. 13 gradient component `axis` of voxel (i, j, k) in the axis' shell,
  /// computed on first use; null when the brick is evaluated exactly.
  template <typename T>
  const float* ShellTuple(
    int axis, int i, int j, int k, const VolumeView<T>& view, FilteredBrickWorkspace& workspace)
  {
    const int block = this->BlockOf(i, j, k);
    this->Ensure(block, static_cast<std::uint8_t>(ShellReady << axis), view, workspace);
    const float* brick = this->Shells[axis][static_cast<std::size_t>(block)].get();
    return brick ? brick + Local(i, j, k) * this->Stored : nullptr;
  }
  /// Whether voxel (i, j, k) along `axis` is in the axis' shell (fewer than n + 1 voxels from
  /// a face): there the normal's component is stored, elsewhere it is F's central difference.
  bool InShell(int axis, int index) const
  {
    const int n = this->Directions.N, count = this->Geometry.Dims[axis];
    return index < n + 1 || index > count - 2 - n;
  }

  /// The axes whose shell the block touches (bit a), for axes of at least 2 voxels.
  std::uint8_t ShellAxes(int block) const
  {
    std::uint8_t axes = 0;
    int b[3];
    this->BlockCoordinates(block, b);
    for (int a = 0; a < 3; ++a)
    {
      int lo, hi;
      if (this->ShellRange(a, b[a] * filters::HanningBrick, lo, hi))
      {
        axes = static_cast<std::uint8_t>(axes | 1u << a);
      }
    }
    return axes;
  }

  /// The bytes held by the bricks and the per-block bookkeeping.
  std::size_t GetBytes() const
  {
    return this->GetBrickBytes() + this->Values.size() * (4 * sizeof(void*) + 2);
  }
  /// The bytes of the bricks' arrays (values and shells).
  std::size_t GetBrickBytes() const { return this->Held.load(std::memory_order_relaxed); }

  /**
   * Frees bricks, those computed first first, until their arrays hold at most `bytes`. Call
   * only when no thread reads the store (between bands): readers hold no lock on a brick.
   * A freed brick is computed again when next needed; a brick to be evaluated exactly stays so.
   */
  void Trim(std::size_t bytes)
  {
    const std::size_t arrayBytes = this->ArrayBytes();
    while (this->Held.load(std::memory_order_relaxed) > bytes && !this->Computed.empty())
    {
      const std::size_t b = static_cast<std::size_t>(this->Computed.front());
      this->Computed.pop_front();
      std::size_t freed = this->Values[b] != nullptr;
      this->Values[b].reset();
      for (auto& shell : this->Shells)
      {
        freed += shell[b] != nullptr;
        shell[b].reset();
      }
      if (freed)
      {
        this->Held.fetch_sub(freed * arrayBytes, std::memory_order_relaxed);
        ++this->FreedBricks;
      }
      this->State[b].store(
        static_cast<std::uint8_t>(this->State[b].load(std::memory_order_relaxed) & ExactBrick),
        std::memory_order_relaxed);
    }
  }
  /// How many times Trim() has freed a brick since Reset().
  std::size_t GetNumberOfFreedBricks() const { return this->FreedBricks; }
  int GetNumberOfBricks() const
  {
    int count = 0;
    for (const auto& v : this->Values)
    {
      count += v != nullptr;
    }
    return count;
  }
  int GetNumberOfExactBricks() const
  {
    int count = 0;
    for (std::size_t b = 0; b < this->Values.size(); ++b)
    {
      count += (this->State[b].load(std::memory_order_relaxed) & ExactBrick) != 0;
    }
    return count;
  }
  /// The largest direction error bound (filters::HanningDirectionErrorBound) of the bricks
  /// computed: 0 in parallel projection.
  double GetErrorBound() const { return std::min(this->ErrorBound, 1.0); } // (values in [0, 1])
  void MergeErrorBound(double bound) { this->ErrorBound = std::max(this->ErrorBound, bound); }

  /**
   * Makes sure block `block` has `bits` (ValuesReady, ShellReady << axis): the first thread to
   * need them computes them under the block's lock, the others wait.
   */
  template <typename T>
  void Ensure(int block, std::uint8_t bits, const VolumeView<T>& view, FilteredBrickWorkspace& ws)
  {
    const std::size_t b = static_cast<std::size_t>(block);
    if ((this->State[b].load(std::memory_order_acquire) & bits) == bits)
    {
      return;
    }
    while (this->Lock[b].exchange(1, std::memory_order_acquire))
    {
      std::this_thread::yield();
    }
    const std::uint8_t have = this->State[b].load(std::memory_order_relaxed);
    const std::uint8_t missing = static_cast<std::uint8_t>(bits & ~have);
    if (missing)
    {
      const std::uint8_t done =
        this->ComputeBrick(block, view, (missing & ValuesReady) != 0, missing >> 1, ws);
      this->State[b].store(
        static_cast<std::uint8_t>(have | missing | done), std::memory_order_release);
    }
    this->Lock[b].store(0, std::memory_order_release);
  }

  static constexpr std::uint8_t ValuesReady = 1;
  static constexpr std::uint8_t ShellReady = 2; ///< << axis
  static constexpr std::uint8_t ExactBrick = 16;

private:
  /// Computes the values (if `values`) and the shell components of the axes in `shellAxes`;
  /// returns ExactBrick when the brick is to be evaluated exactly instead.
  template <typename T>
  std::uint8_t ComputeBrick(int block, const VolumeView<T>& view, bool values,
    std::uint8_t shellAxes, FilteredBrickWorkspace& ws)
  {
    const std::size_t b = static_cast<std::size_t>(block);
    shellAxes = static_cast<std::uint8_t>(shellAxes & this->ShellAxes(block));
    if ((!values && !shellAxes) || (this->State[b].load(std::memory_order_relaxed) & ExactBrick))
    {
      return 0;
    }
    if (!ws.Configured)
    {
      ws.Filter.Configure(this->Geometry.Dims, this->Directions.N);
      ws.Configured = true;
    }
    int bc[3], origin[3], extent[3];
    this->BlockCoordinates(block, bc);
    for (int a = 0; a < 3; ++a)
    {
      origin[a] = bc[a] * filters::HanningBrick;
      extent[a] = std::min(filters::HanningBrick, this->Geometry.Dims[a] - origin[a]);
    }
    // The brick's boxes and their kernels: the view direction's, or in central projection those
    // the whole volume's bricks that this one overlaps chose (one for a group of bricks, or
    // sub-bricks with their own); none when one of them is exact.
    if (!this->PlanBoxes(origin, extent, ws))
    {
      return ExactBrick;
    }
    const auto kernel = [&](const BrickBox& box) -> const filters::HanningKernel&
    { return box.Kernel < 0 ? this->Shared : ws.BoxKernels[static_cast<std::size_t>(box.Kernel)]; };
    // Each box's weight sums, then per channel (and shell axis) one read of the brick's
    // neighbourhood filtered box by box.
    // (and the part of the neighbourhood their taps read)
    int reach[3][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 } };
    for (const BrickBox& box : ws.Boxes)
    {
      const filters::HanningKernel& k = kernel(box);
      ws.Filter.WeightSums(k, origin, box.B0, box.B1, ws.Sums);
      for (int a = 0; a < 3; ++a)
      {
        reach[a][0] = std::min(reach[a][0], k.Reach[a][0]);
        reach[a][1] = std::max(reach[a][1], k.Reach[a][1]);
      }
    }
    const std::size_t size = static_cast<std::size_t>(filters::HanningBrickVoxels) * this->Stored;
    std::size_t arrays = 0;
    if (values)
    {
      this->Values[b].reset(new float[size]);
      ++arrays;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (shellAxes >> a & 1u)
      {
        this->Shells[a][b].reset(new float[size]);
        ++arrays;
      }
    }
    this->Held.fetch_add(arrays * this->ArrayBytes(), std::memory_order_relaxed);
    {
      const std::lock_guard<std::mutex> guard(this->ComputedLock);
      this->Computed.push_back(block);
    }
    filters::HanningSource<T> source;
    source.Data = view.Data;
    for (int a = 0; a < 3; ++a)
    {
      source.Dims[a] = view.Dims[a];
      source.Inc[a] = view.Inc[a];
    }
    const int zero[3] = { 0, 0, 0 };
    for (int c = 0; c < this->Channels; ++c)
    {
      const int slot = this->Slot[c];
      if (slot < 0)
      {
        continue;
      }
      if (values)
      {
        ws.Filter.GatherValues(source, c, view.Scales[c], origin, reach);
        for (const BrickBox& box : ws.Boxes)
        {
          ws.Filter.FinishValues(kernel(box), box.B0, box.B1, ws.Sums, 0.0f, 1.0f, ws.Scratch);
        }
        this->Scatter(ws.Scratch, zero, extent, slot, this->Values[b].get());
      }
      for (int a = 0; a < 3; ++a)
      {
        int lo, hi;
        if (!(shellAxes >> a & 1u) || !this->ShellRange(a, origin[a], lo, hi))
        {
          continue;
        }
        hi = std::min(hi, extent[a]);
        ws.Filter.GatherGradient(source, c, view.Scales[c], a, origin);
        for (const BrickBox& box : ws.Boxes)
        {
          int s0[3] = { box.B0[0], box.B0[1], box.B0[2] },
              s1[3] = { box.B1[0], box.B1[1], box.B1[2] };
          s0[a] = std::max(s0[a], lo);
          s1[a] = std::min(s1[a], hi);
          if (s1[a] > s0[a])
          {
            ws.Filter.FinishGradient(kernel(box), s0, s1, ws.Sums, ws.Scratch);
          }
        }
        int s0[3] = { 0, 0, 0 }, s1[3] = { extent[0], extent[1], extent[2] };
        s0[a] = lo;
        s1[a] = hi;
        if (s1[a] > s0[a])
        {
          this->Scatter(ws.Scratch, s0, s1, slot, this->Shells[a][b].get());
        }
      }
    }
    return 0;
  }

  /**
   * The boxes of the brick of `extent` voxels at `origin` (ws.Boxes, ws.BoxKernels); false when
   * one of its voxels is to be evaluated exactly. In central projection the kernels are chosen
   * brick by brick on the whole volume's grid of bricks (global indices: a piece of a
   * distributed volume need not start at a multiple of 8), so that every voxel is filtered with
   * the same direction whichever piece holds it: a brick of a piece overlaps up to 2^3 bricks of
   * the whole, and takes the part of each one's boxes that falls in it.
   */
  bool PlanBoxes(const int origin[3], const int extent[3], FilteredBrickWorkspace& ws) const
  {
    ws.Boxes.clear();
    if (this->Directions.Parallel)
    {
      ws.Boxes.push_back(BrickBox{ { 0, 0, 0 }, { extent[0], extent[1], extent[2] }, -1 });
      return true;
    }
    int first[3], last[3];
    for (int a = 0; a < 3; ++a)
    {
      first[a] = (origin[a] + this->Offset[a]) >> 3;
      last[a] = (origin[a] + this->Offset[a] + extent[a] - 1) >> 3;
    }
    std::size_t kernels = 0;
    int g[3];
    for (g[2] = first[2]; g[2] <= last[2]; ++g[2])
    {
      for (g[1] = first[1]; g[1] <= last[1]; ++g[1])
      {
        for (g[0] = first[0]; g[0] <= last[0]; ++g[0])
        {
          // The whole volume's brick g: its first voxel (local indices) and its extent.
          int at[3], whole[3];
          for (int a = 0; a < 3; ++a)
          {
            at[a] = g[a] * filters::HanningBrick - this->Offset[a];
            whole[a] =
              std::min(filters::HanningBrick, this->WholeDims[a] - g[a] * filters::HanningBrick);
          }
          int size[3] = { filters::HanningBrick, filters::HanningBrick, filters::HanningBrick };
          const filters::HanningKernel* group = this->GroupKernel(g, ws);
          if (!group && !this->SubBrickSize(at, whole, size))
          {
            return false;
          }
          for (int sz = 0; sz < whole[2]; sz += size[2])
          {
            for (int sy = 0; sy < whole[1]; sy += size[1])
            {
              for (int sx = 0; sx < whole[0]; sx += size[0])
              {
                const int b0[3] = { sx, sy, sz };
                const std::array<int, 3> b1 = BoxEnd(b0, size, whole);
                // The part of the box in this brick (brick coordinates).
                BrickBox box;
                bool empty = false;
                for (int a = 0; a < 3; ++a)
                {
                  box.B0[a] = std::max(at[a] + b0[a] - origin[a], 0);
                  box.B1[a] = std::min(at[a] + b1[a] - origin[a], extent[a]);
                  empty = empty || box.B1[a] <= box.B0[a];
                }
                if (empty)
                {
                  continue;
                }
                if (ws.BoxKernels.size() <= kernels)
                {
                  ws.BoxKernels.resize(kernels + 1);
                }
                if (group)
                {
                  ws.BoxKernels[kernels] = *group;
                }
                else
                {
                  this->SubBrickKernel(at, b0, b1, ws.BoxKernels[kernels], ws);
                }
                box.Kernel = static_cast<int>(kernels++);
                ws.Boxes.push_back(box);
              }
            }
          }
        }
      }
    }
    return true;
  }

  /// The end of the box of size `boxes` at b0 in a brick of `extent` voxels.
  static std::array<int, 3> BoxEnd(const int b0[3], const int boxes[3], const int extent[3])
  {
    return { std::min(b0[0] + boxes[0], extent[0]), std::min(b0[1] + boxes[1], extent[1]),
      std::min(b0[2] + boxes[2], extent[2]) };
  }

  void BlockCoordinates(int block, int b[3]) const
  {
    b[0] = block % this->Layout.Dims[0];
    b[1] = (block / this->Layout.Dims[0]) % this->Layout.Dims[1];
    b[2] = block / (this->Layout.Dims[0] * this->Layout.Dims[1]);
  }

  /// The shell voxels of axis a among [first, first + 8): their bounding range [lo, hi) in
  /// brick coordinates; false when there are none (or the axis has fewer than 2 voxels).
  bool ShellRange(int a, int first, int& lo, int& hi) const
  {
    const int n = this->Directions.N, count = this->Geometry.Dims[a];
    const int last = std::min(first + filters::HanningBrick, count);
    if (count < 2)
    {
      return false;
    }
    lo = filters::HanningBrick;
    hi = 0;
    const int lowEnd = std::min(last, n + 1); // [first, lowEnd)
    if (lowEnd > first)
    {
      lo = 0;
      hi = lowEnd - first;
    }
    const int highBegin = std::max(first, count - 1 - n); // [highBegin, last)
    if (last > highBegin)
    {
      lo = std::min(lo, highBegin - first);
      hi = last - first;
    }
    return hi > lo;
  }

  /// Half the world diagonal of a box of e voxel steps.
  double HalfDiagonal(const double e[3]) const
  {
    double largest = 0.0;
    for (int signs = 0; signs < 4; ++signs)
    {
      const Vec3 v(e[0], signs & 1 ? -e[1] : e[1], signs & 2 ? -e[2] : e[2]);
      largest = std::max(largest, Norm(VolumeGeometry::Apply(this->Geometry.IndexToWorld, v)));
    }
    return 0.5 * largest;
  }

  /**
   * Whether the box [b0, b1) of the brick at `origin` may be filtered with the direction from
   * the eye to its centre, and `bound`, the largest angle between that direction and a ray that
   * samples one of its voxels (the voxels' centres are within rho of the box's centre, the rays
   * within Reach of them: asin((rho + Reach) / D) at the distance D of the centre). Strict: every
   * such ray is within Tolerance, the box's half diagonal counted in full. Else (the eye too
   * close for that even with 2^3 boxes): the directions to the centres of the box's voxels are
   * within Tolerance, the rays' spread around them (Reach) not counted, as long as the eye is
   * farther than Reach from every voxel of the box.
   */
  bool BoxPasses(const int origin[3], const int b0[3], const int b1[3], bool strict, Vec3& centre,
    double& bound) const
  {
    Vec3 index;
    double extent[3], spread[3];
    for (int a = 0; a < 3; ++a)
    {
      index[a] = origin[a] + 0.5 * (b0[a] + b1[a] - 1);
      extent[a] = b1[a] - b0[a];
      spread[a] = extent[a] - 1.0; // between the first and the last voxel centre
    }
    centre = this->Geometry.IndexToPoint(index);
    const double distance = Norm(centre - this->Directions.Eye);
    const double rho = this->HalfDiagonal(spread), reach = this->Directions.Reach;
    if (!(rho + std::max(reach, this->Directions.ExactDistance) < distance))
    {
      return false;
    }
    bound = std::asin((rho + reach) / distance);
    if (strict)
    {
      const double outer = this->HalfDiagonal(extent) + reach;
      return outer < distance && std::asin(outer / distance) <= this->Directions.Tolerance;
    }
    return std::asin(rho / distance) <= this->Directions.Tolerance;
  }

  /**
   * Box sizes for central projection. A box passes when every ray through it is within the
   * tolerance of the direction from the eye to its centre. Sizes are halved one axis at a time,
   * the axis along which the box is longest in the world first (ties: the lowest axis), so that
   * the slabs of an anisotropic stack are cut across their long axis before their short ones:
   * NextSize halves size[a] (down to `smallest`) for the longest such axis; false when none can
   * be halved.
   */
  bool NextSize(int size[3], int smallest) const
  {
    int axis = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (size[a] > smallest &&
        (axis < 0 || size[a] * this->AxisLength[a] > size[axis] * this->AxisLength[axis]))
      {
        axis = a;
      }
    }
    if (axis < 0)
    {
      return false;
    }
    size[axis] /= 2;
    return true;
  }

  /**
   * Central projection: for the whole volume's brick `brick` (global brick coordinates), the
   * kernel of the largest group of bricks aligned on multiples of its
   * size (8 bricks per axis, halved as NextSize does down to the brick alone) that passes, the
   * direction from the eye to the group's centre; null when even the brick does not pass. The
   * thread keeps the last group's kernel: neighbouring bricks share it.
   */
  const filters::HanningKernel* GroupKernel(const int brick[3], FilteredBrickWorkspace& ws) const
  {
    int g[3] = { filters::HanningBrick, filters::HanningBrick, filters::HanningBrick };
    do
    {
      int first[3], extent[3], local[3];
      for (int a = 0; a < 3; ++a)
      {
        first[a] = brick[a] / g[a] * g[a] * filters::HanningBrick;
        extent[a] = std::min(g[a] * filters::HanningBrick, this->WholeDims[a] - first[a]);
        local[a] = first[a] - this->Offset[a];
      }
      const int zero[3] = { 0, 0, 0 };
      Vec3 centre;
      double bound;
      if (this->BoxPasses(local, zero, extent, true, centre, bound))
      {
        const int key[6] = { g[0], g[1], g[2], first[0], first[1], first[2] };
        if (!std::equal(key, key + 6, ws.Group))
        {
          this->BuildKernel(centre, bound, ws.Kernel, ws);
          std::copy(key, key + 6, ws.Group);
        }
        return &ws.Kernel;
      }
    } while (this->NextSize(g, 1));
    return nullptr;
  }

  /// The kernel of the direction from the eye to `centre`; the error bound of rays within
  /// `angle` of it is merged into the workspace's.
  void BuildKernel(const Vec3& centre, double angle, filters::HanningKernel& kernel,
    FilteredBrickWorkspace& ws) const
  {
    const Vec3 u = Normalized(centre - this->Directions.Eye);
    const int n = this->Directions.N, side = 2 * n + 1;
    ws.Window.resize(static_cast<std::size_t>(side * side * side));
    const double bound = filters::HanningWindowAndBound(
      n, this->Directions.Radius, this->Directions.Metric, u.V, angle, ws.Window.data());
    kernel.Build(n, ws.Window.data());
    ws.ErrorBound = std::max(ws.ErrorBound, bound);
  }

  /// Central projection: the sub-brick sizes (voxels per axis, halved as NextSize does) for which
  /// every sub-brick of the brick passes: strictly down to 2^3, else loosely (BoxPasses) down to
  /// single voxels; false if even those fail (the eye is within Reach of one: the brick is exact).
  bool SubBrickSize(const int origin[3], const int extent[3], int size[3]) const
  {
    for (const bool pass : { true, false })
    {
      std::fill(size, size + 3, filters::HanningBrick);
      do
      {
        bool ok = true;
        for (int sz = 0; sz < extent[2] && ok; sz += size[2])
        {
          for (int sy = 0; sy < extent[1] && ok; sy += size[1])
          {
            for (int sx = 0; sx < extent[0] && ok; sx += size[0])
            {
              const int b0[3] = { sx, sy, sz };
              Vec3 centre;
              double bound;
              ok =
                this->BoxPasses(origin, b0, BoxEnd(b0, size, extent).data(), pass, centre, bound);
            }
          }
        }
        if (ok)
        {
          return true;
        }
      } while (this->NextSize(size, pass ? 2 : 1));
    }
    return false;
  }

  /// The kernel of the box [b0, b1) of the brick at `origin` (the bound is the same whichever
  /// rule let the box pass).
  void SubBrickKernel(const int origin[3], const int b0[3], const std::array<int, 3>& b1,
    filters::HanningKernel& kernel, FilteredBrickWorkspace& ws) const
  {
    Vec3 centre;
    double bound = 0.0;
    this->BoxPasses(origin, b0, b1.data(), false, centre, bound);
    this->BuildKernel(centre, bound, kernel, ws);
  }

  void Scatter(const float* in, const int b0[3], const int b1[3], int slot, float* brick) const
  {
    for (int z = b0[2]; z < b1[2]; ++z)
    {
      for (int y = b0[1]; y < b1[1]; ++y)
      {
        for (int x = b0[0]; x < b1[0]; ++x)
        {
          const int local = (z * filters::HanningBrick + y) * filters::HanningBrick + x;
          brick[local * this->Stored + slot] = in[local];
        }
      }
    }
  }

  /// The bytes of one brick's array of stored channels.
  std::size_t ArrayBytes() const
  {
    return static_cast<std::size_t>(filters::HanningBrickVoxels) *
      static_cast<std::size_t>(this->Stored) * sizeof(float);
  }

  VolumeGeometry Geometry;
  /// The whole volume: its first voxel's index in the geometry's (Offset: global = local +
  /// Offset) and its dimensions; the geometry's own for a volume that is not a piece.
  int Offset[3] = { 0, 0, 0 };
  int WholeDims[3] = { 1, 1, 1 };
  FilterDirections Directions;
  BlockLayout Layout;
  int Channels = 0;
  int Stored = 0;
  std::uint8_t StoredMask = 0;
  bool AllStored = true;
  int Slot[MaxChannels] = {};
  filters::HanningKernel Shared;
  double AxisLength[3] = { 1.0, 1.0, 1.0 }; ///< the world length of a voxel step along each axis
  std::vector<std::unique_ptr<float[]>> Values;       ///< per block; written under its lock
  std::vector<std::unique_ptr<float[]>> Shells[3];    ///< per axis and block
  std::unique_ptr<std::atomic<std::uint8_t>[]> State; ///< ValuesReady | ShellReady << a | Exact
  std::unique_ptr<std::atomic<std::uint8_t>[]> Lock;
  double ErrorBound = 0.0;
  // For Trim: the bytes of the arrays, and the blocks in the order their arrays were
  // computed (a block computed again, or given a shell later, is listed again).
  std::atomic<std::size_t> Held{ 0 };
  std::mutex ComputedLock;
  std::deque<int> Computed;
  std::size_t FreedBricks = 0;
};

} // namespace confocal::rendering

#endif

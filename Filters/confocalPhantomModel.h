/**
 * @file confocalPhantomModel.h
 * @brief A synthetic confocal z-stack with a known clean volume and known geometry: cells
 * (ellipsoids) with nucleus, micronucleus, vacuoles, membrane and filaments, seen through an
 * anisotropic Gaussian point-spread function, with Poisson (photon) and Gaussian (read-out)
 * noise. VTK-free; vtkConfocalPhantomSource is its pipeline adapter. See docs/phantom.md.
 *
 * The model, in three steps (all lengths in micrometres, intensities in counts):
 * 1. Density. Each channel c has a density d_c(p) = sum over structures S of w_S,c * [p in S],
 *    a sum of constant levels on closed sets (tables in docs/phantom.md). Levels are multiples
 *    of 2^-24, so that every sum of them is exact in double precision.
 *    It is sampled on a sub-sample lattice in x and y (and in z without PSF along z):
 *    n = Subsamples[axis] points per voxel and axis, sub-sample m of voxel i at
 *    origin + (i + (m + 0.5) / n - 0.5) * spacing (n = 1: the voxel centres).
 * 2. Blur by a separable Gaussian PSF, PsfSigmaXY along x and y, PsfSigmaZ along z
 *    (micrometres), truncated at 4 sigma and normalised to 1 (weights exp(-d^2 / (2 sigma^2))
 *    at distance d, 0 beyond 4 sigma). Along z the convolution is exact: for each (x, y)
 *    sub-sample every structure covers a z-interval [z0, z1] (shapes are convex) and adds
 *    w * (F((z1 - z_k) / sigma) - F((z0 - z_k) / sigma)) to slice k, F the CDF of the
 *    truncated normal. Along x and y it is a quadrature on the sub-samples: voxel i takes
 *    the Gaussian of the distance from its centre to each sub-sample, normalised to sum 1;
 *    with n = 1 that is the sampled Gaussian of sigma / spacing voxels. Without PSF
 *    (sigma = 0) an axis takes the mean of the voxel's own n sub-samples (z too). The lattice
 *    is infinite: structures outside the stack blur into it, there is no boundary condition.
 *    The clean volume is clean = Background + Signal * blurred density.
 * 3. Noise. value = Background + Gain * N + ReadNoise * G with N ~ Poisson((clean -
 *    Background) / Gain) and G ~ Normal(0, 1), so that E[value] = clean and
 *    Var[value] = Gain (clean - Background) + ReadNoise^2. Gain is chosen such that a voxel at
 *    the full-scale level (clean = Background + Signal, density 1: the interior of a nucleus)
 *    has SNR = Signal / sqrt(Gain Signal + ReadNoise^2); Gain = Signal / SNR^2 - ReadNoise^2 /
 *    Signal (0, i.e. Gaussian noise only, if the read-out noise alone exceeds Signal / SNR).
 *    Integer outputs are rounded half up and clamped to the type's range.
 * Random numbers come from a counter-based generator keyed by (seed, channel, voxel index)
 * (confocalRandom.h): results do not depend on threads or on the extent generated.
 */
#ifndef confocalPhantomModel_h
#define confocalPhantomModel_h

#include "confocalPhantomGeometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace confocal::filters
{

/// All parameters of the phantom (units in the comments). Presets fill these.
struct PhantomParameters
{
  enum SceneKind
  {
    Cells = 0,  ///< random cells (NumberOfCells, CellArrangement, ...)
    Sphere = 1, ///< one ball, density 1, at the volume centre: radius 3/8 of the smallest side
    Cube = 2    ///< one axis-aligned cube, density 1, at the volume centre: side 1/2 of it
  };
  enum ArrangementKind
  {
    Random = 0, ///< cells placed at random, overlapping by at most MaximumOverlap
    Pair = 1    ///< the first two cells side by side with overlapping anterior ends, the
                ///< rest at random
  };
  enum SampleKind
  {
    UInt8 = 0,
    UInt16 = 1,
    Float32 = 2
  };

  // The defaults are the paramecium-18 preset.
  std::array<int, 3> Dimensions{ 490, 490, 18 }; ///< voxels
  Vec3 Spacing{ 0.4, 0.4, 2.5 };                 ///< micrometres
  Vec3 Origin{ 0, 0, 0 };                        ///< micrometres, centre of voxel (0, 0, 0)
  int NumberOfChannels = 1;                      ///< 1, 2 or 3
  SampleKind SampleType = UInt8;

  SceneKind Scene = Cells;
  int NumberOfCells = 2;
  ArrangementKind Arrangement = Pair;
  Vec3 CellSemiAxesMinimum{ 58, 16, 11 };   ///< micrometres: long axis, width, height
  Vec3 CellSemiAxesMaximum{ 66, 19, 12.5 }; ///< micrometres
  double MaximumTilt = 4;                   ///< degrees, cell axes out of the xy plane
  double MaximumOverlap = 0.05;   ///< fraction of the smaller cell's volume (Random arrangement)
  double MembraneThickness = 1.2; ///< micrometres
  int VacuolesPerCell = 18;
  int FilamentsPerCell = 30;
  double FilamentRadius = 0.5; ///< micrometres

  double PsfSigmaXY = 0.5; ///< micrometres (0: no blur)
  double PsfSigmaZ = 1.5;  ///< micrometres (0: no blur)
  /// Sub-samples per voxel and axis, 1..8 (z: only without PSF along z).
  std::array<int, 3> Subsamples{ 2, 2, 1 };

  double Background = 12; ///< counts: clean value of empty space
  double Signal = 200;    ///< counts above Background at density 1
  double SNR = 8;         ///< Signal / noise standard deviation at density 1
  double ReadNoise = 2.5; ///< counts, standard deviation of the Gaussian read-out noise
  bool Noise = true;      ///< false: the clean volume
  std::uint64_t Seed = 1; ///< geometry and noise
  /// Independent noise draws of the same geometry: the noise streams depend on (Seed,
  /// NoiseRealization), the geometry on Seed only.
  std::uint64_t NoiseRealization = 0;
};

/// Names of the presets: paramecium-18, tobacco-100, paramecium-56, euplotes-2x27, sphere,
/// cube (table in docs/phantom.md).
const std::vector<std::string>& PhantomPresetNames();
/// Sets every parameter of `parameters` to the preset's values; false (and no change) for an
/// unknown name.
bool ApplyPhantomPreset(const std::string& name, PhantomParameters& parameters);
/// Empty if the parameters are usable, else a sentence saying what is wrong.
std::string ValidatePhantomParameters(const PhantomParameters& parameters);

/// One structure of the scene: a union of shapes adding Weight[c] to channel c's density.
struct PhantomStructure
{
  enum Kind
  {
    CellBody,     ///< whole cell (outer membrane surface): membrane level
    CellInterior, ///< cell minus membrane shell: cytoplasm level minus membrane level
    Nucleus,
    Micronucleus,
    Vacuole,  ///< vacuole level minus cytoplasm level (structures), vacuole level (blue)
    Filament, ///< union of capsules along a smooth curve
    Solid     ///< analytic scenes (sphere, cube) and custom structures
  };
  Kind Type = Solid;
  int Cell = -1; ///< owning cell, -1 for none
  std::vector<Shape> Shapes;
  std::array<double, 3> Weight{}; ///< per channel, multiples of 2^-24
  Vec3 Lower{};                   ///< bounding box of the union
  Vec3 Upper{};

  bool Contains(const Vec3& p) const;
  /// Recomputes the bounding box and rounds the weights to multiples of 2^-24.
  void Finish();
};

/// Ground-truth geometry of one cell (what the generator placed).
struct PhantomCell
{
  Shape Body;     ///< ellipsoid; its surface is the cell boundary
  Shape Interior; ///< Body with semi-axes reduced by the membrane thickness
  Shape Nucleus;  ///< ellipsoid
  Shape Micronucleus;
  std::vector<Shape> Vacuoles;              ///< spheres
  std::vector<std::vector<Vec3>> Filaments; ///< polylines (centre lines), radius FilamentRadius
};

class PhantomModel
{
public:
  /// Builds the scene (deterministic for the parameters' seed). Parameters are used as given:
  /// check them with ValidatePhantomParameters() first.
  explicit PhantomModel(const PhantomParameters& parameters);

  const PhantomParameters& GetParameters() const { return this->Parameters; }
  const std::vector<PhantomCell>& GetCells() const { return this->Cells; }
  const std::vector<PhantomStructure>& GetStructures() const { return this->Structures; }
  /// The surfaces SignedDistance() measures to: the cell bodies, or the ball / cube.
  const std::vector<Shape>& GetBoundaries() const { return this->Boundaries; }
  /// Replaces the scene (e.g. custom test scenes); weights are rounded as in Finish().
  void SetScene(std::vector<PhantomStructure> structures, std::vector<Shape> boundaries);

  static std::vector<std::string> ChannelNames(int numberOfChannels);

  /// Physical centre of voxel (i, j, k).
  Vec3 VoxelCenter(int i, int j, int k) const;
  /// Unblurred density of channel c at a point (step 1).
  double Density(int channel, const Vec3& p) const;
  /// Unblurred clean intensity, Background + Signal * Density (counts).
  double CleanIntensity(int channel, const Vec3& p) const;
  /// Signed distance to the nearest boundary surface (any cell's, overlaps included):
  /// magnitude min_i |distance to boundary i| (exact), negative inside any boundary.
  double SignedDistance(const Vec3& p) const;

  /// Counts per photon (0: Gaussian noise only).
  double GetGain() const { return this->Gain; }
  /// Noise standard deviation at `signal` counts above Background: sqrt(Gain s + ReadNoise^2).
  double NoiseStandardDeviation(double signal) const;
  /// The reduction of x (axis 0) or y (axis 1) (step 2): voxel i = sum over t in
  /// [First, Last] of Weights[t - First] * sub-sample (i * n + t), n = Subsamples[axis].
  struct AxisKernel
  {
    int First = 0;
    int Last = 0;
    std::vector<float> Weights{ 1.0f };
  };
  const AxisKernel& GetKernel(int axis) const { return this->Kernels[static_cast<size_t>(axis)]; }

  /// Scratch memory of one thread; reuse it across calls.
  struct Workspace
  {
    std::vector<float> Reduced; // channels x z x fine x: one fine y-row, blurred along z
    std::vector<float> Block;   // channels x fine y x z x x: blurred along z and x
    std::vector<float> Row;
    std::vector<std::array<int, 2>> ReducedRanges, BlockRanges; // non-zero spans
    std::vector<std::array<double, 2>> Intervals;
    std::vector<int> Candidates, RowCandidates;
  };

  /// Rows [firstRow, lastRow] (y voxel indices, inclusive) of the region `extent`
  /// (x0 x1 y0 y1 z0 z1, inclusive, inside the whole extent): writes every channel of those
  /// rows for every z of the extent into `out`, the buffer of the whole region
  /// (NumberOfChannels interleaved components, x fastest, then y, then z). T is unsigned char,
  /// unsigned short or float, matching SampleType. Thread-safe for disjoint row ranges.
  /// `stop`, if given, is asked before every fine row (a few ms of work); when it returns true
  /// the rows are left unfinished and GenerateRows returns false.
  template <typename T>
  bool GenerateRows(const int extent[6], int firstRow, int lastRow, T* out, Workspace& ws,
    const std::function<bool()>& stop = nullptr) const;
  /// Rows per call that keep the blur overhead small (threads split the rows in such blocks).
  int SuggestedRowsPerBlock() const;

private:
  void BuildCells();
  void PlaceCell(int index, PhantomCell& cell);
  void BuildInterior(PhantomCell& cell);
  void AddCellStructures(int index, const PhantomCell& cell);
  void RasterizeFineRow(double y, long long fxFirst, int fxCount, int zFirst, int nz,
    const std::vector<int>& candidates, float* reduced, std::array<int, 2>* ranges,
    Workspace& ws) const;

  PhantomParameters Parameters;
  std::vector<PhantomCell> Cells;
  std::vector<PhantomStructure> Structures;
  std::vector<Shape> Boundaries;
  double Gain = 0;
  std::array<AxisKernel, 3> Kernels; // x, y (z only without PSF)
  double ZSigma = 0;
  std::uint64_t GeometryState = 0;
};

} // namespace confocal::filters

#endif

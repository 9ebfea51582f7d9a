/**
 * @file confocalVolumeGeometry.h
 * @brief Where a volume's voxels are in the world: the map between world (physical)
 * coordinates and continuous voxel indices.
 *
 * As in vtkImageData, the point of index (i, j, k) is at x = origin + D * diag(spacing) *
 * (i, j, k) with D the direction matrix (the identity for almost every stack); here (i, j, k)
 * counts from the first point of the extent. Voxel i covers [i - 1/2, i + 1/2] in index space,
 * so the volume is the box [-1/2, dim - 1/2] on each axis. The ray caster works in index space
 * but measures every length along a ray in world units, so anisotropic spacing (z five or fifty
 * times x) is respected by construction. VTK-free.
 */
#ifndef confocalVolumeGeometry_h
#define confocalVolumeGeometry_h

#include "confocalVec3.h"

#include <string>

namespace confocal::rendering
{

struct VolumeGeometry
{
  int Dims[3] = { 1, 1, 1 };
  Vec3 Origin; ///< world point of index (0,0,0)
  double IndexToWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; ///< D * diag(spacing)
  double WorldToIndex[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; ///< its inverse
  double VoxelUnit = 1.0; ///< the smallest |spacing|: the unit of SampleDistance
  /// A piece of a larger volume (one MPI rank's, with ghost voxels around it for the
  /// neighbourhood filter and gradients): the index box its rays traverse (its own voxels) and
  /// the whole volume's box, in this geometry's index space (lo, hi per axis). Make() sets both
  /// to the data's box [-1/2, dim - 1/2]; SetPiece() narrows them.
  double Traverse[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  double Whole[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };

  /**
   * Builds the geometry; `direction` (row-major 3 x 3) may be null for the identity. Returns
   * an empty string, or what is wrong: empty or too large dimensions (more than 2^22 voxels on an
   * axis), zero or non-finite spacing, a singular or non-finite direction matrix.
   */
  static std::string Make(const int dims[3], const double firstPoint[3], const double spacing[3],
    const double* direction, VolumeGeometry& geometry);

  /**
   * This data is the point box [ownLo, ownHi] of its own voxels (indices relative to its first
   * point) with ghost voxels around it, in a whole volume whose points are [wholeLo, wholeHi] in
   * the same indices: rays traverse the own voxels' box and the whole box is kept for what spans
   * pieces (aligned trilinear samples, the light from behind). Returns an empty string, or what
   * is wrong (an own box outside the data or the whole box).
   */
  std::string SetPiece(
    const int ownLo[3], const int ownHi[3], const int wholeLo[3], const int wholeHi[3]);
  /// The whole volume of which this is a piece, as a geometry of its own (index 0 at the whole's
  /// first point, nothing but its voxels traversed): the geometry the pieces' pictures are
  /// composed in (confocalPieceCompositing.h).
  VolumeGeometry WholeVolume() const;
  /// The box the rays traverse (lo, hi per axis) in WholeVolume()'s index space.
  void TraverseInWhole(double box[6]) const;
  /// Whether rays traverse less than the whole volume (a piece of it).
  bool IsPiece() const
  {
    for (int k = 0; k < 6; ++k)
    {
      if (this->Traverse[k] != this->Whole[k])
      {
        return true;
      }
    }
    return false;
  }

  Vec3 PointToIndex(const Vec3& x) const { return Apply(this->WorldToIndex, x - this->Origin); }
  Vec3 VectorToIndex(const Vec3& d) const { return Apply(this->WorldToIndex, d); }
  Vec3 IndexToPoint(const Vec3& i) const { return this->Origin + Apply(this->IndexToWorld, i); }

  /// A gradient in index units (value per index step) to world units (value per world unit):
  /// g_world = WorldToIndex^T g_index, i.e. g_index[a] / spacing[a] for an axis-aligned volume.
  Vec3 GradientToWorld(const Vec3& g) const
  {
    Vec3 w;
    for (int r = 0; r < 3; ++r)
    {
      w[r] = this->WorldToIndex[0][r] * g[0] + this->WorldToIndex[1][r] * g[1] +
        this->WorldToIndex[2][r] * g[2];
    }
    return w;
  }

  /// World bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the whole volume's voxel box (the
  /// data's, [-1/2, dim - 1/2], unless this is a piece).
  void Bounds(double bounds[6]) const;
  /// World bounds of the box the rays traverse (the own voxels of a piece; Bounds() otherwise).
  void TraverseBounds(double bounds[6]) const;

  static Vec3 Apply(const double m[3][3], const Vec3& v)
  {
    return Vec3(m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
      m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
      m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]);
  }
};

} // namespace confocal::rendering

#endif

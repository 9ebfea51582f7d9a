#include "confocalVolumeGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace confocal::rendering
{

std::string VolumeGeometry::Make(const int dims[3], const double firstPoint[3],
  const double spacing[3], const double* direction, VolumeGeometry& geometry)
{
  std::ostringstream error;
  constexpr int maximumDimension = 1 << 22; // keeps the Bresenham fixed point exact
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 1 || dims[a] > maximumDimension)
    {
      error << "the volume has " << dims[a] << " points along axis " << a
            << " (1 to 2^22 are supported)";
      return error.str();
    }
    if (!std::isfinite(spacing[a]) || spacing[a] == 0.0 || !std::isfinite(firstPoint[a]))
    {
      error << "the spacing " << spacing[a] << " or origin " << firstPoint[a] << " along axis " << a
            << " is zero or not finite";
      return error.str();
    }
  }
  VolumeGeometry g;
  double voxelUnit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    g.Dims[a] = dims[a];
    g.Origin[a] = firstPoint[a];
    voxelUnit = std::min(voxelUnit, std::abs(spacing[a]));
  }
  g.VoxelUnit = voxelUnit;
  for (int a = 0; a < 3; ++a)
  {
    g.Traverse[2 * a] = g.Whole[2 * a] = -0.5;
    g.Traverse[2 * a + 1] = g.Whole[2 * a + 1] = dims[a] - 0.5;
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = direction ? direction[3 * r + c] : (r == c ? 1.0 : 0.0);
      g.IndexToWorld[r][c] = d * spacing[c];
    }
  }
  // Inverse by the adjugate: the matrix is 3 x 3 and well conditioned for any real stack.
  const auto& m = g.IndexToWorld;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  double scale = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    scale *= std::abs(spacing[a]);
  }
  if (!std::isfinite(det) || !(std::abs(det) > 1e-9 * scale))
  {
    error << "the direction matrix is singular or not finite";
    return error.str();
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      g.WorldToIndex[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  }
  geometry = g;
  return std::string();
}

std::string VolumeGeometry::SetPiece(
  const int ownLo[3], const int ownHi[3], const int wholeLo[3], const int wholeHi[3])
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(0 <= ownLo[a] && ownLo[a] <= ownHi[a] && ownHi[a] < this->Dims[a] &&
          wholeLo[a] <= ownLo[a] && ownHi[a] <= wholeHi[a]))
    {
      std::ostringstream error;
      error << "the own voxels [" << ownLo[a] << ", " << ownHi[a] << "] of axis " << a
            << " are not inside the data [0, " << this->Dims[a] - 1 << "] and the whole volume ["
            << wholeLo[a] << ", " << wholeHi[a] << "]";
      return error.str();
    }
    this->Traverse[2 * a] = ownLo[a] - 0.5;
    this->Traverse[2 * a + 1] = ownHi[a] + 0.5;
    this->Whole[2 * a] = wholeLo[a] - 0.5;
    this->Whole[2 * a + 1] = wholeHi[a] + 0.5;
  }
  return std::string();
}

VolumeGeometry VolumeGeometry::WholeVolume() const
{
  VolumeGeometry whole = *this;
  whole.Origin =
    this->IndexToPoint(Vec3(this->Whole[0] + 0.5, this->Whole[2] + 0.5, this->Whole[4] + 0.5));
  for (int a = 0; a < 3; ++a)
  {
    whole.Dims[a] = static_cast<int>(this->Whole[2 * a + 1] - this->Whole[2 * a]);
    whole.Whole[2 * a] = whole.Traverse[2 * a] = -0.5;
    whole.Whole[2 * a + 1] = whole.Traverse[2 * a + 1] = whole.Dims[a] - 0.5;
  }
  return whole;
}

void VolumeGeometry::TraverseInWhole(double box[6]) const
{
  for (int a = 0; a < 3; ++a)
  {
    const double first = this->Whole[2 * a] + 0.5;
    box[2 * a] = this->Traverse[2 * a] - first;
    box[2 * a + 1] = this->Traverse[2 * a + 1] - first;
  }
}

namespace
{
/// World bounds of the index box (lo, hi per axis) of a geometry.
void BoxBounds(const VolumeGeometry& g, const double box[6], double bounds[6])
{
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = std::numeric_limits<double>::infinity();
    bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    Vec3 index;
    for (int a = 0; a < 3; ++a)
    {
      index[a] = (corner >> a) & 1 ? box[2 * a + 1] : box[2 * a];
    }
    const Vec3 x = g.IndexToPoint(index);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], x[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], x[a]);
    }
  }
}
}

void VolumeGeometry::Bounds(double bounds[6]) const
{
  BoxBounds(*this, this->Whole, bounds);
}

void VolumeGeometry::TraverseBounds(double bounds[6]) const
{
  BoxBounds(*this, this->Traverse, bounds);
}

} // namespace confocal::rendering

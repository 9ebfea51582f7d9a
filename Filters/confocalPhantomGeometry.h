/**
 * @file confocalPhantomGeometry.h
 * @brief The convex shapes of the phantom (ellipsoid, box, capsule): inside test, exact signed
 * distance, and the interval an axis-parallel line cuts out of them.
 *
 * All coordinates are physical (micrometres). A shape is a closed set; IntersectLine() returns
 * the interval that an axis-parallel line cuts out of it (one interval: the shapes are convex).
 * Rasterisation uses lines, ground-truth queries use Contains() and SignedDistance(); both
 * describe the same closed set.
 */
#ifndef confocalPhantomGeometry_h
#define confocalPhantomGeometry_h

#include "confocalVec3.h" // Vec3 (Common/)

#include <array>
#include <cstddef>

namespace confocal::filters
{

/// Row-major 3x3 matrix. For a shape's Rotation, column j is the shape's j-th local axis in
/// world coordinates: world = Center + Rotation * local.
using Mat3 = std::array<double, 9>;

constexpr Mat3 IdentityMatrix = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

/// Rotation about z by yaw, then about the new y by pitch, then about the new x by roll
/// (angles in radians): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 RotationFromAngles(double yaw, double pitch, double roll);
Mat3 Multiply(const Mat3& a, const Mat3& b);

/// Exact Euclidean distance from the point y (local coordinates, any signs) to the surface of
/// the ellipsoid with semi-axes e (any order, all > 0). D. Eberly's robust bisection method
/// ("Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid", 2013).
double DistanceToEllipsoidSurface(const Vec3& semiAxes, const Vec3& y);

class Shape
{
public:
  enum Kind
  {
    Ellipsoid, ///< |diag(1/SemiAxes) R^T (p - Center)| <= 1
    Box,       ///< |(R^T (p - Center))_i| <= HalfSize_i for i = 0, 1, 2
    Capsule    ///< distance from p to the segment [Center, End] <= Radius
  };

  static Shape MakeEllipsoid(const Vec3& center, const Vec3& semiAxes, const Mat3& rotation);
  static Shape MakeSphere(const Vec3& center, double radius);
  static Shape MakeBox(const Vec3& center, const Vec3& halfSize, const Mat3& rotation);
  static Shape MakeCapsule(const Vec3& a, const Vec3& b, double radius);

  Kind GetKind() const { return this->ShapeKind; }
  const Vec3& GetCenter() const { return this->Center; }
  /// Semi-axes (ellipsoid) or half side lengths (box), along the local axes.
  const Vec3& GetHalfSize() const { return this->HalfSize; }
  const Mat3& GetRotation() const { return this->Rotation; }
  const Vec3& GetEnd() const { return this->End; }
  /// Capsule radius, or the radius of a sphere made by MakeSphere() (0 for other shapes).
  double GetRadius() const { return this->Radius; }
  /// Axis-aligned bounding box.
  const Vec3& GetLower() const { return this->Lower; }
  const Vec3& GetUpper() const { return this->Upper; }

  /// Local coordinates R^T (p - Center).
  Vec3 ToLocal(const Vec3& p) const;
  bool Contains(const Vec3& p) const;
  /// Exact signed Euclidean distance to the surface: negative inside, positive outside.
  double SignedDistance(const Vec3& p) const;
  /// The line through `point` parallel to `axis` (0, 1, 2): the interval [t0, t1] of the
  /// axis coordinate inside the shape (point[axis] is ignored); false if empty.
  bool IntersectLine(int axis, const Vec3& point, double& t0, double& t1) const;
  /// Whether that line can meet the bounding box.
  bool LineInBounds(int axis, const Vec3& point) const
  {
    for (std::size_t a = 0; a < 3; ++a)
    {
      if (static_cast<int>(a) != axis && (point[a] < this->Lower[a] || point[a] > this->Upper[a]))
      {
        return false;
      }
    }
    return true;
  }

private:
  void Finish();

  Kind ShapeKind = Ellipsoid;
  Vec3 Center{};
  Vec3 HalfSize{ 1, 1, 1 };
  Mat3 Rotation = IdentityMatrix;
  Vec3 End{};
  double Radius = 0;
  // Ellipsoid quadric Q = R diag(1/a^2) R^T (row-major, symmetric).
  Mat3 Quadric{};
  Vec3 Lower{};
  Vec3 Upper{};
};

} // namespace confocal::filters

#endif

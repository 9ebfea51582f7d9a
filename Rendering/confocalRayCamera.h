/**
 * @file confocalRayCamera.h
 * @brief The camera of the ray caster: one ray per output pixel, parallel or central projection.
 *
 * The camera is described as in vtkCamera: Position (the eye), FocalPoint (what it looks at),
 * ViewUp, ViewAngle (degrees, the vertical opening of the view, or the horizontal one with
 * HorizontalViewAngle) and ParallelScale (half the height of the view in world units, used in
 * parallel projection). All coordinates are world (physical) coordinates.
 *
 * Pixel (i, j) of a W x H image, j = 0 the bottom row as in a vtkImageData, is the ray through
 * the pixel centre (i + 1/2, j + 1/2):
 * - central projection (the paper's eq. 7 with m41..m43 not all 0): the ray starts at the eye
 *   and goes through the point x_ndc * tan(angle_w / 2) * Right + y_ndc * tan(angle_h / 2) * Up
 *   of the image plane at distance 1, with x_ndc = 2 (i + 1/2) / W - 1, y_ndc likewise;
 * - parallel projection (m41 = m42 = m43 = 0): all rays have the view direction and start on the
 *   plane through the eye, at x_ndc * ParallelScale * W/H * Right + y_ndc * ParallelScale * Up.
 * Rays are half-lines (t >= 0): what lies behind the eye, or behind the plane through the eye
 * in parallel projection, is not seen. This is what makes a camera inside the volume work.
 *
 * A render window's camera is given instead by its projection (FromProjection): the matrix
 * from world to normalised device coordinates, as OpenGL draws the window's geometry with it
 * (explicit projection matrices, window centres and tiles included). The ray of pixel (i, j)
 * then goes through the world points of its centre on the near and far planes (NDC z = -1, +1),
 * from the eye (central) or from the plane through the eye (parallel); the W x H pixels cover a
 * rectangle of NDC (the whole viewport, or the part of it the volume covers).
 */
#ifndef confocalRayCamera_h
#define confocalRayCamera_h

#include "confocalVec3.h"

#include <string>

namespace confocal::rendering
{

/// The camera parameters, as in vtkCamera (see the file comment).
struct ViewParameters
{
  Vec3 Position{ 0.0, 0.0, 1.0 };
  Vec3 FocalPoint{ 0.0, 0.0, 0.0 };
  Vec3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0; ///< degrees, in (0, 180); used in central projection
  bool HorizontalViewAngle = false;
  double ParallelScale = 1.0; ///< half-height of the view, world units; parallel projection
  bool ParallelProjection = false;
};

class RayCamera
{
public:
  /// A camera at the origin looking down -z, central projection, one pixel (replace it).
  RayCamera() = default;

  /// Checks the parameters for a W x H image: an empty string when they are usable, otherwise
  /// a sentence saying what is wrong (non-finite values, eye on the focal point, view-up
  /// parallel to the view direction, view angle outside (0, 180), non-positive parallel
  /// scale, empty image).
  static std::string Validate(const ViewParameters& view, int width, int height);

  /// Precondition: Validate(view, width, height) is empty.
  RayCamera(const ViewParameters& view, int width, int height);

  /**
   * The rays of a projection (see the file comment): `ndcToWorld` is the inverse of the
   * world-to-NDC matrix (row-major 4 x 4, column vectors), `eye` the camera position, and the
   * W x H pixels cover NDC [window[0], window[1]] x [window[2], window[3]]. Returns an empty
   * string, or what is wrong (a singular or non-finite matrix, an empty image or window).
   */
  static std::string FromProjection(const double ndcToWorld[16], const Vec3& eye, bool parallel,
    const double window[4], int width, int height, RayCamera& camera);

  /// The ray through the centre of pixel (i, j): its start and its unit direction (world).
  void PixelRay(int i, int j, Vec3& origin, Vec3& direction) const
  {
    if (this->Projected)
    {
      this->ProjectedRay(i, j, origin, direction);
      return;
    }
    const double x = (2.0 * (i + 0.5)) / this->Width - 1.0;
    const double y = (2.0 * (j + 0.5)) / this->Height - 1.0;
    if (this->Parallel)
    {
      origin = this->Eye + (x * this->HalfWidth) * this->Right + (y * this->HalfHeight) * this->Up;
      direction = this->Forward;
    }
    else
    {
      origin = this->Eye;
      direction = Normalized(
        this->Forward + (x * this->HalfWidth) * this->Right + (y * this->HalfHeight) * this->Up);
    }
  }

  bool IsParallel() const { return this->Parallel; }
  /// The orthonormal camera frame: Right = Forward x ViewUp (normalised), Up = Right x Forward.
  const Vec3& GetForward() const { return this->Forward; }
  const Vec3& GetRight() const { return this->Right; }
  const Vec3& GetUp() const { return this->Up; }
  const Vec3& GetEye() const { return this->Eye; }

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

private:
  void ProjectedRay(int i, int j, Vec3& origin, Vec3& direction) const;
  /// The world point of NDC (x, y, z).
  Vec3 Unproject(double x, double y, double z) const;

  Vec3 Eye, Forward{ 0.0, 0.0, -1.0 }, Right{ 1.0, 0.0, 0.0 }, Up{ 0.0, 1.0, 0.0 };
  /// Half the size of the view: tangents of the half angles (central) or world units (parallel).
  double HalfWidth = 1.0;
  double HalfHeight = 1.0;
  int Width = 1;
  int Height = 1;
  bool Parallel = false;
  bool Projected = false;              ///< rays from NdcToWorld (FromProjection)
  double NdcToWorld[16] = {};          ///< row-major
  double Window[4] = { -1, 1, -1, 1 }; ///< the NDC rectangle the pixels cover
};

/**
 * The default view of a volume, like a microscope looking at the stack from above: the eye on
 * the +z side of the box, looking down -z at the box centre, view-up +y (so image x and y are the
 * stack's x and y). The eye is far enough for the box's bounding sphere (radius R) to fit the
 * view: distance R / sin(a / 2) with a the smaller of the vertical and horizontal view angles
 * (as vtkRenderer::ResetCamera); the parallel scale is R, or R * H / W for a tall image.
 * `bounds` = (xmin, xmax, ymin, ymax, zmin, zmax), world units. Keeps the projection type and
 * the view angle of `view`.
 */
ViewParameters FrameBox(const double bounds[6], const ViewParameters& view, int width, int height);

} // namespace confocal::rendering

#endif

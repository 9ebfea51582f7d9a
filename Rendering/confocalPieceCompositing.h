/**
 * @file confocalPieceCompositing.h
 * @brief The image of a whole volume from the images of its pieces (one per MPI rank).
 *
 * A volume cut into boxes of voxels (the pieces) is rendered piece by piece with the same camera:
 * each piece's rays traverse its own voxels only (VolumeGeometry::SetPiece), without the light
 * from behind (I0 = 0). Along a ray the pieces it crosses follow each other in the order of the
 * ray's entry into their boxes (convex boxes that do not overlap), and the modes compose:
 * - BtF and FtB (eq. 5-6), per channel: E = E_front + T_front E_back, T = T_front T_back (and
 *   the channel's own RGB light alike); the light from behind, I0, is added last, T I0, where the
 *   ray crosses the whole volume (everywhere when RenderSettings::BackgroundEverywhere);
 * - MIP: the largest value per channel, the nearer piece's on a tie (the first maximum);
 * - SIP: the sum; AIP: the sum divided by the length of the ray in the whole volume (so the
 *   pieces render AIP as SIP);
 * - FIP: per channel the value of the nearest piece that has a sample above the threshold (a
 *   piece without one has 0 there, and a sample above the threshold is > 0).
 * Depth is the nearest piece's first contributing sample (for MIP of several channels, the
 * nearest depth of the pieces holding the channels' maxima: an approximation, exact for one
 * channel). The composed pixels equal the whole volume's rendering up to the summation order
 * (and Bresenham's sample lengths, which depend on the piece: docs/distributed.md). VTK-free.
 */
#ifndef confocalPieceCompositing_h
#define confocalPieceCompositing_h

#include "confocalRayCamera.h"
#include "confocalRenderSettings.h"
#include "confocalVolumeGeometry.h"

#include <vector>

namespace confocal::rendering
{

/// One piece's image: the buffers of a RenderTarget (Transmittance and ChannelRgb required for
/// the compositing modes, Depth optional) and the piece's box of own voxels, in the index space
/// of the whole volume's geometry (lo, hi per axis: points +/- 1/2).
struct PieceImage
{
  const float* Intensity = nullptr;
  const float* Transmittance = nullptr;
  const float* ChannelRgb = nullptr;
  const float* Depth = nullptr;
  double Box[6] = { 0, 0, 0, 0, 0, 0 };
};

/// The settings a piece renders with for ComposePieces: `settings` without the light from
/// behind (I0, added once when composed) and AIP as SIP (divided by the whole ray's length when
/// composed).
inline RenderSettings PieceSettings(const RenderSettings& settings)
{
  RenderSettings piece = settings;
  piece.BackgroundIntensity = 0.0f;
  if (piece.Mode == ProjectionMode::AverageIntensity)
  {
    piece.Mode = ProjectionMode::SumIntensity;
  }
  return piece;
}

/**
 * Composes `pieces` (each target.Width x target.Height pixels of `camera`, rendered with
 * PieceSettings(settings)) into `target` (Intensity, Rgba, and Depth if both
 * the target and every piece have it), `whole` being the whole volume's geometry.
 */
void ComposePieces(const VolumeGeometry& whole, const RayCamera& camera,
  const RenderSettings& settings, const std::vector<PieceImage>& pieces,
  const RenderTarget& target);

/**
 * Two pieces' images (rendered as ComposePieces wants them) as the image of one piece whose
 * box is the union of theirs (`box`), into `target`'s Intensity, Transmittance, ChannelRgb and
 * Depth (target.Width x target.Height, as the pieces; they may be `first`'s buffers: each pixel
 * is read before it is written): what rendering the union would have given
 * (FIP: a channel's first value above the threshold, or 0; MIP: the larger maximum, the nearer
 * piece's on a tie). The union must be a box (neighbouring z slabs with the same x and y
 * extents), so that along every ray the pieces of one merged image follow each other: a
 * composition in steps (a tree of ranks) then gives the picture ComposePieces of all the pieces
 * gives, up to float rounding, and for MIP of several channels up to its depth (an
 * approximation either way).
 */
void MergePieces(const VolumeGeometry& whole, const RayCamera& camera,
  const RenderSettings& settings, const PieceImage& first, const PieceImage& second,
  const RenderTarget& target, double box[6]);

} // namespace confocal::rendering

#endif

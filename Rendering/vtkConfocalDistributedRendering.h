/**
 * @class vtkConfocalDistributedRendering
 * @brief One picture from N MPI ranks that each hold a piece of the volume (the ray-cast
 * filter's, and the volume mapper's when IceT cannot compose it).
 *
 * Under `mpirun -np N pvbatch` (or pvserver) ParaView asks piece p of N of every output on rank
 * p. The filter then asks its input for the same piece with the ghost slices its neighbourhoods
 * need (vtkConfocalRayCastEngine::GhostLevels), renders only the voxels the rank owns
 * (vtkConfocalPieces::OwnVoxels) without the light from behind and AIP as SIP, and this class
 * brings the ranks' float partial images to rank 0 through the global
 * vtkMultiProcessController, composed in ray order by confocalPieceCompositing, every mode (the
 * over operator of eq. 5-6 for BtF/FtB, max for MIP, sums for SIP/AIP, nearest for FIP): in a
 * tree of ranks for z slabs, else all gathered on rank 0. Rank 0 outputs the picture; the other
 * ranks an empty image. Every step that could fail on one rank is agreed on by all first, so
 * that no rank waits for another forever. Private to the Rendering module.
 */
#ifndef vtkConfocalDistributedRendering_h
#define vtkConfocalDistributedRendering_h

#include "confocalRayCamera.h"
#include "confocalRenderSettings.h"
#include "confocalVolumeGeometry.h"

#include <string>
#include <vector>

class vtkInformation;
class vtkMultiProcessController;

class vtkConfocalDistributedRendering
{
public:
  /// The controller of the ranks rendering the pieces of `outInfo`'s request together, or null
  /// when the request is for one piece (or its pieces are not one per rank of the global
  /// controller: streaming in one process renders the whole volume).
  static vtkMultiProcessController* ControllerFor(vtkInformation* outInfo);

  /// Whether every rank is ok (`ok` here); an all-reduce.
  static bool AllOk(vtkMultiProcessController* controller, bool ok);

  /// The union over the ranks of per-channel value ranges (`ranges[2 c]`, `ranges[2 c + 1]`) and
  /// the largest channel count; an all-reduce.
  static void Unite(vtkMultiProcessController* controller, int& channels, double ranges[]);

  /// One rank's partial image (Intensity, Transmittance, ChannelRgb, Depth of `width` x
  /// `height` pixels of `channels`) and its own voxels' box in the whole volume's index space.
  /// The buffers are laid out as the packet the ranks send one another (6 floats for the box,
  /// then the buffers in that order), so that sending it copies nothing.
  struct Partial
  {
    std::vector<float> Packet;
    /// The other ranks' pictures this rank receives (rank 0, and the ranks that merge). Kept
    /// with the Partial from frame to frame, like Packet, so that no frame pays for fresh pages.
    std::vector<float> Received;
    double Box[6] = { 0, -1, 0, -1, 0, -1 };
    int Width = 0, Height = 0, Channels = 0; ///< (set by Allocate)
    /// Allocates an empty piece's picture: no light, fully transparent, no depth.
    void Allocate(int width, int height, int channels);
    /// The buffers to render into (and the image's size); Rgba and MaxDistance are the caller's.
    confocal::rendering::RenderTarget Target();
  };

  /// Composes every rank's `partial` into `target` on rank 0 (rank 0's only; the other ranks'
  /// target is not written). `whole` is the whole volume's geometry (needed on every rank that
  /// holds voxels). Z slabs of more than two ranks compose in a tree of ranks, each merging two
  /// neighbouring groups' pictures (confocal::rendering::MergePieces), so that no rank holds
  /// more than two pictures; other cuts are gathered on rank 0 and composed there.
  static void Compose(vtkMultiProcessController* controller,
    const confocal::rendering::VolumeGeometry& whole, const confocal::rendering::RayCamera& camera,
    const confocal::rendering::RenderSettings& settings, Partial& partial,
    const confocal::rendering::RenderTarget& target);
};

#endif

/**
 * @class vtkConfocalDistributedRendering
 * @brief The ray-cast filter's picture from N MPI ranks that each hold a piece of the volume.
 *
 * Under `mpirun -np N pvbatch` (or pvserver) ParaView asks piece p of N of every output on rank
 * p. The filter then asks its input for the same piece with the ghost slices its neighbourhoods
 * need (vtkConfocalRayCastEngine::GhostLevels), renders only the voxels the rank owns
 * (vtkConfocalPieces::OwnVoxels) without the light from behind and AIP as SIP, and this class
 * gathers the ranks' float partial images on rank 0 through the global
 * vtkMultiProcessController, where confocalPieceCompositing composes them in ray order, every
 * mode (the over operator of eq. 5-6 for BtF/FtB, max for MIP, sums for SIP/AIP, nearest for
 * FIP). Rank 0 outputs the picture; the other ranks an empty image. Every step that could fail
 * on one rank is agreed on by all first, so that no rank waits for another forever. Private to
 * the Rendering module.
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
  struct Partial
  {
    std::vector<float> Intensity, Transmittance, ChannelRgb, Depth;
    double Box[6] = { 0, -1, 0, -1, 0, -1 };
    void Allocate(int width, int height, int channels);
  };

  /// Gathers every rank's `partial` on rank 0 and composes them there into `target` (rank 0's
  /// only; the other ranks' target is not written). `whole` is the whole volume's geometry.
  static void Compose(vtkMultiProcessController* controller,
    const confocal::rendering::VolumeGeometry& whole, const confocal::rendering::RayCamera& camera,
    const confocal::rendering::RenderSettings& settings, const Partial& partial,
    const confocal::rendering::RenderTarget& target);
};

#endif

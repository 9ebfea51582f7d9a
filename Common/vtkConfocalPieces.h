/**
 * @class vtkConfocalPieces
 * @brief Which voxels each piece of a distributed stack holds: z slabs, with ghost slices.
 *
 * Under N MPI ranks ParaView asks every source for piece p of N with g ghost levels
 * (UPDATE_PIECE_NUMBER, UPDATE_NUMBER_OF_PIECES, UPDATE_NUMBER_OF_GHOST_LEVELS). For a source
 * that declares CAN_PRODUCE_SUB_EXTENT, VTK 9.1/9.2's executive cuts the extent itself and then
 * marks ghost points by its block split whatever the split mode asked
 * (vtkStreamingDemandDrivenPipeline::ExecuteDataEnd). A confocal stack is read page by page, so
 * our sources cut into z slabs themselves (each rank reads only the pages of its slab and the
 * ghost slices around it) and mark the ghosts of their slabs; the consumers that need their own
 * voxels (the ray-cast filter, the volume representation) find them with the same Split().
 */
#ifndef vtkConfocalPieces_h
#define vtkConfocalPieces_h

#include "ConfocalDVRCommonModule.h" // for export macro

class vtkImageData;
class vtkInformation;

class CONFOCALDVRCOMMON_EXPORT vtkConfocalPieces
{
public:
  /// A piece's own voxels and the voxels it holds with its ghosts (point extents). An empty
  /// piece (more pieces than slices) has Empty set and empty extents.
  struct Extents
  {
    int Own[6];
    int WithGhosts[6];
    int GhostLevels;
    bool Empty;
  };

  /// Piece `piece` of `pieces` of the extent `all`, cut into z slabs by vtkExtentTranslator's
  /// Z_SLAB_MODE (neighbours share their boundary slice of points, VTK's convention), grown by
  /// `ghostLevels` slices within `all`.
  static Extents Split(const int all[6], int piece, int pieces, int ghostLevels);

  /// The piece a consumer asks of a source: from the source's output information (the update
  /// extent of all pieces, the piece, the number of pieces and the ghost levels).
  static Extents Requested(vtkInformation* outInfo);

  /// Marks as ghosts (vtkGhostType, DUPLICATEPOINT / DUPLICATECELL) the points and cells of
  /// `data` outside `own`, when the piece has ghosts; records the ghost levels in its
  /// information.
  static void MarkGhosts(vtkImageData* data, const Extents& piece);

  /**
   * The voxels (points) a piece of the volume `whole` owns, from the piece's data: the box of
   * its points that are not ghosts (all of them without a ghost array), less the boundary slice
   * it shares with the next piece on each axis, so that every voxel has one owner whatever
   * source cut the volume (ours in z slabs, VTK's in blocks). False for an empty piece.
   */
  static bool OwnVoxels(vtkImageData* data, const int whole[6], int own[6]);
};

#endif

#include "vtkConfocalPieces.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

vtkConfocalPieces::Extents vtkConfocalPieces::Split(
  const int all[6], int piece, int pieces, int ghostLevels)
{
  Extents e{};
  e.GhostLevels = pieces > 1 ? std::max(0, ghostLevels) : 0;
  std::copy(all, all + 6, e.Own);
  std::copy(all, all + 6, e.WithGhosts);
  e.Empty = all[0] > all[1] || all[2] > all[3] || all[4] > all[5] || piece < 0 || piece >= pieces;
  if (!e.Empty && pieces > 1)
  {
    // VTK's convention: neighbouring slabs share their boundary slice of points, so that
    // every cell has one owner.
    int whole[6];
    std::copy(all, all + 6, whole);
    vtkNew<vtkExtentTranslator> translator;
    translator->PieceToExtentThreadSafe(
      piece, pieces, 0, whole, e.Own, vtkExtentTranslator::Z_SLAB_MODE, 0);
    translator->PieceToExtentThreadSafe(
      piece, pieces, e.GhostLevels, whole, e.WithGhosts, vtkExtentTranslator::Z_SLAB_MODE, 0);
    e.Empty = e.Own[4] > e.Own[5] || e.Own[4] > all[5] || e.Own[5] < all[4];
  }
  if (e.Empty)
  {
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    std::copy(empty, empty + 6, e.Own);
    std::copy(empty, empty + 6, e.WithGhosts);
    e.GhostLevels = 0;
  }
  return e;
}

vtkConfocalPieces::Extents vtkConfocalPieces::Requested(vtkInformation* outInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  int all[6] = { 0, -1, 0, -1, 0, -1 };
  if (outInfo->Has(SDDP::UPDATE_EXTENT()))
  {
    outInfo->Get(SDDP::UPDATE_EXTENT(), all);
  }
  else if (outInfo->Has(SDDP::WHOLE_EXTENT()))
  {
    outInfo->Get(SDDP::WHOLE_EXTENT(), all);
  }
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  const int piece =
    outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  const int ghosts = pieces > 1 && outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  return Split(all, piece, pieces, ghosts);
}

void vtkConfocalPieces::MarkGhosts(vtkImageData* data, const Extents& piece)
{
  if (piece.Empty || piece.GhostLevels < 1)
  {
    return;
  }
  int own[6];
  std::copy(piece.Own, piece.Own + 6, own);
  data->GenerateGhostArray(own);
  data->GetInformation()->Set(vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS(), piece.GhostLevels);
}

bool vtkConfocalPieces::OwnVoxels(vtkImageData* data, const int whole[6], int own[6])
{
  int extent[6];
  data->GetExtent(extent);
  if (extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5])
  {
    return false;
  }
  // The points that are not ghosts: a box (VTK's and our sources mark ghosts outside a box).
  int box[6] = { extent[1] + 1, extent[0] - 1, extent[3] + 1, extent[2] - 1, extent[5] + 1,
    extent[4] - 1 };
  vtkUnsignedCharArray* ghosts = data->GetPointGhostArray();
  if (!ghosts)
  {
    std::copy(extent, extent + 6, box);
  }
  else
  {
    const unsigned char* g = ghosts->GetPointer(0);
    vtkIdType id = 0;
    for (int k = extent[4]; k <= extent[5]; ++k)
    {
      for (int j = extent[2]; j <= extent[3]; ++j)
      {
        for (int i = extent[0]; i <= extent[1]; ++i, ++id)
        {
          if (!(g[id] & vtkDataSetAttributes::DUPLICATEPOINT))
          {
            const int ijk[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              box[2 * a] = std::min(box[2 * a], ijk[a]);
              box[2 * a + 1] = std::max(box[2 * a + 1], ijk[a]);
            }
          }
        }
      }
    }
    if (box[0] > box[1])
    {
      return false;
    }
  }
  // A shared boundary slice of points belongs to the piece after it.
  for (int a = 0; a < 3; ++a)
  {
    own[2 * a] = box[2 * a];
    own[2 * a + 1] = box[2 * a + 1] < whole[2 * a + 1] ? box[2 * a + 1] - 1 : box[2 * a + 1];
    if (own[2 * a] > own[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

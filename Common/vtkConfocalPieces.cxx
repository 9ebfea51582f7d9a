#include "vtkConfocalPieces.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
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

namespace
{
/**
 * The ghost flags of one kind of element (points or cells) of the box `extent` whose own
 * elements are the box `own` (inclusive index ranges per axis): `flag` outside `own`, 0 inside,
 * the elements in VTK's order (x fastest). The own part of a row is one range, so every row is
 * at most three fills: what vtkDataSet::GenerateGhostArray gives element by element, at the cost
 * of a memset (it took 0.7 s of a 1.9 s slab of 800 x 800 x 51 voxels).
 */
void FillGhostFlags(unsigned char* flags, const int extent[6], const int own[6], unsigned char flag)
{
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const int i0 = std::min(std::max(own[0], extent[0]), extent[1] + 1);
  const int i1 = std::max(std::min(own[1], extent[1]), i0 - 1);
  const vtkIdType before = i0 - extent[0], inside = i1 - i0 + 1, after = nx - before - inside;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j, flags += nx)
    {
      if (k < own[4] || k > own[5] || j < own[2] || j > own[3])
      {
        std::fill(flags, flags + nx, flag);
        continue;
      }
      std::fill(flags, flags + before, flag);
      std::fill(flags + before, flags + before + inside, static_cast<unsigned char>(0));
      std::fill(flags + before + inside, flags + before + inside + after, flag);
    }
  }
}

vtkSmartPointer<vtkUnsignedCharArray> GhostArray(vtkIdType count)
{
  auto ghosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfValues(count);
  return ghosts;
}
}

void vtkConfocalPieces::MarkGhosts(vtkImageData* data, const Extents& piece)
{
  if (piece.Empty || piece.GhostLevels < 1)
  {
    return;
  }
  int extent[6];
  data->GetExtent(extent);
  const bool ownIsAll = std::equal(extent, extent + 6, piece.Own);
  if (!ownIsAll)
  {
    if (data->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) ||
      data->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
    {
      // Flags already there are kept (VTK ors its flags in).
      int own[6];
      std::copy(piece.Own, piece.Own + 6, own);
      data->GenerateGhostArray(own);
    }
    else
    {
      // Points: outside the own box. Cells (by their first corner), as VTK counts them: those
      // from the own box's first point to before its last along each axis, an axis of one
      // point counting as one cell.
      vtkSmartPointer<vtkUnsignedCharArray> points = GhostArray(data->GetNumberOfPoints());
      FillGhostFlags(
        points->GetPointer(0), extent, piece.Own, vtkDataSetAttributes::DUPLICATEPOINT);
      int cells[6], ownCells[6];
      for (int a = 0; a < 3; ++a)
      {
        const bool flat = extent[2 * a] == extent[2 * a + 1];
        cells[2 * a] = extent[2 * a];
        cells[2 * a + 1] = flat ? extent[2 * a] : extent[2 * a + 1] - 1;
        ownCells[2 * a] = piece.Own[2 * a];
        ownCells[2 * a + 1] = flat ? piece.Own[2 * a + 1] : piece.Own[2 * a + 1] - 1;
      }
      vtkSmartPointer<vtkUnsignedCharArray> cellFlags = GhostArray(data->GetNumberOfCells());
      FillGhostFlags(
        cellFlags->GetPointer(0), cells, ownCells, vtkDataSetAttributes::DUPLICATECELL);
      data->GetPointData()->AddArray(points);
      data->GetCellData()->AddArray(cellFlags);
    }
  }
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
    // Row by row: the own points of a row are found from its two ends, and a row that starts
    // with a ghost is first tested whole with one pass that vectorises (every point's flag read
    // one by one took 0.05 s of each rendering of a 2-rank tobacco-100 slab).
    const unsigned char* g = ghosts->GetPointer(0);
    const vtkIdType nx = extent[1] - extent[0] + 1;
    constexpr unsigned char ghost = vtkDataSetAttributes::DUPLICATEPOINT;
    for (int k = extent[4]; k <= extent[5]; ++k)
    {
      for (int j = extent[2]; j <= extent[3]; ++j, g += nx)
      {
        if (g[0] & ghost)
        {
          unsigned char all = ghost;
          for (vtkIdType i = 0; i < nx; ++i)
          {
            all = static_cast<unsigned char>(all & g[i]);
          }
          if (all & ghost)
          {
            continue; // (every point of the row is a ghost)
          }
        }
        vtkIdType first = 0, last = nx - 1;
        while (g[first] & ghost)
        {
          ++first;
        }
        while (g[last] & ghost)
        {
          --last;
        }
        box[0] = std::min(box[0], extent[0] + static_cast<int>(first));
        box[1] = std::max(box[1], extent[0] + static_cast<int>(last));
        box[2] = std::min(box[2], j);
        box[3] = std::max(box[3], j);
        box[4] = std::min(box[4], k);
        box[5] = std::max(box[5], k);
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

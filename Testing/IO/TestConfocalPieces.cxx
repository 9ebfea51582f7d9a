// Tests of vtkConfocalPieces (Common): the ghost flags MarkGhosts writes are VTK's own
// (vtkDataSet::GenerateGhostArray, the oracle), for z slabs of a stack and for other boxes.
#include "vtkConfocalPieces.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace
{
vtkUnsignedCharArray* Ghosts(vtkDataSetAttributes* attributes)
{
  return vtkUnsignedCharArray::SafeDownCast(
    attributes->GetArray(vtkDataSetAttributes::GhostArrayName()));
}

// MarkGhosts on one image of `extent`, VTK's GenerateGhostArray on another: the same flags.
void ExpectVTKGhosts(const int extent[6], const int own[6], int ghostLevels)
{
  const std::string box = "extent " + std::to_string(extent[0]) + ".." + std::to_string(extent[1]) +
    " " + std::to_string(extent[2]) + ".." + std::to_string(extent[3]) + " " +
    std::to_string(extent[4]) + ".." + std::to_string(extent[5]) + ", own " +
    std::to_string(own[0]) + ".." + std::to_string(own[1]) + " " + std::to_string(own[2]) + ".." +
    std::to_string(own[3]) + " " + std::to_string(own[4]) + ".." + std::to_string(own[5]);
  SCOPED_TRACE(box);
  vtkNew<vtkImageData> ours, theirs;
  ours->SetExtent(const_cast<int*>(extent));
  theirs->SetExtent(const_cast<int*>(extent));
  vtkConfocalPieces::Extents piece{};
  std::copy(own, own + 6, piece.Own);
  std::copy(extent, extent + 6, piece.WithGhosts);
  piece.GhostLevels = ghostLevels;
  piece.Empty = false;
  vtkConfocalPieces::MarkGhosts(ours, piece);
  int zero[6];
  std::copy(own, own + 6, zero);
  theirs->GenerateGhostArray(zero);
  EXPECT_EQ(ours->GetInformation()->Get(vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS()), ghostLevels);
  for (int kind = 0; kind < 2; ++kind)
  {
    vtkUnsignedCharArray* mine =
      Ghosts(kind ? static_cast<vtkDataSetAttributes*>(ours->GetCellData()) : ours->GetPointData());
    vtkUnsignedCharArray* vtk = Ghosts(
      kind ? static_cast<vtkDataSetAttributes*>(theirs->GetCellData()) : theirs->GetPointData());
    SCOPED_TRACE(kind ? "cells" : "points");
    ASSERT_EQ(mine == nullptr, vtk == nullptr);
    if (!vtk)
    {
      continue;
    }
    ASSERT_EQ(mine->GetNumberOfValues(), vtk->GetNumberOfValues());
    vtkIdType differ = 0, ghosts = 0;
    for (vtkIdType i = 0; i < vtk->GetNumberOfValues(); ++i)
    {
      differ += mine->GetValue(i) != vtk->GetValue(i);
      ghosts += vtk->GetValue(i) != 0;
    }
    EXPECT_EQ(differ, 0) << ghosts << " ghosts of " << vtk->GetNumberOfValues();
  }
}
}

TEST(ConfocalPieces, GhostFlagsOfZSlabsAreVTKs)
{
  const int all[6] = { 0, 6, 0, 4, 0, 9 };
  int checked = 0;
  for (int pieces = 2; pieces <= 4; ++pieces)
  {
    for (int ghosts = 1; ghosts <= 2; ++ghosts)
    {
      for (int p = 0; p < pieces; ++p)
      {
        const vtkConfocalPieces::Extents piece = vtkConfocalPieces::Split(all, p, pieces, ghosts);
        ASSERT_FALSE(piece.Empty);
        ExpectVTKGhosts(piece.WithGhosts, piece.Own, ghosts);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 18);
}

TEST(ConfocalPieces, GhostFlagsOfOtherBoxesAreVTKs)
{
  // Own boxes cut along x and y too, flat axes (one slice, one row), an own box of one slice
  // (no own cells across it), an extent not starting at 0.
  const int cases[][2][6] = {
    { { 0, 7, 0, 5, 0, 4 }, { 2, 5, 1, 5, 0, 3 } },
    { { 3, 9, -2, 4, 5, 8 }, { 3, 6, 0, 4, 6, 8 } },
    { { 0, 7, 0, 5, 2, 2 }, { 1, 6, 0, 3, 2, 2 } },
    { { 0, 0, 0, 5, 0, 6 }, { 0, 0, 0, 5, 2, 4 } },
    { { 0, 7, 0, 5, 0, 6 }, { 0, 7, 0, 5, 3, 3 } },
    { { 0, 7, 0, 5, 0, 6 }, { 0, 7, 0, 5, 0, 6 } },
  };
  for (const auto& c : cases)
  {
    ExpectVTKGhosts(c[0], c[1], 1);
  }
}

TEST(ConfocalPieces, OwnVoxelsAreTheBoxOfThePointsThatAreNoGhosts)
{
  const int whole[6] = { 0, 70, 0, 9, 0, 11 };
  // z slabs as the sources mark them, then hand-made flags: the own box inside in x and y, a
  // single own point, and no own point.
  for (int pieces = 2; pieces <= 3; ++pieces)
  {
    for (int p = 0; p < pieces; ++p)
    {
      const vtkConfocalPieces::Extents piece = vtkConfocalPieces::Split(whole, p, pieces, 2);
      vtkNew<vtkImageData> data;
      data->SetExtent(const_cast<int*>(piece.WithGhosts));
      vtkConfocalPieces::MarkGhosts(data, piece);
      int own[6];
      ASSERT_TRUE(vtkConfocalPieces::OwnVoxels(data, whole, own));
      for (int e = 0; e < 4; ++e)
      {
        EXPECT_EQ(own[e], e % 2 ? whole[e] : 0) << "piece " << p << " of " << pieces;
      }
      // (the slab's own points less the slice it shares with the next piece)
      EXPECT_EQ(own[4], piece.Own[4]);
      EXPECT_EQ(own[5], p + 1 < pieces ? piece.Own[5] - 1 : piece.Own[5]);
    }
  }
  const int boxes[][6] = { { 3, 66, 2, 7, 1, 10 }, { 70, 70, 0, 0, 5, 5 }, { 0, 0, 9, 9, 0, 0 },
    { 64, 69, 1, 1, 2, 9 } };
  for (const auto& b : boxes)
  {
    vtkConfocalPieces::Extents piece{};
    std::copy(whole, whole + 6, piece.WithGhosts);
    std::copy(b, b + 6, piece.Own);
    piece.GhostLevels = 1;
    vtkNew<vtkImageData> data;
    data->SetExtent(const_cast<int*>(whole));
    vtkConfocalPieces::MarkGhosts(data, piece);
    // The points that are no ghosts are the box b; along each axis its last slice of points is
    // shared with a next piece unless it is the whole extent's last.
    int own[6], expected[6];
    bool holds = true;
    for (int a = 0; a < 3; ++a)
    {
      expected[2 * a] = b[2 * a];
      expected[2 * a + 1] = b[2 * a + 1] < whole[2 * a + 1] ? b[2 * a + 1] - 1 : b[2 * a + 1];
      holds = holds && expected[2 * a] <= expected[2 * a + 1];
    }
    ASSERT_EQ(vtkConfocalPieces::OwnVoxels(data, whole, own), holds) << "box " << b[0];
    for (int e = 0; e < 6 && holds; ++e)
    {
      EXPECT_EQ(own[e], expected[e]) << "box " << b[0] << ".." << b[1] << ", bound " << e;
    }
  }
  vtkNew<vtkImageData> none;
  none->SetExtent(const_cast<int*>(whole));
  vtkNew<vtkUnsignedCharArray> all;
  all->SetName(vtkDataSetAttributes::GhostArrayName());
  all->SetNumberOfValues(none->GetNumberOfPoints());
  all->FillValue(vtkDataSetAttributes::DUPLICATEPOINT);
  none->GetPointData()->AddArray(all);
  int own[6];
  EXPECT_FALSE(vtkConfocalPieces::OwnVoxels(none, whole, own));
}

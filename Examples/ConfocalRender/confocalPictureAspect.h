/**
 * @file confocalPictureAspect.h
 * @brief Side projections written with the specimen's proportions: the rows of a picture
 * resampled so that they are as far apart as its columns.
 *
 * A projection along y of a stack with 0.0225 µm pixels and 0.125 µm slices has one row per
 * slice: written one pixel per voxel, its depth is squashed 5.6 times. PhysicalRowCount() gives
 * the number of rows that makes the row pitch (nearly) the column pitch, ResampleRows() computes
 * them with a tent filter one output row wide: linear interpolation between the two nearest
 * rows when rows are added, an average over the rows an output row covers when they are
 * removed, with the image's edges clamped (as PIL's Image.resize with BILINEAR does, which the
 * tests use as the oracle). VTK-free.
 */
#ifndef confocalPictureAspect_h
#define confocalPictureAspect_h

#include <vector>

namespace confocal
{

/// The number of rows (at least 1) that `rows` rows `rowPitch` apart span when they are
/// `columnPitch` apart: round(rows * rowPitch / columnPitch). Pitches must be > 0.
int PhysicalRowCount(int rows, double rowPitch, double columnPitch);

/// Resamples a picture of `width` x `rows` pixels of `components` floats (row after row,
/// pixels interleaved) to `outRows` rows with the tent filter above; `out` is resized.
/// `rows` and `outRows` must be >= 1.
void ResampleRows(const std::vector<float>& in, int width, int rows, int components, int outRows,
  std::vector<float>& out);

} // namespace confocal

#endif

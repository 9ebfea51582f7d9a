// Tests of vtkConfocalChannelRanges (Common): every channel's finite range in one pass equals
// VTK's vtkDataArray::GetFiniteRange (the oracle) for the voxel types of stacks, with NaN and
// infinities, a channel without finite values, and more tuples than one chunk on 1 and 2 threads.
#include "vtkConfocalChannelRanges.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace
{
// A deterministic spread of values: the extremes sit at chosen tuples, far from chunk edges.
template <class Array>
void Fill(Array* array, int channels, vtkIdType tuples, double low, double high)
{
  array->SetNumberOfComponents(channels);
  array->SetNumberOfTuples(tuples);
  std::uint32_t state = 12345u;
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    for (int c = 0; c < channels; ++c)
    {
      state = state * 1664525u + 1013904223u;
      const double u = (state >> 8) / 16777216.0; // [0, 1)
      const double middle = 0.25 * (3.0 * low + high) + 0.5 * (high - low) * u;
      array->SetTypedComponent(t, c, static_cast<typename Array::ValueType>(middle));
    }
  }
  // Channel c's extremes at tuples depending on c, one of them in the last, partial chunk.
  for (int c = 0; c < channels; ++c)
  {
    array->SetTypedComponent(
      (tuples / 3 + 7 * c) % tuples, c, static_cast<typename Array::ValueType>(low));
    array->SetTypedComponent(tuples - 1 - c, c, static_cast<typename Array::ValueType>(high));
  }
}

void ExpectVTKRanges(vtkDataArray* array)
{
  const int channels = array->GetNumberOfComponents();
  for (int threads : { 1, 2 })
  {
    SCOPED_TRACE(std::string(array->GetClassName()) + ", threads " + std::to_string(threads));
    vtkSMPTools::Initialize(threads);
    std::vector<double> ours(2 * static_cast<std::size_t>(channels));
    vtkConfocalChannelRanges::Compute(array, ours.data());
    for (int c = 0; c < channels; ++c)
    {
      double theirs[2];
      array->GetFiniteRange(theirs, c);
      if (theirs[0] > theirs[1])
      {
        EXPECT_GT(ours[2 * c], ours[2 * c + 1]) << "channel " << c << " has no finite values";
        continue;
      }
      EXPECT_EQ(ours[2 * c], theirs[0]) << "channel " << c;
      EXPECT_EQ(ours[2 * c + 1], theirs[1]) << "channel " << c;
    }
  }
  vtkSMPTools::Initialize(0);
}
}

TEST(ConfocalChannelRanges, IntegerStacksEqualVTKsFiniteRange)
{
  const vtkIdType tuples = 3 * (vtkIdType(1) << 20) + 12345; // 4 chunks, the last partial
  vtkNew<vtkUnsignedCharArray> bytes;
  Fill(bytes.Get(), 3, tuples, 3.0, 250.0);
  ExpectVTKRanges(bytes);
  vtkNew<vtkUnsignedShortArray> words;
  Fill(words.Get(), 2, tuples, 100.0, 4000.0);
  ExpectVTKRanges(words);
  vtkNew<vtkShortArray> signedWords;
  Fill(signedWords.Get(), 1, 1000, -300.0, 200.0);
  ExpectVTKRanges(signedWords);
}

TEST(ConfocalChannelRanges, FloatStacksLeaveOutNaNAndInfinities)
{
  const vtkIdType tuples = (vtkIdType(1) << 20) + 99;
  vtkNew<vtkFloatArray> floats;
  Fill(floats.Get(), 3, tuples, -0.5, 2.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  floats->SetTypedComponent(0, 0, nan);
  floats->SetTypedComponent(5, 0, inf);
  floats->SetTypedComponent(6, 1, -inf);
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    floats->SetTypedComponent(t, 2, t % 2 ? nan : inf); // channel 2: no finite value
  }
  ExpectVTKRanges(floats);
  std::vector<double> ours(6);
  vtkConfocalChannelRanges::Compute(floats, ours.data());
  EXPECT_EQ(ours[0], -0.5);
  EXPECT_EQ(ours[1], 2.0);
  EXPECT_GT(ours[4], ours[5]);

  vtkNew<vtkDoubleArray> doubles;
  Fill(doubles.Get(), 2, 5000, 1e-3, 7.25);
  ExpectVTKRanges(doubles);
}

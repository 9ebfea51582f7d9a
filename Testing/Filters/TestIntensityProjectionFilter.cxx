// Tests of vtkIntensityProjectionFilter against a brute-force projection (ImageJ's Z Project:
// TestIntensityProjectionImageJ.cxx).
#include "vtkIntensityProjectionFilter.h"

#include "ProjectionTestVolumes.h"

#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using confocal_test::MakeVolume;

// The brute-force projection of one output pixel (a, b are indices along the remaining axes).
double BruteForce(vtkImageData* image, int mode, int axis, int lo, int hi, double threshold,
  bool fromHighEnd, int a, int b, int c)
{
  int ext[6];
  image->GetExtent(ext);
  const int u = axis == 0 ? 1 : 0;
  const int v = axis == 2 ? 1 : 2;
  double maximum = -std::numeric_limits<double>::infinity();
  double sum = 0;
  double first = 0;
  bool found = false;
  for (int step = 0; step <= hi - lo; ++step)
  {
    const int w = fromHighEnd ? hi - step : lo + step;
    int ijk[3];
    ijk[axis] = w;
    ijk[u] = a;
    ijk[v] = b;
    const double value = image->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], c);
    maximum = std::max(maximum, value);
    sum += value;
    if (!found && value > threshold)
    {
      first = value;
      found = true;
    }
  }
  switch (mode)
  {
    case vtkIntensityProjectionFilter::FIRST:
      return first;
    case vtkIntensityProjectionFilter::MAXIMUM:
      return maximum;
    case vtkIntensityProjectionFilter::SUM:
      return sum;
    default:
      return sum / (hi - lo + 1);
  }
}

struct Case
{
  int Type;
  int Components;
  int Mode;
  int Axis;
};

class ProjectionAgainstBruteForce : public ::testing::TestWithParam<Case>
{
};

TEST_P(ProjectionAgainstBruteForce, EveryPixelMatches)
{
  const Case param = GetParam();
  auto image = MakeVolume(param.Type, 13, 11, 9, param.Components);
  int ext[6];
  image->GetExtent(ext);

  // Whole range, then a slab; FIP also from the high end with a threshold.
  struct Slab
  {
    int Lo, Hi;
    bool FromHighEnd;
    double Threshold;
  };
  const Slab slabs[] = { { VTK_INT_MIN, VTK_INT_MAX, false, 0.0 },
    { ext[2 * param.Axis] + 2, ext[2 * param.Axis] + 5, true, 1000.5 },
    { ext[2 * param.Axis] + 3, ext[2 * param.Axis] + 3, false, 0.0 } };
  for (const Slab& slab : slabs)
  {
    vtkNew<vtkIntensityProjectionFilter> filter;
    filter->SetInputData(image);
    filter->SetMode(param.Mode);
    filter->SetAxis(param.Axis);
    filter->SetSlabRange(slab.Lo, slab.Hi);
    filter->SetThreshold(param.Type == VTK_FLOAT ? slab.Threshold / 1000 : slab.Threshold);
    filter->SetFromHighEnd(slab.FromHighEnd);
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    const int lo = std::max(slab.Lo, ext[2 * param.Axis]);
    const int hi = std::min(slab.Hi, ext[2 * param.Axis + 1]);

    // Geometry: the axis collapsed to index 0 at the slab centre; spacing unchanged.
    int outExt[6];
    out->GetExtent(outExt);
    EXPECT_EQ(outExt[2 * param.Axis], 0);
    EXPECT_EQ(outExt[2 * param.Axis + 1], 0);
    const double* origin = out->GetOrigin();
    EXPECT_DOUBLE_EQ(origin[param.Axis],
      image->GetOrigin()[param.Axis] + image->GetSpacing()[param.Axis] * 0.5 * (lo + hi));
    EXPECT_DOUBLE_EQ(out->GetSpacing()[param.Axis], image->GetSpacing()[param.Axis]);

    vtkDataArray* scalars = out->GetPointData()->GetScalars();
    ASSERT_NE(scalars, nullptr);
    EXPECT_STREQ(scalars->GetName(), vtkConfocalStackMetadata::IntensityArrayName);
    EXPECT_EQ(scalars->GetNumberOfComponents(), param.Components);
    const bool keepsType = param.Mode == vtkIntensityProjectionFilter::FIRST ||
      param.Mode == vtkIntensityProjectionFilter::MAXIMUM;
    EXPECT_EQ(scalars->GetDataType(), keepsType ? param.Type : VTK_DOUBLE);

    const int u = param.Axis == 0 ? 1 : 0;
    const int v = param.Axis == 2 ? 1 : 2;
    for (int b = ext[2 * v]; b <= ext[2 * v + 1]; ++b)
    {
      for (int a = ext[2 * u]; a <= ext[2 * u + 1]; ++a)
      {
        int ijk[3];
        ijk[param.Axis] = 0;
        ijk[u] = a;
        ijk[v] = b;
        for (int c = 0; c < param.Components; ++c)
        {
          const double expected = BruteForce(image, param.Mode, param.Axis, lo, hi,
            filter->GetThreshold(), slab.FromHighEnd, a, b, c);
          const double actual = out->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], c);
          if (param.Type == VTK_FLOAT && !keepsType)
          {
            ASSERT_NEAR(actual, expected, 1e-12 * std::max(1.0, std::abs(expected)));
          }
          else
          {
            ASSERT_EQ(actual, expected) << "pixel " << a << "," << b << " channel " << c;
          }
        }
      }
    }
  }
}

std::vector<Case> AllCases()
{
  std::vector<Case> cases;
  for (int type : { VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT, VTK_FLOAT })
  {
    for (int components : { 1, 3 })
    {
      for (int mode = 0; mode <= 3; ++mode)
      {
        for (int axis = 0; axis <= 2; ++axis)
        {
          cases.push_back({ type, components, mode, axis });
        }
      }
    }
  }
  return cases;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& test)
{
  std::ostringstream name;
  name << vtkImageScalarTypeNameMacro(test.param.Type) << "_c" << test.param.Components << "_"
       << vtkIntensityProjectionFilter::GetModeAsString(test.param.Mode) << "_axis"
       << test.param.Axis;
  std::string text = name.str();
  std::replace(text.begin(), text.end(), ' ', '_');
  return text;
}

INSTANTIATE_TEST_SUITE_P(
  AllTypesModesAxes, ProjectionAgainstBruteForce, ::testing::ValuesIn(AllCases()), CaseName);

TEST(IntensityProjection, SumDoesNotOverflow)
{
  // 70000 slices of 65535 sum to 4.59e9 > 2^32: exact in 64-bit accumulation.
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 1, 70000);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* values = static_cast<unsigned short*>(image->GetScalarPointer());
  std::fill(values, values + 2 * 70000, static_cast<unsigned short>(65535));
  vtkNew<vtkIntensityProjectionFilter> filter;
  filter->SetInputData(image);
  filter->SetModeToSum();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), 65535.0 * 70000.0);
  filter->SetModeToAverage();
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(1, 0, 0, 0), 65535.0);
}

TEST(IntensityProjection, SumsAtTheEdgesOfTheNarrowAccumulators)
{
  // The largest magnitude of each type, over slab lengths on both sides of where 16-bit
  // (8-bit data) and 32-bit (16-bit data) accumulators stop being exact: 255 * 257 = 2^16 - 1,
  // 128 * 256 = 2^15, 65535 * 65537 = 2^32 - 1, 32768 * 65536 = 2^31.
  struct Edge
  {
    int Type;
    double Value;
    int Slices;
  };
  for (const Edge& edge :
    { Edge{ VTK_UNSIGNED_CHAR, 255, 257 }, Edge{ VTK_UNSIGNED_CHAR, 255, 258 },
      Edge{ VTK_SIGNED_CHAR, -128, 255 }, Edge{ VTK_SIGNED_CHAR, -128, 256 },
      Edge{ VTK_UNSIGNED_SHORT, 65535, 65537 }, Edge{ VTK_UNSIGNED_SHORT, 65535, 65538 },
      Edge{ VTK_SHORT, -32768, 65535 }, Edge{ VTK_SHORT, -32768, 65536 } })
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(1, 1, edge.Slices);
    image->AllocateScalars(edge.Type, 1);
    image->GetPointData()->GetScalars()->Fill(edge.Value);
    vtkNew<vtkIntensityProjectionFilter> filter;
    filter->SetInputData(image);
    filter->SetModeToSum();
    filter->Update();
    EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), edge.Value * edge.Slices)
      << edge.Slices << " slices of type " << edge.Type;
  }
}

TEST(IntensityProjection, FirstWithoutHitIsZeroAndNegativeThresholdHitsFirstSlice)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(1, 1, 4);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  const unsigned char column[4] = { 0, 7, 3, 9 };
  std::copy(column, column + 4, static_cast<unsigned char*>(image->GetScalarPointer()));
  vtkNew<vtkIntensityProjectionFilter> filter;
  filter->SetInputData(image);
  filter->SetModeToFirst();
  filter->SetThreshold(9);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), 0.0);
  filter->SetThreshold(-1);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), 0.0); // slice 0 is 0
  filter->SetThreshold(6.5);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), 7.0);
  filter->FromHighEndOn();
  filter->SetThreshold(0);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0), 9.0);
}

TEST(IntensityProjection, SameBytesForOneAndTwoThreads)
{
  auto image = MakeVolume(VTK_UNSIGNED_SHORT, 64, 57, 31, 2);
  std::vector<double> results[2];
  for (int run = 0; run < 2; ++run)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ run == 0 ? 1 : 2 },
      [&]
      {
        vtkNew<vtkIntensityProjectionFilter> filter;
        filter->SetInputData(image);
        filter->SetModeToAverage();
        filter->Update();
        vtkDataArray* scalars = filter->GetOutput()->GetPointData()->GetScalars();
        for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
        {
          results[run].push_back(scalars->GetVariantValue(i).ToDouble());
        }
      });
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(IntensityProjection, EmptySlabIsAnError)
{
  auto image = MakeVolume(VTK_UNSIGNED_CHAR, 4, 4, 4, 1);
  vtkNew<vtkIntensityProjectionFilter> filter;
  filter->SetInputData(image);
  filter->SetSlabRange(100, 200);
  filter->GetExecutive(); // errors go to the output window; the pipeline must report failure
  vtkObject::GlobalWarningDisplayOff();
  filter->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

} // namespace

// What the reader tests share: one fixture read and checked against its oracle (voxels,
// spacing, unit, channels and their colours, bits, kind, time interval), with no warning.
#ifndef ConfocalReaderTestUtilities_h
#define ConfocalReaderTestUtilities_h

#include "ConfocalIOTestUtilities.h"

#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace confocal_test
{

inline int VTKTypeOf(const std::string& dtype)
{
  if (dtype == "uint8")
    return VTK_UNSIGNED_CHAR;
  if (dtype == "int8")
    return VTK_SIGNED_CHAR;
  if (dtype == "uint16")
    return VTK_UNSIGNED_SHORT;
  if (dtype == "int16")
    return VTK_SHORT;
  if (dtype == "uint32")
    return VTK_UNSIGNED_INT;
  if (dtype == "int32")
    return VTK_INT;
  if (dtype == "float32")
    return VTK_FLOAT;
  return VTK_DOUBLE;
}

inline void ExpectSpacing(const double* got, const double* want)
{
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(got[i], want[i], 1e-9 * std::max(1.0, std::fabs(want[i]))) << "axis " << i;
  }
}

inline void ExpectColors(const std::vector<std::array<double, 3>>& got,
  const std::vector<std::array<double, 3>>& want, int firstChannel = 0)
{
  ASSERT_LE(got.size() + static_cast<std::size_t>(firstChannel), want.size());
  for (std::size_t c = 0; c < got.size(); ++c)
  {
    const auto& w = want[c + static_cast<std::size_t>(firstChannel)];
    for (int k = 0; k < 3; ++k)
    {
      if (std::isnan(w[k]))
      {
        EXPECT_TRUE(std::isnan(got[c][k])) << "channel " << c << " has a colour";
      }
      else
      {
        EXPECT_NEAR(got[c][k], w[k], 1e-12) << "channel " << c << " component " << k;
      }
    }
  }
}

// Reads `file` (all channels, time point t) and checks everything against oracle `base`.
inline void CheckFile(const std::string& file, const std::string& base, int t = 0)
{
  SCOPED_TRACE(file);
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected(base, e));
  vtkNew<vtkConfocalStackReader> reader;
  MessageCatcher messages(reader);
  reader->SetFileName(file.c_str());
  reader->SetTimePoint(t);
  reader->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.LastError();
  EXPECT_TRUE(messages.Warnings.empty()) << MessageCatcher::Strip(messages.Warnings[0]);

  EXPECT_EQ(reader->GetNumberOfChannels(), e.C);
  EXPECT_EQ(reader->GetNumberOfSlices(), e.Z);
  EXPECT_EQ(reader->GetNumberOfTimePoints(), e.T);
  EXPECT_EQ(reader->GetDataScalarType(), VTKTypeOf(e.DType));
  EXPECT_EQ(reader->GetSpacingUnit(), e.Unit);
  EXPECT_EQ(reader->GetSignificantBits(), e.Bits);
  EXPECT_EQ(reader->GetStackKind(), e.Kind);
  EXPECT_EQ(reader->GetTimeInterval(), e.Interval);
  for (int c = 0; c < e.C; ++c)
  {
    double rgb[3];
    EXPECT_EQ(
      reader->GetChannelColor(c, rgb), !std::isnan(e.Colors[static_cast<std::size_t>(c)][0]))
      << "channel " << c;
  }

  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], e.X);
  EXPECT_EQ(dims[1], e.Y);
  EXPECT_EQ(dims[2], e.Z);
  ExpectSpacing(image->GetSpacing(), e.Spacing);
  const double* origin = image->GetOrigin();
  EXPECT_EQ(origin[0], 0.0);
  EXPECT_EQ(origin[1], 0.0);
  EXPECT_EQ(origin[2], 0.0);

  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_STREQ(scalars->GetName(), vtkConfocalStackMetadata::IntensityArrayName);
  EXPECT_EQ(scalars->GetNumberOfComponents(), e.C);
  EXPECT_EQ(scalars->GetDataType(), VTKTypeOf(e.DType));

  const vtkConfocalStackMetadata md = vtkConfocalStackMetadata::ReadFrom(image, e.C);
  EXPECT_EQ(md.ChannelNames, e.Channels);
  ExpectColors(md.ChannelColors, e.Colors);
  EXPECT_EQ(md.SpacingUnit, e.Unit);
  EXPECT_EQ(md.SignificantBits, e.Bits);
  for (int c = 0; c < e.C; ++c)
  {
    ASSERT_NE(scalars->GetComponentName(c), nullptr);
    EXPECT_EQ(scalars->GetComponentName(c), e.Channels[static_cast<std::size_t>(c)]);
  }
  EXPECT_EQ(CompareVoxels(image, e, t), static_cast<std::size_t>(e.X) * e.Y * e.Z * e.C);
}

} // namespace confocal_test

#endif

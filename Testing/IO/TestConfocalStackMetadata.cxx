// Tests of vtkConfocalStackMetadata (the stack layout in field data) and vtkConfocalThreads.
#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalThreads.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

TEST(ConfocalStackMetadata, RoundTripThroughFieldDataAndComponentNames)
{
  vtkConfocalStackMetadata metadata;
  metadata.ChannelNames = { "nucleus", "structures" };
  metadata.SpacingUnit = "um";
  metadata.SignificantBits = 12;
  vtkNew<vtkImageData> image;
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(2);
  metadata.WriteTo(image, scalars);

  EXPECT_STREQ(scalars->GetComponentName(0), "nucleus");
  EXPECT_STREQ(scalars->GetComponentName(1), "structures");
  auto* names = vtkStringArray::SafeDownCast(
    image->GetFieldData()->GetAbstractArray(vtkConfocalStackMetadata::ChannelNamesArrayName));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetNumberOfValues(), 2);

  const vtkConfocalStackMetadata back = vtkConfocalStackMetadata::ReadFrom(image, 3);
  ASSERT_EQ(back.ChannelNames.size(), 3u);
  EXPECT_EQ(back.ChannelNames[1], "structures");
  EXPECT_EQ(back.ChannelNames[2], "channel 2"); // more channels than stored names
  EXPECT_EQ(back.SpacingUnit, "um");
  EXPECT_EQ(back.SignificantBits, 12);
}

TEST(ConfocalStackMetadata, ChannelColors)
{
  const double none = std::nan("");
  vtkConfocalStackMetadata metadata;
  metadata.ChannelNames = { "mCherry", "DIC" };
  metadata.ChannelColors = { { 1.0, 0.0, 0.5 }, { none, none, none } };
  vtkNew<vtkImageData> image;
  metadata.WriteTo(image);
  auto* colors = vtkDoubleArray::SafeDownCast(
    image->GetFieldData()->GetAbstractArray(vtkConfocalStackMetadata::ChannelColorsArrayName));
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 3);
  EXPECT_EQ(colors->GetNumberOfTuples(), 2);

  const vtkConfocalStackMetadata back = vtkConfocalStackMetadata::ReadFrom(image, 3);
  ASSERT_EQ(back.ChannelColors.size(), 3u);
  EXPECT_TRUE(back.HasChannelColor(0));
  EXPECT_EQ(back.ChannelColors[0], (std::array<double, 3>{ 1.0, 0.0, 0.5 }));
  EXPECT_FALSE(back.HasChannelColor(1));
  EXPECT_FALSE(back.HasChannelColor(2)); // more channels than stored colours
  EXPECT_FALSE(back.HasChannelColor(-1));

  // For drawing an array: the colours only when there is one per component.
  const auto drawn = vtkConfocalStackMetadata::ChannelColorsFor(image, 2);
  ASSERT_EQ(drawn.size(), 2u);
  EXPECT_EQ(drawn[0], (std::array<double, 3>{ 1.0, 0.0, 0.5 }));
  EXPECT_TRUE(std::isnan(drawn[1][0]));
  for (const int components : { 1, 3 })
  {
    const auto other = vtkConfocalStackMetadata::ChannelColorsFor(image, components);
    ASSERT_EQ(other.size(), static_cast<std::size_t>(components));
    EXPECT_TRUE(std::isnan(other[0][0])) << components << " components are not the channels";
  }
  EXPECT_TRUE(std::isnan(vtkConfocalStackMetadata::ChannelColorsFor(nullptr, 1)[0][0]));

  // Written again without colours: the earlier ones do not linger.
  metadata.ChannelColors.clear();
  metadata.WriteTo(image);
  EXPECT_EQ(
    image->GetFieldData()->GetAbstractArray(vtkConfocalStackMetadata::ChannelColorsArrayName),
    nullptr);
  EXPECT_FALSE(vtkConfocalStackMetadata::ReadFrom(image, 2).HasChannelColor(0));
}

TEST(ConfocalStackMetadata, DefaultsWithoutFieldData)
{
  vtkNew<vtkImageData> image;
  const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(image, 1);
  EXPECT_EQ(metadata.ChannelNames.front(), "channel 0");
  EXPECT_EQ(metadata.SpacingUnit, "pixel");
  EXPECT_EQ(metadata.SignificantBits, 0);
  EXPECT_FALSE(metadata.HasChannelColor(0));
  EXPECT_EQ(vtkConfocalStackMetadata::ReadFrom(nullptr, 2).ChannelNames.size(), 2u);
}

TEST(ConfocalThreads, ParallelBackendUnlessTheUserChose)
{
  // The test main already called UseParallelBackend(); calling again is harmless.
  const char* backend = vtkConfocalThreads::UseParallelBackend();
  EXPECT_STREQ(backend, vtkSMPTools::GetBackend());
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    EXPECT_STRNE(backend, "Sequential");
  }
}

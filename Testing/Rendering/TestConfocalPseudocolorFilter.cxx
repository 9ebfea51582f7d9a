// Tests of vtkConfocalPseudocolorFilter: windows and channel mixing against hand-computed values.
#include "vtkConfocalPseudocolorFilter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

namespace
{
// A 1000 x 1 image with two channels: channel 0 = i (a ramp), channel 1 = 999 - i.
vtkNew<vtkImageData> MakeRamp()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(1000, 1, 1);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 2);
  for (int i = 0; i < 1000; ++i)
  {
    image->SetScalarComponentFromDouble(i, 0, 0, 0, i);
    image->SetScalarComponentFromDouble(i, 0, 0, 1, 999 - i);
  }
  return image;
}

float Rgb(vtkImageData* image, int i, int k)
{
  return static_cast<float>(image->GetPointData()->GetScalars()->GetComponent(i, k));
}
} // namespace

TEST(ConfocalPseudocolor, FixedWindowsMixRedAndGreen)
{
  auto image = MakeRamp();
  vtkNew<vtkConfocalPseudocolorFilter> filter;
  filter->SetInputData(image);
  filter->AutoWindowOff();
  filter->SetChannelWindow(0, 100, 300);
  filter->SetChannelWindow(1, 0, 999);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  ASSERT_EQ(out->GetPointData()->GetScalars()->GetNumberOfComponents(), 3);
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "RGB");
  // Two channels default to red (nucleus) and green (other structures).
  EXPECT_FLOAT_EQ(Rgb(out, 50, 0), 0.0f);  // below the window
  EXPECT_FLOAT_EQ(Rgb(out, 200, 0), 0.5f); // (200 - 100) / 200
  EXPECT_FLOAT_EQ(Rgb(out, 700, 0), 1.0f); // above: clamped
  EXPECT_FLOAT_EQ(Rgb(out, 200, 1), static_cast<float>(799.0 / 999.0));
  EXPECT_FLOAT_EQ(Rgb(out, 200, 2), 0.0f);
}

TEST(ConfocalPseudocolor, AutomaticWindowUsesPercentiles)
{
  auto image = MakeRamp();
  vtkNew<vtkConfocalPseudocolorFilter> filter;
  filter->SetInputData(image);
  filter->SetLowPercentile(10);
  filter->SetHighPercentile(90);
  filter->Update();
  // The p-th percentile of 0..999 by nearest rank on (n - 1) p / 100: 99.9 -> 100, 899.1 -> 899.
  EXPECT_DOUBLE_EQ(filter->GetUsedWindow(0)[0], 100.0);
  EXPECT_DOUBLE_EQ(filter->GetUsedWindow(0)[1], 899.0);
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), 500, 0), static_cast<float>(400.0 / 799.0));
}

TEST(ConfocalPseudocolor, ColoursAddAndClampAndHiddenChannelsVanish)
{
  auto image = MakeRamp();
  vtkNew<vtkConfocalPseudocolorFilter> filter;
  filter->SetInputData(image);
  filter->AutoWindowOff();
  filter->SetChannelWindow(0, 0, 999);
  filter->SetChannelWindow(1, 0, 999);
  filter->SetChannelColor(0, 1, 1, 0); // yellow
  filter->SetChannelColor(1, 0, 1, 1); // cyan
  filter->Update();
  const int i = 600;
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), i, 0), static_cast<float>(i / 999.0));
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), i, 1), 1.0f); // 600/999 + 399/999 = 1
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), i, 2), static_cast<float>((999 - i) / 999.0));
  filter->SetChannelVisibility(1, false);
  filter->Update();
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), i, 2), 0.0f);
  EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), i, 1), static_cast<float>(i / 999.0));
}

TEST(ConfocalPseudocolor, ConstantImageIsAStepNotNaN)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  image->GetPointData()->GetScalars()->Fill(7);
  vtkNew<vtkConfocalPseudocolorFilter> filter;
  filter->SetInputData(image);
  filter->Update();
  // An empty window [7, 7]: values are not above the low end, so the picture is black, never NaN.
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_FLOAT_EQ(Rgb(filter->GetOutput(), 5, k), 0.0f);
  }
}

// Tests of vtkConfocalPseudocolorFilter: windows and channel mixing against hand-computed values;
// the channel colours of palette, LSM and OME stacks (written by tifffile and ImageJ) against
// the colours write_fixtures.py computed from tifffile's reading of the files.
#include "vtkConfocalPseudocolorFilter.h"

#include "ConfocalIOTestUtilities.h"
#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackReader.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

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

// The largest R, G and B of the filter's output.
std::array<double, 3> RgbMaximum(vtkImageData* image)
{
  std::array<double, 3> top{ { 0, 0, 0 } };
  vtkDataArray* rgb = image->GetPointData()->GetScalars();
  for (int k = 0; k < 3; ++k)
  {
    top[static_cast<std::size_t>(k)] = rgb->GetRange(k)[1];
  }
  return top;
}

// Reads fixture `file` and colours it with the filter (windows: each channel's min to max, so
// that its brightest voxel is its full colour), showing one channel at a time: the RGB maximum
// must be that channel's colour in the oracle `base` (tifffile's reading), or, where the file
// gives none, its default (grey alone; red, green, blue, ... of several).
void ExpectFileColours(const std::string& file, const std::string& base)
{
  SCOPED_TRACE(file);
  confocal_test::Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected(base, e));
  ASSERT_EQ(static_cast<int>(e.Colors.size()), e.C);
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(confocal_test::Fixture(file).c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetPointData()->GetScalars()->GetNumberOfComponents(), e.C);
  static const std::array<double, 3> defaults[] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int c = 0; c < e.C; ++c)
  {
    SCOPED_TRACE("channel " + std::to_string(c));
    vtkNew<vtkConfocalPseudocolorFilter> filter;
    filter->SetInputConnection(reader->GetOutputPort());
    filter->AutoWindowOff();
    for (int other = 0; other < e.C; ++other)
    {
      filter->SetChannelVisibility(other, other == c);
    }
    filter->Update();
    std::array<double, 3> want = e.Colors[static_cast<std::size_t>(c)];
    if (std::isnan(want[0]))
    {
      want = e.C == 1 ? std::array<double, 3>{ { 1, 1, 1 } } : defaults[c % 3];
    }
    const std::array<double, 3> got = RgbMaximum(filter->GetOutput());
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(got[static_cast<std::size_t>(k)], want[static_cast<std::size_t>(k)], 1e-6)
        << "component " << k;
    }
  }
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

TEST(ConfocalPseudocolor, ChannelColoursOfTheFile)
{
  // tifffile-written palettes (a green 16-bit ramp, a scrambled LUT whose brightest entry is not
  // its last, a LUT on grey 16-bit pages, a grey palette: no colour), a TiffWriter-built LSM
  // with ChannelColors, OME Channel Colors with a channel without one (the default blue).
  for (const char* base :
    { "pal_green16", "pal_scrambled", "pal_lut_on_grey16", "pal_grey_ij", "ome_colors.ome" })
  {
    ExpectFileColours(std::string(base) + ".tif", base);
  }
  ExpectFileColours("lsm_tw_3ch.lsm", "lsm_tw_3ch");
}

#ifdef CONFOCAL_IMAGEJ_FIXTURES
TEST(ConfocalPseudocolor, ChannelColoursOfImageJPalettes)
{
  // Saved by ImageJ 1.53t (write_imagej_fixtures.py): a composite's Magenta and Cyan LUTs, the
  // Green LUT of an 8-bit palette stack and of 16-bit grey pages, Fire, an inverted grey LUT.
  for (const char* base :
    { "ij_composite8", "ij_green8", "ij_green16", "ij_fire8", "ij_inverted8" })
  {
    ExpectFileColours(std::string("imagej/") + base + ".tif", std::string("imagej/") + base);
  }
}
#endif

TEST(ConfocalPseudocolor, ColoursSetWinOverTheFilesAndMismatchedColoursAreIgnored)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(confocal_test::Fixture("pal_green16.tif").c_str());
  vtkNew<vtkConfocalPseudocolorFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->AutoWindowOff();
  filter->SetChannelColor(0, 1, 0, 1);
  filter->Update();
  const std::array<double, 3> magenta{ { 1, 0, 1 } };
  EXPECT_EQ(RgbMaximum(filter->GetOutput()), magenta);
  filter->RemoveAllChannelColors(); // back to the file's green
  filter->Update();
  const std::array<double, 3> green{ { 0, 1, 0 } };
  EXPECT_EQ(RgbMaximum(filter->GetOutput()), green);

  // Colours for 3 channels on a 2-component array: not these channels' colours.
  auto image = MakeRamp();
  vtkNew<vtkDoubleArray> colours;
  colours->SetName(vtkConfocalStackMetadata::ChannelColorsArrayName);
  colours->SetNumberOfComponents(3);
  for (int c = 0; c < 3; ++c)
  {
    colours->InsertNextTuple3(0, 0, 1);
  }
  image->GetFieldData()->AddArray(colours);
  vtkNew<vtkConfocalPseudocolorFilter> ramp;
  ramp->SetInputData(image);
  ramp->AutoWindowOff();
  ramp->SetChannelVisibility(1, false);
  ramp->Update();
  const std::array<double, 3> red{ { 1, 0, 0 } };
  EXPECT_EQ(RgbMaximum(ramp->GetOutput()), red);
}

// ImageJ 1.53t (headless, under Xvfb) opens what vtkConfocalStackWriter wrote with the same
// voxel size, channels, slices and voxels. Labelled "imagej" (ImageJ starts in about 0.5-2 s).
#include "ConfocalWriterTestUtilities.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace confocal_test;

// ImageJ 1.53t itself (headless): the same voxel size, channels, slices and voxels.
TEST(ConfocalStackWriter, ImageJOpensTheHyperstack)
{
  const double spacing[3] = { 0.4, 0.35, 2.5 };
  auto image = MakeStack(VTK_UNSIGNED_CHAR, 10, 6, 4, 3, spacing, "um");
  const std::string file = Temp("writer_imagej.tif");
  ASSERT_EQ(Write(image, file), 1);
  const std::string macro = Temp("writer_imagej.ijm");
  std::ofstream(macro) << "open(\"" << file << "\");\n"
                       << "getVoxelSize(w, h, d, unit);\n"
                       << "print(\"voxel \" + w + \" \" + h + \" \" + d + \" \" + unit);\n"
                       << "getDimensions(width, height, channels, slices, frames);\n"
                       << "print(\"dims \" + width + \" \" + height + \" \" + channels + \" \" + "
                          "slices + \" \" + frames);\n"
                       << "print(\"bits \" + bitDepth());\n"
                       << "Stack.setPosition(3, 2, 1);\n"
                       << "print(\"pixel \" + getPixel(7, 1));\n";
  int status = 0;
  const std::string out = RunCommand(std::string(CONFOCAL_XVFB_RUN) + " -a " + CONFOCAL_JAVA +
      " -jar " + CONFOCAL_IMAGEJ_JAR + " -batch " + macro + " 2>&1",
    status);
  ASSERT_EQ(status, 0) << out;
  const auto m = Lines(out);
  ASSERT_TRUE(m.count("voxel")) << out;
  std::istringstream voxel(m.at("voxel"));
  double w = 0, h = 0, d = 0;
  std::string unit;
  voxel >> w >> h >> d >> unit;
  EXPECT_NEAR(w, 0.4, 1e-6);
  EXPECT_NEAR(h, 0.35, 1e-6);
  EXPECT_NEAR(d, 2.5, 1e-9);
  EXPECT_EQ(unit, "microns");
  EXPECT_EQ(m.at("dims"), "10 6 3 4 1");
  EXPECT_EQ(m.at("bits"), "8");
  // ImageJ's (x=7, y=1) from the top of channel 3 (1-based), slice 2 is VTK (7, 6-1-1, 1), c 2.
  const vtkIdType id = (static_cast<vtkIdType>(1) * 6 + (6 - 1 - 1)) * 10 + 7;
  EXPECT_EQ(std::stod(m.at("pixel")), image->GetPointData()->GetScalars()->GetComponent(id, 2));
}

// vtkConfocalStackReader on palette (LUT) stacks that ImageJ 1.53t itself saved
// (write_imagej_fixtures.py): an 8-bit stack with the Green LUT and ImageJ's escaped micro sign,
// Fire, a 16-bit stack with the Green LUT (grey pages carrying a ColorMap), a Magenta/Cyan
// composite (channel LUTs in IJMetadata), an inverted grey LUT. Voxels as tifffile reads them,
// the calibration ImageJ stored, colours from the LUTs tifffile reads.
#include "ConfocalReaderTestUtilities.h"

#include <gtest/gtest.h>

using confocal_test::CheckFile;
using confocal_test::Fixture;

TEST(ConfocalStackReaderImageJ, PaletteStacksSavedByImageJ)
{
  for (const char* base :
    { "ij_green8", "ij_fire8", "ij_green16", "ij_composite8", "ij_inverted8" })
  {
    const std::string name = std::string("imagej/") + base;
    CheckFile(Fixture(name + ".tif"), name);
  }
}

// vtkIntensityProjectionFilter against ImageJ 1.53t's Z Project (max, average, sum) on the same
// TIFF, run headless under xvfb-run (the tools found by Testing/CMakeLists.txt; the test is Not
// Run without them).
#include "vtkIntensityProjectionFilter.h"

#include "ProjectionTestVolumes.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using confocal_test::MakeVolume;

// ImageJ 1.53t's Image > Stacks > Z Project on the same TIFF: max, average and sum.
TEST(IntensityProjection, AgreesWithImageJZProject)
{
  const int nx = 37, ny = 23, nz = 11;
  auto image = MakeVolume(VTK_UNSIGNED_SHORT, nx, ny, nz, 1);
  const std::string dir = CONFOCAL_TEST_TEMP_DIR;
  const std::string tiff = dir + "/zproject_u16.tif";
  {
    // One page per slice, uncompressed: ImageJ 1.53t misreads OIIO's default deflate with a
    // horizontal predictor for 16-bit data.
    auto out = OIIO::ImageOutput::create(tiff);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(nx, ny, 1, OIIO::TypeDesc::UINT16);
    spec.attribute("compression", "none");
    std::vector<OIIO::ImageSpec> specs(nz, spec);
    ASSERT_TRUE(out->open(tiff, nz, specs.data())) << out->geterror();
    const auto* data = static_cast<const unsigned short*>(image->GetScalarPointer());
    for (int z = 0; z < nz; ++z)
    {
      if (z > 0)
      {
        ASSERT_TRUE(out->open(tiff, spec, OIIO::ImageOutput::AppendSubimage));
      }
      ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, data + z * nx * ny));
    }
    out->close();
  }
  const std::string macro = dir + "/zproject.ijm";
  const char* projections[3][2] = { { "Max Intensity", "max" }, { "Average Intensity", "avg" },
    { "Sum Slices", "sum" } };
  {
    std::ofstream m(macro);
    m << "setBatchMode(true);\n";
    for (auto& p : projections)
    {
      m << "open(\"" << tiff << "\");\n"
        << "run(\"Z Project...\", \"projection=[" << p[0] << "]\");\n"
        << "f = File.open(\"" << dir << "/zproject_" << p[1] << ".txt\");\n"
        << "for (y = 0; y < getHeight(); y++) for (x = 0; x < getWidth(); x++)"
        << " print(f, d2s(getPixel(x, y), 9));\n"
        << "File.close(f);\n"
        << "close(\"*\");\n";
    }
  }
  for (auto& p : projections)
  {
    std::remove((dir + "/zproject_" + p[1] + ".txt").c_str());
  }
  const std::string command = std::string(CONFOCAL_XVFB_RUN) + " -a " + CONFOCAL_JAVA +
    " -Djava.awt.headless=false -jar " + CONFOCAL_IMAGEJ_JAR + " -batch " + macro + " > " + dir +
    "/zproject_imagej.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const int modes[3] = { vtkIntensityProjectionFilter::MAXIMUM,
    vtkIntensityProjectionFilter::AVERAGE, vtkIntensityProjectionFilter::SUM };
  for (int k = 0; k < 3; ++k)
  {
    std::ifstream text(dir + "/zproject_" + projections[k][1] + ".txt");
    ASSERT_TRUE(text.good()) << "ImageJ wrote no " << projections[k][1] << " projection";
    std::vector<double> imagej;
    double value;
    while (text >> value)
    {
      imagej.push_back(value);
    }
    ASSERT_EQ(imagej.size(), static_cast<size_t>(nx * ny));

    vtkNew<vtkIntensityProjectionFilter> filter;
    filter->SetInputData(image);
    filter->SetMode(modes[k]);
    filter->Update();
    vtkDataArray* ours = filter->GetOutput()->GetPointData()->GetScalars();
    for (int i = 0; i < nx * ny; ++i)
    {
      // Max and sum (32-bit float, exact for these integers) must agree exactly. ImageJ rounds
      // the average of a 16-bit stack to 16 bits, hence 0.5. (Its average of a 32-bit stack is
      // no oracle: ImageJ 1.53t leaves out the last slice and divides by n - 1, e.g. 3250 / 10
      // for a column of 11 values summing to 3353, while Sum Slices gives 3353.)
      const double tolerance = modes[k] == vtkIntensityProjectionFilter::AVERAGE ? 0.5 : 0.0;
      ASSERT_NEAR(ours->GetComponent(i, 0), imagej[static_cast<size_t>(i)], tolerance)
        << projections[k][0] << " at pixel " << i;
    }
  }
}
} // namespace

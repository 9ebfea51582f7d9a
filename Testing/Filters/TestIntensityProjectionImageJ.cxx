// vtkIntensityProjectionFilter against ImageJ 1.53t's Z Project (max, average, sum) on the same
// TIFF, run headless under xvfb-run.
#include "vtkIntensityProjectionFilter.h"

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
// A deterministic pseudo-random volume with sparse bright voxels and many zeros, so that FIP
// and thresholds have something to find.
vtkSmartPointer<vtkImageData> MakeVolume(int type, int nx, int ny, int nz, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(2, 2 + nx - 1, -1, -1 + ny - 1, 5, 5 + nz - 1); // a non-zero extent origin
  image->SetSpacing(0.5, 0.25, 2.0);
  image->SetOrigin(10, 20, 30);
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::uint64_t state = 12345;
  const double maxValue = type == VTK_UNSIGNED_CHAR ? 255 : 4095;
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    double value = u < 0.6 ? 0.0 : std::floor((u - 0.6) / 0.4 * maxValue);
    if (type == VTK_FLOAT)
    {
      value = u < 0.6 ? 0.0 : (u - 0.6) * 3.7;
    }
    scalars->SetVariantValue(i, value);
  }
  return image;
}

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
  const std::string command =
    "xvfb-run -a java -Djava.awt.headless=false -jar /usr/share/java/ij.jar -batch " + macro +
    " > " + dir + "/zproject_imagej.log 2>&1";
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

// vtkConfocalStackWriter: round trip through vtkConfocalStackReader, the bytes as tifffile reads
// them (ImageJ metadata, resolution rationals, voxels), and errors that leave no file behind.
// ImageJ's own reading is TestConfocalStackWriterImageJ (label "imagej").
#include "ConfocalWriterTestUtilities.h"

#include "vtkConfocalStackReader.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace confocal_test;

TEST(ConfocalStackWriter, RoundTripThroughTheReader)
{
  const double spacing[3] = { 0.31, 0.27, 1.24 };
  struct Case
  {
    int Type;
    int Channels;
    int Bits;
  };
  for (const Case& c :
    { Case{ VTK_UNSIGNED_CHAR, 1, 8 }, Case{ VTK_UNSIGNED_SHORT, 3, 12 }, Case{ VTK_FLOAT, 2, 0 } })
  {
    SCOPED_TRACE(c.Type);
    auto image = MakeStack(c.Type, 13, 9, 4, c.Channels, spacing, "um", c.Bits);
    const std::string file = Temp("writer_roundtrip.tif");
    ASSERT_EQ(Write(image, file), 1);
    vtkNew<vtkConfocalStackReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    EXPECT_STREQ(reader->GetStackKind(), "ImageJ hyperstack");
    EXPECT_EQ(reader->GetNumberOfChannels(), c.Channels);
    EXPECT_EQ(reader->GetNumberOfSlices(), 4);
    ExpectSameVoxels(image, reader->GetOutput());
    const double* got = reader->GetOutput()->GetSpacing();
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(got[i], spacing[i], 1e-9 * spacing[i]) << i;
    }
    EXPECT_STREQ(reader->GetSpacingUnit(), "um");
    EXPECT_EQ(reader->GetSignificantBits(), c.Bits == 0 ? 0 : c.Bits);
  }
}

TEST(ConfocalStackWriter, UncalibratedStackHasNoUnit)
{
  const double one[3] = { 1, 1, 1 };
  auto image = MakeStack(VTK_UNSIGNED_SHORT, 5, 4, 3, 1, one, "pixel");
  const std::string file = Temp("writer_uncalibrated.tif");
  ASSERT_EQ(Write(image, file), 1);
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetSpacingUnit(), "pixel");
  ExpectSameVoxels(image, reader->GetOutput());
  int status = 0;
  const std::string out = RunCommand(std::string(CONFOCAL_PYTHON3) +
      " -c \"import tifffile; print(repr(tifffile.TiffFile('" + file +
      "').pages[0].description))\"",
    status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out.find("unit="), std::string::npos) << out;
  EXPECT_EQ(out.find("spacing="), std::string::npos) << out;
  EXPECT_NE(out.find("images=3"), std::string::npos) << out;
}

// tifffile (the oracle) reads the file: ImageJ metadata, resolution tags, page order, voxels.
TEST(ConfocalStackWriter, TifffileReadsTheImageJMetadata)
{
  const double spacing[3] = { 0.125, 0.2, 0.75 };
  auto image = MakeStack(VTK_UNSIGNED_SHORT, 11, 7, 5, 2, spacing, "um", 12);
  const std::string file = Temp("writer_tifffile.tif");
  const std::string raw = Temp("writer_tifffile.raw");
  ASSERT_EQ(Write(image, file), 1);
  const std::string script = "import tifffile, numpy\n"
                             "t = tifffile.TiffFile('" +
    file +
    "')\n"
    "p = t.pages[0]\n"
    "m = t.imagej_metadata\n"
    "print('is_imagej', t.is_imagej)\n"
    "for k in ('images', 'channels', 'slices', 'hyperstack', 'mode', 'unit', 'spacing',"
    " 'loop', 'min', 'max'):\n"
    "    print(k, m.get(k))\n"
    "print('pages', len(t.pages))\n"
    "print('xres', p.tags['XResolution'].value[0] / p.tags['XResolution'].value[1])\n"
    "print('yres', p.tags['YResolution'].value[0] / p.tags['YResolution'].value[1])\n"
    "print('resunit', int(p.tags['ResolutionUnit'].value))\n"
    "print('dtype', p.dtype)\n"
    "print('axes', t.series[0].axes)\n"
    "a = t.asarray()\n"
    "print('shape', ' '.join(str(n) for n in a.shape))\n"
    "a.astype('<u2').tofile('" +
    raw + "')\n";
  const std::string scriptFile = Temp("writer_tifffile.py");
  std::ofstream(scriptFile) << script;
  int status = 0;
  const auto m = Lines(RunCommand(std::string(CONFOCAL_PYTHON3) + " " + scriptFile, status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(m.at("is_imagej"), "True");
  EXPECT_EQ(m.at("images"), "10");
  EXPECT_EQ(m.at("channels"), "2");
  EXPECT_EQ(m.at("slices"), "5");
  EXPECT_EQ(m.at("hyperstack"), "True");
  EXPECT_EQ(m.at("mode"), "composite");
  EXPECT_EQ(m.at("unit"), "micron");
  EXPECT_EQ(m.at("spacing"), "0.75");
  EXPECT_EQ(m.at("loop"), "False");
  EXPECT_EQ(m.at("min"), "0.0");
  EXPECT_EQ(m.at("max"), "4095.0");
  EXPECT_EQ(m.at("pages"), "10");
  EXPECT_NEAR(std::stod(m.at("xres")), 1 / 0.125, 1e-9);
  EXPECT_NEAR(std::stod(m.at("yres")), 1 / 0.2, 1e-9);
  EXPECT_EQ(m.at("resunit"), "1");
  EXPECT_EQ(m.at("dtype"), "uint16");
  EXPECT_EQ(m.at("axes"), "ZCYX");
  EXPECT_EQ(m.at("shape"), "5 2 7 11");

  // tifffile's voxels (Z, C, Y, X; Y = file row, top first) against the input (VTK j up).
  std::ifstream in(raw, std::ios::binary);
  std::vector<std::uint16_t> v(5 * 2 * 7 * 11);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * 2));
  ASSERT_TRUE(in.good());
  vtkDataArray* a = image->GetPointData()->GetScalars();
  std::size_t mismatches = 0;
  for (int z = 0; z < 5; ++z)
    for (int c = 0; c < 2; ++c)
      for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 11; ++x)
        {
          const vtkIdType id = (static_cast<vtkIdType>(z) * 7 + (6 - y)) * 11 + x;
          mismatches += a->GetComponent(id, c) != v[((z * 2 + c) * 7 + y) * 11 + x];
        }
  EXPECT_EQ(mismatches, 0u);
}

// ---- errors: an error code, one line naming the file, no file left behind ---------------

TEST(ConfocalStackWriterErrors, UnsupportedType)
{
  const double spacing[3] = { 1, 1, 1 };
  auto image = MakeStack(VTK_INT, 4, 4, 2, 1, spacing, "um");
  const std::string file = Temp("writer_int32.tif");
  std::remove(file.c_str());
  std::string error;
  vtkNew<vtkConfocalStackWriter> writer;
  {
    MessageCatcher messages(writer);
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    EXPECT_EQ(writer->Write(), 0);
    error = messages.LastError();
    EXPECT_EQ(messages.Errors.size(), 1u);
  }
  EXPECT_EQ(writer->GetErrorCode(), vtkErrorCode::FileFormatError);
  EXPECT_EQ(error,
    file +
      ": the input is int, which an ImageJ hyperstack cannot hold (uint8, uint16 or "
      "float32 only)");
  EXPECT_FALSE(Exists(file));
}

TEST(ConfocalStackWriterErrors, CannotOpenForWriting)
{
  const double spacing[3] = { 1, 1, 1 };
  auto image = MakeStack(VTK_UNSIGNED_CHAR, 4, 4, 2, 1, spacing, "um");
  const std::string file = Temp("no_such_directory/stack.tif");
  vtkNew<vtkConfocalStackWriter> writer;
  MessageCatcher messages(writer);
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(writer->GetErrorCode(), vtkErrorCode::CannotOpenFileError);
  EXPECT_EQ(messages.LastError().rfind(file + ": cannot open for writing", 0), 0u)
    << messages.LastError();
}

TEST(ConfocalStackWriterErrors, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary)
{
  const double spacing[3] = { 1, 1, 1 };
  const std::string file = Temp("writer_keep.tif");
  auto good = MakeStack(VTK_UNSIGNED_CHAR, 4, 4, 2, 1, spacing, "um");
  ASSERT_EQ(Write(good, file), 1);
  auto bad = MakeStack(VTK_DOUBLE, 4, 4, 2, 1, spacing, "um");
  EXPECT_EQ(Write(bad, file), 0);
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  ExpectSameVoxels(good, reader->GetOutput());
  EXPECT_TRUE(Entries(CONFOCAL_TEST_TEMP_DIR, "writer_keep.tif.").empty());
}

TEST(ConfocalStackWriterErrors, NoInputAndNoFileName)
{
  vtkNew<vtkConfocalStackWriter> writer;
  {
    MessageCatcher messages(writer);
    writer->SetFileName(Temp("writer_none.tif").c_str());
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(messages.LastError().find("no input"), std::string::npos);
  }
  EXPECT_NE(writer->GetErrorCode(), vtkErrorCode::NoError);
  const double spacing[3] = { 1, 1, 1 };
  auto image = MakeStack(VTK_UNSIGNED_CHAR, 4, 4, 2, 1, spacing, "um");
  vtkNew<vtkConfocalStackWriter> unnamed;
  MessageCatcher messages(unnamed);
  unnamed->SetInputData(image);
  EXPECT_EQ(unnamed->Write(), 0);
  EXPECT_EQ(unnamed->GetErrorCode(), vtkErrorCode::NoFileNameError);
}

TEST(ConfocalStackWriter, PrintSelf)
{
  vtkNew<vtkConfocalStackWriter> writer;
  writer->SetFileName("x.tif");
  std::ostringstream os;
  writer->Print(os);
  EXPECT_NE(os.str().find("FileName: x.tif"), std::string::npos);
  EXPECT_NE(os.str().find("FileLowerLeft: Off"), std::string::npos);
}

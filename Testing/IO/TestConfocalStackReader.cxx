// vtkConfocalStackReader against the oracles of write_fixtures.py: files written by tifffile
// and oiiotool, Zeiss LSM files checked with tifffile's LSM parser (and scikit-image's files in
// Testing/Data), voxel by voxel, with the spacing, channels, colours, bit depth and time
// interval each writer stored; time steps; the vtkImageReader2 interface and the reader
// factory; bad input must fail with one clear line.
#include "ConfocalIOTestUtilities.h"
#include "ConfocalReaderTestUtilities.h"

#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackReader.h"

#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageReader2Collection.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <utility>

using confocal_test::CheckFile;
using confocal_test::CompareVoxels;
using confocal_test::Data;
using confocal_test::ExpectColors;
using confocal_test::Expected;
using confocal_test::ExpectSpacing;
using confocal_test::Fixture;
using confocal_test::MessageCatcher;

namespace
{

// Reads a file that must fail; returns the one-line message (checked to be one line, and the
// output to be empty).
std::string ReadError(vtkConfocalStackReader* reader)
{
  MessageCatcher messages(reader);
  const int ok = reader->GetExecutive()->Update();
  EXPECT_EQ(ok, 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetScalars(), nullptr);
  EXPECT_EQ(messages.Errors.size(), 1u);
  const std::string message = messages.LastError();
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

std::string ReadError(const std::string& file)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(file.c_str());
  return ReadError(reader);
}

} // namespace

// ---- files that must read exactly as tifffile reads them ---------------------------------

// Groups of fixtures (one CTest test per group: each test process costs ~0.25 s to start).
void CheckFixtures(std::initializer_list<const char*> bases, const char* extension = ".tif")
{
  for (const char* base : bases)
  {
    CheckFile(Fixture(std::string(base) + extension), base);
  }
}

TEST(ConfocalStackReaderFixtures, ImageJ)
{
  CheckFixtures({ "ij_hyperstack", "ij_micro_be", "ij_nm_float", "ij_12bit", "ij_rgb",
    "ij_uncalibrated_int16" });
}

TEST(ConfocalStackReaderFixtures, OmeTiff)
{
  CheckFixtures({ "ome_xyczt_um.ome", "ome_xyzct_nm.ome", "ome_rgb_planar_be.ome",
    "ome_tiffdata_reversed.ome" });
}

TEST(ConfocalStackReaderFixtures, Compression)
{
  CheckFixtures({ "plain_none", "plain_deflate", "plain_lzw", "plain_packbits" });
}

TEST(ConfocalStackReaderFixtures, LayoutAndByteOrder)
{
  CheckFixtures({ "plain_tiles_be_float", "plain_rgb_planar_cm", "plain_rgb_contig_inch",
    "plain_bigtiff", "plain_miniswhite", "oiio_stack" });
}

TEST(ConfocalStackReaderFixtures, Palettes)
{
  // The stored indices are the values; a non-grey palette (or a LUT on grey pages) gives the
  // channel its brightest entry as its colour.
  CheckFixtures({ "pal_grey_ij", "pal_green16", "pal_scrambled", "pal_lut_on_grey16" });
}

TEST(ConfocalStackReaderFixtures, ZeissLsm)
{
  // Thumbnails skipped; CZ_LSMINFO's voxel size, names, colours, time interval; the
  // BitsPerSample of old writers (lsm_2ch); pages z first (lsm_time) and time first
  // (lsm_rgb_tz, RGB-photometric pages whose samples are detector channels).
  CheckFixtures({ "lsm_2ch", "lsm_time", "lsm_rgb_tz" }, ".lsm");
  CheckFile(Fixture("lsm_time.lsm"), "lsm_time", 2);
  CheckFile(Fixture("lsm_rgb_tz.lsm"), "lsm_rgb_tz", 1);
}

TEST(ConfocalStackReaderFixtures, ZeissLsmWrittenByTiffWriter)
{
  // The same layouts written by tifffile's TiffWriter (a page per plane, a thumbnail page after
  // each, CZ_LSMINFO as a tag): one 12-bit channel over 4 time points, three 8-bit channels
  // (RGB-photometric planar pages) with a ChannelColors block.
  CheckFixtures({ "lsm_tw_time", "lsm_tw_3ch" }, ".lsm");
  CheckFile(Fixture("lsm_tw_time.lsm"), "lsm_tw_time", 3);
}

TEST(ConfocalStackReaderFixtures, TimeColoursAndHonestMetadata)
{
  // OME TimeIncrement in ms, ImageJ finterval in min, ImageJ channel LUTs, OME Channel Color
  // (the third channel has none), NaN channels, a single RGB page that ImageJ describes as 3
  // channels (read without a warning: CheckFile fails on any).
  CheckFixtures({ "ome_time_ms.ome", "ij_time_min", "ij_luts", "ome_colors.ome", "ij_nan",
    "ij_rgb48_composite" });
}

TEST(ConfocalStackReaderFixtures, SampleTypes)
{
  CheckFixtures({ "plain_int8", "plain_int32", "plain_uint32", "plain_float16", "plain_packed12" });
}

// The third-party files of Testing/Data (scikit-image's, see its README).
TEST(ConfocalStackReader, ImageJBigEndianZStack)
{
  CheckFile(Data("_blobs_3d_fiji_skeleton.tif"), "data_blobs");
}

TEST(ConfocalStackReader, ChessboardsLittleAndBigEndianAreEqual)
{
  CheckFile(Data("chessboard_GRAY_U16.tif"), "data_chessboard_GRAY_U16");
  CheckFile(Data("chessboard_GRAY_U16B.tif"), "data_chessboard_GRAY_U16B");
  vtkNew<vtkConfocalStackReader> le, be;
  le->SetFileName(Data("chessboard_GRAY_U16.tif").c_str());
  be->SetFileName(Data("chessboard_GRAY_U16B.tif").c_str());
  le->Update();
  be->Update();
  vtkDataArray* a = le->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = be->GetOutput()->GetPointData()->GetScalars();
  ASSERT_EQ(a->GetNumberOfValues(), 200 * 200);
  ASSERT_EQ(b->GetNumberOfValues(), 200 * 200);
  EXPECT_EQ(0, std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), 200 * 200 * 2));
}

TEST(ConfocalStackReader, TwoPageUInt8With72Dpi)
{
  CheckFile(Data("multipage.tif"), "data_multipage");
}

TEST(ConfocalStackReader, Float64PlanarRGB)
{
  CheckFile(Data("multipage_rgb.tif"), "data_multipage_rgb");
}

// ---- hyperstack selection: time points and channels --------------------------------------

TEST(ConfocalStackReader, TimePointSelectsAFrame)
{
  CheckFile(Fixture("ij_hyperstack.tif"), "ij_hyperstack", 1);
  CheckFile(Fixture("ome_xyzct_nm.ome.tif"), "ome_xyzct_nm.ome", 1);
}

namespace
{
std::vector<double> TimeSteps(vtkConfocalStackReader* reader)
{
  vtkInformation* info = reader->GetOutputInformation(0);
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (!info->Has(key))
  {
    return {};
  }
  const double* steps = info->Get(key);
  return std::vector<double>(steps, steps + info->Length(key));
}
} // namespace

TEST(ConfocalStackReader, TimeStepsAndTheTimeRequested)
{
  // Seconds when the file gives the interval (LSM TimeIntervall 2.5 s, OME 250 ms, ImageJ
  // 1.5 min), frame numbers when it does not, none for a single time point.
  const std::pair<const char*, std::vector<double>> cases[] = { { "lsm_time.lsm",
                                                                  { 0.0, 2.5, 5.0 } },
    { "lsm_tw_time.lsm", { 0.0, 1.25, 2.5, 3.75 } }, { "ome_time_ms.ome.tif", { 0.0, 0.25, 0.5 } },
    { "ij_time_min.tif", { 0.0, 90.0, 180.0, 270.0 } }, { "ij_hyperstack.tif", { 0.0, 1.0 } },
    { "plain_none.tif", {} } };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.first);
    vtkNew<vtkConfocalStackReader> reader;
    reader->SetFileName(Fixture(c.first).c_str());
    reader->UpdateInformation();
    EXPECT_EQ(TimeSteps(reader), c.second);
    vtkInformation* info = reader->GetOutputInformation(0);
    auto* range = vtkStreamingDemandDrivenPipeline::TIME_RANGE();
    ASSERT_EQ(info->Has(range), !c.second.empty());
    if (!c.second.empty())
    {
      EXPECT_EQ(info->Get(range)[0], c.second.front());
      EXPECT_EQ(info->Get(range)[1], c.second.back());
    }
  }

  // A requested time reads the last time point that starts at or before it (TimePoint is then
  // not used); the output's DATA_TIME_STEP is that time point's.
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("lsm_time", e));
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("lsm_time.lsm").c_str());
  reader->SetTimePoint(2);
  for (const auto& [time, frame] : std::vector<std::pair<double, int>>{
         { 0.0, 0 }, { 2.5, 1 }, { 4.99, 1 }, { 5.0, 2 }, { -3.0, 0 }, { 60.0, 2 } })
  {
    SCOPED_TRACE(time);
    ASSERT_EQ(reader->UpdateTimeStep(time), 1);
    vtkImageData* image = reader->GetOutput();
    EXPECT_EQ(image->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 2.5 * frame);
    EXPECT_EQ(CompareVoxels(image, e, frame), static_cast<std::size_t>(e.X) * e.Y * e.Z);
  }
}

TEST(ConfocalStackReader, ChannelsWithoutFiniteValuesSaySo)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("ij_nan", e));
  double low = INFINITY, high = -INFINITY;
  for (int z = 0; z < e.Z; ++z)
    for (int y = 0; y < e.Y; ++y)
      for (int x = 0; x < e.X; ++x)
      {
        const double v = e.Value(0, z, 0, y, x);
        if (std::isfinite(v))
        {
          low = std::min(low, v);
          high = std::max(high, v);
        }
      }
  char text[64];
  std::snprintf(text, sizeof text, "%.9g .. %.9g", low, high);
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_nan.tif").c_str());
  reader->Update();
  vtkStringArray* ranges = reader->GetChannelValueRanges();
  ASSERT_EQ(ranges->GetNumberOfValues(), 2);
  EXPECT_EQ(ranges->GetValue(0), text);
  EXPECT_EQ(ranges->GetValue(1), "no finite values");
  reader->SetChannel(1);
  reader->Update();
  ASSERT_EQ(ranges->GetNumberOfValues(), 1);
  EXPECT_EQ(ranges->GetValue(0), "no finite values");
}

TEST(ConfocalStackReader, ChannelColourOfOneChannelRead)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("lsm_2ch", e));
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("lsm_2ch.lsm").c_str());
  reader->SetChannel(1);
  reader->Update();
  const auto md = vtkConfocalStackMetadata::ReadFrom(reader->GetOutput(), 1);
  ExpectColors(md.ChannelColors, e.Colors, 1);
  EXPECT_EQ(md.ChannelNames[0], e.Channels[1]);
}

TEST(ConfocalStackReader, ChannelSelectsOneComponent)
{
  for (const char* base : { "ome_xyczt_um.ome", "ome_xyzct_nm.ome", "ij_rgb" })
  {
    SCOPED_TRACE(base);
    Expected e;
    ASSERT_TRUE(confocal_test::LoadExpected(base, e));
    for (int c = 0; c < e.C; ++c)
    {
      vtkNew<vtkConfocalStackReader> reader;
      reader->SetFileName(Fixture(std::string(base) + ".tif").c_str());
      reader->SetChannel(c);
      reader->Update();
      vtkImageData* image = reader->GetOutput();
      ASSERT_EQ(image->GetPointData()->GetScalars()->GetNumberOfComponents(), 1);
      EXPECT_EQ(reader->GetNumberOfChannels(), e.C); // the file's, not the selection's
      const auto md = vtkConfocalStackMetadata::ReadFrom(image, 1);
      EXPECT_EQ(md.ChannelNames[0], e.Channels[static_cast<std::size_t>(c)]);
      EXPECT_EQ(CompareVoxels(image, e, 0, c), static_cast<std::size_t>(e.X) * e.Y * e.Z);
    }
  }
}

// ---- file series --------------------------------------------------------------------------

TEST(ConfocalStackReader, FileListIsSortedNaturally)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("series/slice", e));
  vtkNew<vtkStringArray> names;
  // slice_0 .. slice_11, given in plain string order (slice_10 before slice_2) and shuffled.
  for (int k : { 10, 2, 0, 11, 1, 3, 9, 4, 8, 5, 7, 6 })
  {
    names->InsertNextValue(Fixture("series/slice_" + std::to_string(k) + ".tif"));
  }
  vtkNew<vtkConfocalStackReader> reader;
  MessageCatcher messages(reader);
  reader->SetFileNames(names);
  reader->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.LastError();
  EXPECT_STREQ(reader->GetStackKind(), "file series");
  EXPECT_EQ(reader->GetNumberOfSlices(), 12);
  ExpectSpacing(reader->GetOutput()->GetSpacing(), e.Spacing);
  EXPECT_STREQ(reader->GetSpacingUnit(), "um");
  EXPECT_EQ(CompareVoxels(reader->GetOutput(), e, 0), static_cast<std::size_t>(e.X) * e.Y * 12);
}

TEST(ConfocalStackReader, FilePatternAndRange)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("series/padded", e));
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFilePattern(Fixture("series/padded_%03d.tif").c_str());
  reader->SetFileRange(0, 4);
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfSlices(), 5);
  EXPECT_STREQ(reader->GetSpacingUnit(), "pixel");
  EXPECT_EQ(CompareVoxels(reader->GetOutput(), e, 0), static_cast<std::size_t>(e.X) * e.Y * 5);

  // A sub-range: files 1..3 are slices 0..2.
  reader->SetFileRange(1, 3);
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[2], 3);
  vtkDataArray* a = reader->GetOutput()->GetPointData()->GetScalars();
  EXPECT_EQ(a->GetComponent(0, 0), e.Value(0, 1, 0, e.Y - 1, 0));
}

TEST(ConfocalStackReader, PriorityFileNamesThenFileNameThenPattern)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFilePattern(Fixture("series/padded_%03d.tif").c_str());
  reader->SetFileRange(0, 4);
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->UpdateInformation();
  EXPECT_STREQ(reader->GetStackKind(), "ImageJ hyperstack"); // FileName beats the pattern
  reader->AddFileName(Fixture("series/slice_0.tif").c_str());
  reader->AddFileName(Fixture("series/slice_1.tif").c_str());
  reader->UpdateInformation();
  EXPECT_STREQ(reader->GetStackKind(), "file series"); // FileNames beat both
  EXPECT_EQ(reader->GetNumberOfSlices(), 2);
  reader->RemoveAllFileNames();
  reader->SetFileName(nullptr);
  reader->UpdateInformation();
  EXPECT_STREQ(reader->GetStackKind(), "file series"); // the pattern, at last
  EXPECT_EQ(reader->GetNumberOfSlices(), 5);
}

// ---- streaming: only the requested slabs are read ---------------------------------------

TEST(ConfocalStackReader, SubExtentEqualsTheFullRead)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("ome_xyzct_nm.ome", e));
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ome_xyzct_nm.ome.tif").c_str());
  reader->UpdateInformation();
  const int slab[6] = { 0, e.X - 1, 0, e.Y - 1, 1, 2 };
  reader->UpdateExtent(slab);
  int ext[6];
  reader->GetOutput()->GetExtent(ext);
  EXPECT_EQ(ext[4], 1);
  EXPECT_EQ(ext[5], 2);
  EXPECT_EQ(
    CompareVoxels(reader->GetOutput(), e, 0), static_cast<std::size_t>(e.X) * e.Y * 2 * e.C);

  // A sub-rectangle in x and y as well (the tiled file); a new reader, since the slab above
  // already contains it and would satisfy the request.
  vtkNew<vtkConfocalStackReader> boxReader;
  boxReader->SetFileName(Fixture("ome_xyzct_nm.ome.tif").c_str());
  boxReader->UpdateInformation();
  const int box[6] = { 3, 20, 5, 31, 2, 2 };
  boxReader->UpdateExtent(box);
  boxReader->GetOutput()->GetExtent(ext);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(ext[i], box[i]);
  }
  EXPECT_EQ(CompareVoxels(boxReader->GetOutput(), e, 0), static_cast<std::size_t>(18) * 27 * e.C);
}

TEST(ConfocalStackReader, CorruptPageOutsideTheSlabIsNotRead)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("corrupt_page4", e));
  vtkNew<vtkConfocalStackReader> reader;
  MessageCatcher messages(reader);
  reader->SetFileName(Fixture("corrupt_page4.tif").c_str());
  reader->UpdateInformation(); // headers only: the corrupt pixels are not touched
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(reader->GetNumberOfSlices(), 6);
  const int slab[6] = { 0, e.X - 1, 0, e.Y - 1, 0, 3 };
  EXPECT_EQ(reader->UpdateExtent(slab), 1);
  EXPECT_TRUE(messages.Errors.empty()) << messages.LastError();
  EXPECT_EQ(CompareVoxels(reader->GetOutput(), e, 0), static_cast<std::size_t>(e.X) * e.Y * 4);

  // The whole stack needs page 4: an error that names it, and no partial output.
  const std::string message = ReadError(Fixture("corrupt_page4.tif"));
  EXPECT_NE(message.find("corrupt_page4.tif: page 4: cannot decode"), std::string::npos) << message;
}

// ---- information without pixels ----------------------------------------------------------

TEST(ConfocalStackReader, InformationFromHeadersOnly)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  int whole[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const int want[6] = { 0, 19, 0, 23, 0, 2 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(whole[i], want[i]);
  }
  double spacing[3];
  info->Get(vtkDataObject::SPACING(), spacing);
  const double wantSpacing[3] = { 0.2, 0.25, 1.5 };
  ExpectSpacing(spacing, wantSpacing);
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
    info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE()), VTK_UNSIGNED_SHORT);
  EXPECT_EQ(scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()), 2);
  EXPECT_EQ(reader->GetNumberOfChannels(), 2);
  EXPECT_STREQ(reader->GetChannelName(0), "DAPI");
  EXPECT_STREQ(reader->GetChannelName(1), "GFP");
  EXPECT_EQ(reader->GetChannelName(2), nullptr);
  EXPECT_EQ(reader->GetChannelNames()->GetNumberOfValues(), 2);
  EXPECT_EQ(reader->GetNumberOfTimePoints(), 2);
  EXPECT_EQ(reader->GetChannelRange()[1], 1);
  EXPECT_EQ(reader->GetTimePointRange()[1], 1);
  EXPECT_STREQ(reader->GetSpacingSource(), "ImageJ");
  // Nothing was read yet.
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(ConfocalStackReader, OverrideSpacing)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->SetDataSpacing(0.1, 0.1, 0.3);
  reader->OverrideSpacingOn();
  reader->Update();
  const double want[3] = { 0.1, 0.1, 0.3 };
  ExpectSpacing(reader->GetOutput()->GetSpacing(), want);
  double file[3];
  reader->GetFileSpacing(file);
  const double wantFile[3] = { 0.2, 0.25, 1.5 };
  ExpectSpacing(file, wantFile);
  EXPECT_STREQ(reader->GetSpacingSource(), "DataSpacing");
  // An uncalibrated file with a user spacing is in micrometres.
  reader->SetFileName(Fixture("plain_none.tif").c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetSpacingUnit(), "um");
  ExpectSpacing(reader->GetOutput()->GetSpacing(), want);
  reader->OverrideSpacingOff();
  reader->Update();
  EXPECT_STREQ(reader->GetSpacingUnit(), "pixel");
}

TEST(ConfocalStackReader, FileLowerLeftKeepsTheFileRowOrder)
{
  Expected e;
  ASSERT_TRUE(confocal_test::LoadExpected("ij_hyperstack", e));
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->FileLowerLeftOn();
  reader->Update();
  EXPECT_EQ(CompareVoxels(reader->GetOutput(), e, 0, -1, false),
    static_cast<std::size_t>(e.X) * e.Y * e.Z * e.C);
}

// ---- vtkImageReader2-like conveniences ---------------------------------------------------

TEST(ConfocalStackReader, CanReadFileAndNames)
{
  vtkNew<vtkConfocalStackReader> reader;
  // 3 for the stacks it reads whole...
  for (const char* name : { "ij_hyperstack.tif", "plain_bigtiff.tif", "pal_green16.tif",
         "lsm_2ch.lsm", "ome_xyzct_nm.ome.tif", "corrupt_page4.tif" })
  {
    EXPECT_EQ(reader->CanReadFile(Fixture(name).c_str()), 3) << name;
  }
  EXPECT_EQ(reader->CanReadFile(Data("chessboard_GRAY_U16B.tif").c_str()), 3);
  // ... 0 for what it refuses, TIFF or not.
  for (const char* name : { "bad_png.tif", "bad_text.tif", "no_such_file.tif", "bad_1bit.tif",
         "bad_complex.tif", "bad_page_sizes.tif", "bad_truncated.tif", "bad_palette_short.tif",
         "bad_ome_pages.ome.tif", "bad_lsm_slices.lsm", "bad_lsm_thumbnail.lsm" })
  {
    EXPECT_EQ(reader->CanReadFile(Fixture(name).c_str()), 0) << name;
  }
  EXPECT_EQ(reader->CanReadFile(nullptr), 0);
  EXPECT_STREQ(reader->GetFileExtensions(), ".tif .tiff .ome.tif .ome.tiff .lsm");
  EXPECT_NE(std::string(reader->GetDescriptiveName()).find("LSM"), std::string::npos);
}

TEST(ConfocalStackReader, IsAnImageReader2InVtksFactory)
{
  vtkNew<vtkConfocalStackReader> reader;
  ASSERT_NE(vtkImageReader2::SafeDownCast(reader), nullptr);
  EXPECT_EQ(reader->GetDataScalarType(), VTK_VOID); // nothing read yet
  // The factory knows it (registered when the library was loaded): by extension for .lsm...
  vtkSmartPointer<vtkImageReader2> byExtension =
    vtk::TakeSmartPointer(vtkImageReader2Factory::CreateImageReader2FromExtension(".lsm"));
  ASSERT_NE(byExtension, nullptr);
  EXPECT_STREQ(byExtension->GetClassName(), "vtkConfocalStackReader");
  // ... and among its readers, after VTK's own (which answer first for a .tif path).
  vtkNew<vtkImageReader2Collection> readers;
  vtkImageReader2Factory::GetRegisteredReaders(readers);
  int ours = 0;
  readers->InitTraversal();
  while (vtkImageReader2* r = readers->GetNextItem())
  {
    ours += vtkConfocalStackReader::SafeDownCast(r) ? 1 : 0;
  }
  EXPECT_EQ(ours, 1);
  // Through the vtkImageReader2 interface: a file name, the scalar type and components of
  // the stack, DataOrigin as the output's origin.
  vtkImageReader2* generic = byExtension;
  generic->SetFileName(Fixture("lsm_2ch.lsm").c_str());
  generic->SetDataOrigin(1.0, 2.0, 3.0);
  generic->Update();
  EXPECT_EQ(generic->GetDataScalarType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(generic->GetNumberOfScalarComponents(), 2);
  const double* origin = generic->GetOutput()->GetOrigin();
  EXPECT_EQ(origin[0], 1.0);
  EXPECT_EQ(origin[1], 2.0);
  EXPECT_EQ(origin[2], 3.0);
  const int* extent = generic->GetDataExtent();
  EXPECT_EQ(extent[1], 19);
  EXPECT_EQ(extent[5], 4);
}

TEST(ConfocalStackReader, PrintSelfPrintsEveryParameter)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->UpdateInformation();
  std::ostringstream os;
  reader->Print(os);
  for (const char* key :
    { "FileName:", "FileNames (", "FilePattern:", "FileRange:", "Channel:", "TimePoint:",
      "DataSpacing:", "DataOrigin:", "OverrideSpacing:", "File Lower Left:", "ChannelRange:",
      "TimePointRange:", "ChannelValueRanges:", "StackKind:", "NumberOfChannels:",
      "NumberOfTimePoints:", "TimeInterval:", "ScalarType:", "SignificantBits:", "FileSpacing:" })
  {
    EXPECT_NE(os.str().find(key), std::string::npos) << key;
  }
}

// ---- bad input: one line naming the file and the problem, empty output --------------------

// Reads each file, which must fail with "<file>: " and then the expected text.
void CheckBadFiles(std::initializer_list<std::pair<const char*, const char*>> cases)
{
  for (const auto& c : cases)
  {
    const std::string file = Fixture(c.first);
    SCOPED_TRACE(file);
    const std::string message = ReadError(file);
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.second), std::string::npos) << message;
  }
}

TEST(ConfocalStackReaderErrors, NotATiffOrTruncated)
{
  CheckBadFiles({ { "no_such_file.tif", "cannot open the file (No such file" },
    { "bad_png.tif", "not a TIFF file (it is a PNG image)" }, { "bad_text.tif", "not a TIFF file" },
    { "bad_empty.tif", "the file is empty" }, { "bad_truncated.tif", "the file is truncated" },
    { "bad_truncated_pixels.tif", "page 5's pixel data ends at byte" } });
}

TEST(ConfocalStackReaderErrors, PagesThatDifferOrAreUnsupported)
{
  CheckBadFiles({ { "bad_page_sizes.tif", "page 4 is 12x15, page 0 is 12x16" },
    { "bad_page_types.tif", "page 2 is uint8, page 0 is uint16" },
    { "bad_1bit.tif", "1-bit, which is not supported" },
    { "bad_palette_short.tif",
      "page 0: its palette (ColorMap) has 16 entries, but 8-bit samples need 256" },
    { "bad_complex.tif", "complex float32, which is not supported" } });
}

TEST(ConfocalStackReaderErrors, LsmFilesThatDisagreeWithThemselves)
{
  CheckBadFiles({ { "bad_lsm_slices.lsm",
                    "its CZ_LSMINFO record (tag 34412) describes 5 x 1 images (DimensionZ x "
                    "DimensionTime) but the file has 4 full-resolution pages" },
    { "bad_lsm_size.lsm",
      "its CZ_LSMINFO record (tag 34412) says the images are 11x12, page 0 is 10x12" },
    { "bad_lsm_channels.lsm",
      "its CZ_LSMINFO record (tag 34412) says DimensionChannels=3 but page 0 has 2 samples per "
      "pixel" },
    { "bad_lsm_thumbnail.lsm", "'s pixel data (a thumbnail) ends at byte" } });
}

TEST(ConfocalStackReaderErrors, MetadataThatDisagreesWithThePages)
{
  CheckBadFiles({ { "bad_ome_pages.ome.tif",
                    "OME-XML describes 8 planes (SizeC=1, SizeZ=8, SizeT=1) but the file has 6 "
                    "pages" },
    { "bad_imagej_pages.tif", "the ImageJ description says images=10 but the file has 6 pages" } });
}

TEST(ConfocalStackReaderErrors, SeriesWithAGap)
{
  vtkNew<vtkConfocalStackReader> reader;
  for (int k : { 0, 1, 2, 4 })
  {
    reader->AddFileName(Fixture("series/gap_0" + std::to_string(k) + ".tif").c_str());
  }
  const std::string message = ReadError(reader);
  EXPECT_EQ(message,
    Fixture("series/gap_04.tif") +
      ": the file series has a gap before this file (the previous one is " +
      Fixture("series/gap_02.tif") + ")");
}

TEST(ConfocalStackReaderErrors, PatternWithAMissingFile)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFilePattern(Fixture("series/padded_%03d.tif").c_str());
  reader->SetFileRange(0, 6);
  const std::string message = ReadError(reader);
  EXPECT_EQ(message.rfind(Fixture("series/padded_005.tif") + ": missing from the series", 0), 0u)
    << message;
}

TEST(ConfocalStackReaderErrors, BadPattern)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFilePattern(Fixture("series/padded_%s.tif").c_str());
  const std::string message = ReadError(reader);
  EXPECT_NE(message.find("has a conversion other than %d"), std::string::npos) << message;
}

TEST(ConfocalStackReaderErrors, SeriesFilesOfDifferentSizes)
{
  vtkNew<vtkConfocalStackReader> reader;
  for (int k = 0; k < 3; ++k)
  {
    reader->AddFileName(Fixture("series/sizes_" + std::to_string(k) + ".tif").c_str());
  }
  const std::string message = ReadError(reader);
  EXPECT_EQ(message,
    Fixture("series/sizes_2.tif") + ": it is 9x6, " + Fixture("series/sizes_0.tif") + " is 9x7");
}

TEST(ConfocalStackReaderErrors, ChannelAndTimePointOutOfRange)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("ij_hyperstack.tif").c_str());
  reader->SetChannel(2);
  EXPECT_EQ(ReadError(reader),
    Fixture("ij_hyperstack.tif") + ": Channel 2 is out of range (the stack has 2 channels)");
  reader->SetChannel(-1);
  reader->SetTimePoint(2);
  EXPECT_EQ(ReadError(reader),
    Fixture("ij_hyperstack.tif") + ": TimePoint 2 is out of range (the stack has 2 time points)");
}

TEST(ConfocalStackReaderErrors, NoFileName)
{
  vtkNew<vtkConfocalStackReader> reader;
  EXPECT_NE(ReadError(reader).find("no file to read"), std::string::npos);
}

TEST(ConfocalStackReaderErrors, AFailedReadEmptiesAnEarlierOutput)
{
  vtkNew<vtkConfocalStackReader> reader;
  reader->SetFileName(Fixture("plain_none.tif").c_str());
  reader->Update();
  ASSERT_GT(reader->GetOutput()->GetNumberOfPoints(), 0);
  reader->SetFileName(Fixture("bad_page_sizes.tif").c_str());
  ReadError(reader); // checks that the output has no points
  EXPECT_EQ(reader->GetNumberOfChannels(), 0);
  EXPECT_STREQ(reader->GetStackKind(), "");
}

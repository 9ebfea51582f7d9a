// The VTK-free kernels of the IO module: units, ImageJ, OME-XML and LSM metadata, lookup-table
// colours, file series, the TIFF directory walker and page placement. Expected values are written
// out by hand (from the ImageJ/OME/TIFF specifications) or come from files tifffile wrote.
#include "ConfocalIOTestUtilities.h"

#include "confocalFileSeries.h"
#include "confocalImageJ.h"
#include "confocalLsm.h"
#include "confocalOmeXml.h"
#include "confocalPalette.h"
#include "confocalStackLayout.h"
#include "confocalTiffStructure.h"
#include "confocalUnits.h"
#include "confocalUtf8.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace confocal;
using namespace confocal::io;
using confocal_test::Data;
using confocal_test::Fixture;

TEST(ConfocalUnits, MicrometresPerUnit)
{
  for (const char* um : { "um", "micron", "microns", "Micrometer", " µm ", "\\u00B5m", "\xce\xbcm",
         "\xb5m", "micrometres" })
  {
    EXPECT_EQ(MicrometresPerUnit(um), 1.0) << um;
  }
  EXPECT_EQ(MicrometresPerUnit("nm"), 1e-3);
  EXPECT_EQ(MicrometresPerUnit("mm"), 1e3);
  EXPECT_EQ(MicrometresPerUnit("cm"), 1e4);
  EXPECT_EQ(MicrometresPerUnit("m"), 1e6);
  EXPECT_EQ(MicrometresPerUnit("inch"), 25400.0);
  EXPECT_EQ(MicrometresPerUnit("\xc3\x85"), 1e-4); // Å
  for (const char* none : { "", "pixel", "pixels", "reference frame", "furlong" })
  {
    EXPECT_EQ(MicrometresPerUnit(none), 0.0) << none;
  }
  EXPECT_EQ(MicrometresPerResolutionUnit(2), 25400.0);
  EXPECT_EQ(MicrometresPerResolutionUnit(3), 10000.0);
  EXPECT_EQ(MicrometresPerResolutionUnit(1), 0.0);
}

// The one UTF-8 encoder of the ImageJ and OME-XML decoders against Python's str.encode("utf-8")
// of the same code points (the byte strings below).
TEST(ConfocalUtf8, EncodesCodePoints)
{
  const std::pair<std::uint32_t, const char*> cases[] = { { 0x41, "A" }, { 0x7F, "\x7f" },
    { 0xB5, "\xc2\xb5" }, { 0x3BC, "\xce\xbc" }, { 0x7FF, "\xdf\xbf" }, { 0x800, "\xe0\xa0\x80" },
    { 0x20AC, "\xe2\x82\xac" }, { 0xFFFF, "\xef\xbf\xbf" }, { 0x10000, "\xf0\x90\x80\x80" },
    { 0x1F52C, "\xf0\x9f\x94\xac" }, { 0x10FFFF, "\xf4\x8f\xbf\xbf" },
    // No Unicode scalars: a lone surrogate, beyond U+10FFFF -> U+FFFD.
    { 0xD800, "\xef\xbf\xbd" }, { 0xDFFF, "\xef\xbf\xbd" }, { 0x110000, "\xef\xbf\xbd" } };
  for (const auto& [code, expected] : cases)
  {
    std::string out;
    confocal::io::AppendUtf8(out, code);
    EXPECT_EQ(out, expected) << "U+" << std::hex << code;
  }
}

TEST(ConfocalImageJ, ParsesADescription)
{
  // ImageJ 1.53t's own text for a 2-channel, 5-slice, 3-frame composite.
  const ImageJDescription d =
    ParseImageJDescription("ImageJ=1.53t\nimages=30\nchannels=2\nslices=5\nframes=3\n"
                           "hyperstack=true\nmode=composite\nunit=\\u00B5m\nspacing=0.35\n"
                           "loop=false\nmin=0.0\nmax=4095.0\n");
  EXPECT_TRUE(d.IsImageJ);
  EXPECT_EQ(d.Version, "1.53t");
  EXPECT_EQ(d.Images, 30);
  EXPECT_EQ(d.Channels, 2);
  EXPECT_EQ(d.Slices, 5);
  EXPECT_EQ(d.Frames, 3);
  EXPECT_TRUE(d.Hyperstack);
  EXPECT_EQ(d.Mode, "composite");
  EXPECT_EQ(d.Unit, "\\u00B5m");
  EXPECT_TRUE(d.HasSpacing);
  EXPECT_EQ(d.Spacing, 0.35);
  EXPECT_TRUE(d.HasRange);
  EXPECT_EQ(d.Max, 4095.0);
  EXPECT_FALSE(ParseImageJDescription("{\"shape\": [2, 3]}").IsImageJ);
  // ImageJ's defaults: no spacing means 1 unit.
  const ImageJDescription plain = ParseImageJDescription("ImageJ=1.53c\nimages=30\nunit=\n");
  EXPECT_EQ(plain.Spacing, 1.0);
  EXPECT_FALSE(plain.HasSpacing);
  EXPECT_EQ(plain.Unit, "");
}

TEST(ConfocalImageJ, FormatsWhatImageJWrites)
{
  ImageJHyperstack s;
  s.Channels = 2;
  s.Slices = 7;
  s.Unit = "micron";
  s.Spacing = 0.5;
  EXPECT_EQ(FormatImageJDescription(s),
    "ImageJ=1.53t\nimages=14\nchannels=2\nslices=7\nhyperstack=true\nmode=composite\n"
    "unit=micron\nspacing=0.5\nloop=false\n");
  s.Channels = 1;
  s.Unit.clear();
  s.HasRange = true;
  s.Max = 4095;
  EXPECT_EQ(FormatImageJDescription(s),
    "ImageJ=1.53t\nimages=7\nchannels=1\nslices=7\nhyperstack=true\nloop=false\nmin=0.0\n"
    "max=4095.0\n");
  // The spacing is written so that it reads back exactly.
  s.Unit = "micron";
  s.Spacing = 0.1 + 0.2;
  EXPECT_EQ(ParseImageJDescription(FormatImageJDescription(s)).Spacing, 0.1 + 0.2);
}

TEST(ConfocalImageJ, ReadsTifffilesIJMetadata)
{
  // tifffile stored Labels ["DAPI", "GFP"] in the IJMetadata tag of this (little-endian) file.
  TiffStructure t;
  ASSERT_EQ(ReadTiffStructure(Fixture("ij_hyperstack.tif"), t), "");
  ImageJMetadata m;
  ASSERT_TRUE(ParseImageJMetadata(t.Pages[0].IJMetadata, t.Pages[0].IJMetadataByteCounts, m));
  EXPECT_EQ(m.Labels, (std::vector<std::string>{ "DAPI", "GFP" }));
  EXPECT_FALSE(ParseImageJMetadata({ 1, 2, 3, 4, 5 }, { 5 }, m));
}

TEST(ConfocalOmeXml, ParsesTheFirstImage)
{
  const std::string xml =
    "<?xml version=\"1.0\"?><!-- a comment <Pixels SizeX='1'/> -->"
    "<ome:OME xmlns:ome=\"http://www.openmicroscopy.org/Schemas/OME/2016-06\">"
    "<ome:Image ID=\"Image:0\" Name=\"cell &amp; nucleus\">"
    "<ome:Pixels DimensionOrder='XYZCT' Type=\"uint16\" SizeX=\"64\" SizeY=\"32\" SizeZ=\"10\" "
    "SizeC=\"2\" SizeT=\"1\" PhysicalSizeX=\"0.1\" PhysicalSizeXUnit=\"nm\" "
    "PhysicalSizeZ=\"0.5\">"
    "<ome:Channel ID=\"Channel:0:0\" Name=\"DAPI\" SamplesPerPixel=\"1\"/>"
    "<ome:Channel ID=\"Channel:0:1\" Name=\"&#947;-tubulin\" SamplesPerPixel=\"1\">"
    "<ome:LightPath/></ome:Channel>"
    "<ome:TiffData IFD=\"0\" PlaneCount=\"20\"><ome:UUID FileName=\"cells.ome.tif\">urn:x"
    "</ome:UUID></ome:TiffData></ome:Pixels></ome:Image>"
    "<ome:Image ID=\"Image:1\"><ome:Pixels SizeX=\"8\" SizeY=\"8\" DimensionOrder=\"XYCZT\"/>"
    "</ome:Image></ome:OME>";
  OmeMetadata ome;
  ASSERT_EQ(ParseOmeXml(xml, ome), "");
  EXPECT_TRUE(ome.IsOme);
  EXPECT_EQ(ome.NumberOfImages, 2);
  EXPECT_EQ(ome.ImageName, "cell & nucleus");
  const OmePixels& p = ome.Pixels;
  EXPECT_EQ(p.SizeX, 64);
  EXPECT_EQ(p.SizeY, 32);
  EXPECT_EQ(p.SizeZ, 10);
  EXPECT_EQ(p.SizeC, 2);
  EXPECT_EQ(p.DimensionOrder, "XYZCT");
  EXPECT_EQ(p.PhysicalSizeX, 0.1);
  EXPECT_EQ(p.PhysicalSizeXUnit, "nm");
  EXPECT_EQ(p.PhysicalSizeY, 0.0);
  EXPECT_EQ(p.PhysicalSizeZUnit, "\xc2\xb5m"); // the default
  ASSERT_EQ(p.Channels.size(), 2u);
  EXPECT_EQ(p.Channels[1].Name, "\xce\xb3-tubulin");
  ASSERT_EQ(p.TiffData.size(), 1u);
  EXPECT_EQ(p.TiffData[0].PlaneCount, 20);
  EXPECT_EQ(p.TiffData[0].FileName, "cells.ome.tif");

  OmeMetadata notOme;
  EXPECT_EQ(ParseOmeXml("<svg width='3'/>", notOme), "");
  EXPECT_FALSE(notOme.IsOme);
  EXPECT_NE(ParseOmeXml("<OME><Image><Pixels SizeX='2' SizeY='2' DimensionOrder='XYZZT'/>"
                        "</Image></OME>",
              notOme)
              .find("DimensionOrder"),
    std::string::npos);
  EXPECT_NE(
    ParseOmeXml("<OME><Image ID='a'>", notOme).find("no Image with a Pixels"), std::string::npos);
}

TEST(ConfocalOmeXml, PlacesPlanesByDimensionOrderAndTiffData)
{
  OmePixels p;
  p.SizeZ = 3;
  p.SizeC = 2;
  p.SizeT = 2;
  std::vector<int> page;
  // XYZCT: z fastest, then c, then t: plane (c, z, t) is page z + 3 c + 6 t.
  p.DimensionOrder = "XYZCT";
  ASSERT_EQ(MapOmePlanes(p, 2, 12, page), "");
  for (int t = 0; t < 2; ++t)
    for (int z = 0; z < 3; ++z)
      for (int c = 0; c < 2; ++c)
      {
        EXPECT_EQ(page[static_cast<std::size_t>(c + 2 * (z + 3 * t))], z + 3 * c + 6 * t);
      }
  // XYCZT: c fastest: page c + 2 z + 6 t.
  p.DimensionOrder = "XYCZT";
  ASSERT_EQ(MapOmePlanes(p, 2, 12, page), "");
  EXPECT_EQ(page[1 + 2 * (2 + 3 * 1)], 1 + 2 * 2 + 6 * 1);
  // XYTZC: t fastest: page t + 2 z + 6 c.
  p.DimensionOrder = "XYTZC";
  ASSERT_EQ(MapOmePlanes(p, 2, 12, page), "");
  EXPECT_EQ(page[1 + 2 * (2 + 3 * 0)], 0 + 2 * 2 + 6 * 1);
  // The page count must agree.
  EXPECT_EQ(MapOmePlanes(p, 2, 11, page),
    "OME-XML describes 12 planes (SizeC=2, SizeZ=3, SizeT=2) but the file has 11 pages");
  // TiffData: two blocks, the second starting at t = 1, stored first in the file.
  p.DimensionOrder = "XYZCT";
  OmeTiffData a, b;
  a.HasIFD = true;
  a.IFD = 6;
  a.PlaneCount = 6;
  b.HasIFD = true;
  b.IFD = 0;
  b.FirstT = 1;
  b.PlaneCount = 6;
  p.TiffData = { a, b };
  ASSERT_EQ(MapOmePlanes(p, 2, 12, page), "");
  EXPECT_EQ(page[0], 6);                   // c 0, z 0, t 0
  EXPECT_EQ(page[0 + 2 * (0 + 3 * 1)], 0); // c 0, z 0, t 1
  b.PlaneCount = 5;                        // leaves plane (c 1, z 2, t 1) without a page
  p.TiffData = { a, b };
  EXPECT_NE(
    MapOmePlanes(p, 2, 12, page).find("maps no page to plane c=1 z=2 t=1"), std::string::npos);
  b.PlaneCount = 6;
  a.FileName = "renamed.ome.tif"; // one file name: this file, renamed
  b.FileName = "renamed.ome.tif";
  p.TiffData = { a, b };
  EXPECT_EQ(MapOmePlanes(p, 2, 12, page), "");
  b.FileName = "other.ome.tif";
  p.TiffData = { a, b };
  EXPECT_NE(MapOmePlanes(p, 2, 12, page).find("several files (renamed.ome.tif, other.ome.tif)"),
    std::string::npos);
}

TEST(ConfocalFileSeries, NaturalOrder)
{
  std::vector<std::string> names = { "slice10.tif", "slice2.tif", "slice1.tif", "Slice3.tif",
    "slice02.tif", "a/slice9.tif" };
  NaturalSort(names);
  EXPECT_EQ(names,
    (std::vector<std::string>{
      "Slice3.tif", "a/slice9.tif", "slice1.tif", "slice02.tif", "slice2.tif", "slice10.tif" }));
  EXPECT_TRUE(NaturalLess("z_2_c1", "z_10_c0"));
  EXPECT_FALSE(NaturalLess("x", "x"));
}

TEST(ConfocalFileSeries, ExpandsPatterns)
{
  std::vector<std::string> names;
  ASSERT_EQ(ExpandFilePattern("/d/slice_%03d.tif", 8, 11, names), "");
  EXPECT_EQ(names,
    (std::vector<std::string>{
      "/d/slice_008.tif", "/d/slice_009.tif", "/d/slice_010.tif", "/d/slice_011.tif" }));
  ASSERT_EQ(ExpandFilePattern("100%%_z%d.tif", 9, 10, names), "");
  EXPECT_EQ(names, (std::vector<std::string>{ "100%_z9.tif", "100%_z10.tif" }));
  ASSERT_EQ(ExpandFilePattern("z%-3i|", -1, -1, names), "");
  EXPECT_EQ(names[0], "z-1 |");
  EXPECT_NE(ExpandFilePattern("%s.tif", 0, 1, names).find("other than %d"), std::string::npos);
  EXPECT_NE(ExpandFilePattern("a.tif", 0, 1, names).find("exactly one"), std::string::npos);
  EXPECT_NE(ExpandFilePattern("%d_%d.tif", 0, 1, names).find("exactly one"), std::string::npos);
  EXPECT_NE(ExpandFilePattern("%d.tif", 3, 2, names).find("empty"), std::string::npos);
}

TEST(ConfocalFileSeries, FindsGaps)
{
  EXPECT_EQ(FindSeriesGap({ "s_08.tif", "s_09.tif", "s_10.tif" }), 0u);
  EXPECT_EQ(FindSeriesGap({ "s_1.tif", "s_2.tif", "s_4.tif", "s_5.tif" }), 2u);
  EXPECT_EQ(FindSeriesGap({ "red.tif", "green.tif" }), 0u); // not numbered
  EXPECT_EQ(FindSeriesGap({ "a_1.tif", "b_3.tif" }), 0u);   // not one series
  EXPECT_EQ(FindSeriesGap({ "c1_z1.tif", "c1_z2.tif", "c1_z3.tif" }), 0u);
}

TEST(ConfocalTiffStructure, PagesOfThirdPartyFiles)
{
  TiffStructure t;
  ASSERT_EQ(ReadTiffStructure(Data("_blobs_3d_fiji_skeleton.tif"), t), "");
  EXPECT_TRUE(t.BigEndian);
  EXPECT_FALSE(t.BigTiff);
  ASSERT_EQ(t.Pages.size(), 30u);
  EXPECT_EQ(t.Pages[29].Width, 32u);
  EXPECT_EQ(t.Pages[29].Height, 32u);
  EXPECT_EQ(t.Pages[0].BitsPerSample, 8);
  EXPECT_EQ(t.Pages[0].ImageDescription.rfind("ImageJ=1.53c\nimages=30\nslices=30\n", 0), 0u);

  ASSERT_EQ(ReadTiffStructure(Data("multipage_rgb.tif"), t), "");
  ASSERT_EQ(t.Pages.size(), 2u);
  EXPECT_EQ(t.Pages[1].SamplesPerPixel, 3);
  EXPECT_EQ(t.Pages[1].PlanarConfiguration, 2);
  EXPECT_EQ(t.Pages[1].SampleFormat, 3);
  EXPECT_EQ(t.Pages[1].BitsPerSample, 64);
  EXPECT_EQ(DescribeSampleType(t.Pages[1]), "float64");

  ASSERT_EQ(ReadTiffStructure(Data("multipage.tif"), t), "");
  EXPECT_TRUE(t.Pages[0].HasResolution);
  EXPECT_EQ(t.Pages[0].XResolution, 72.0);
  EXPECT_EQ(t.Pages[0].ResolutionUnit, 2);

  ASSERT_EQ(ReadTiffStructure(Fixture("plain_bigtiff.tif"), t), "");
  EXPECT_TRUE(t.BigTiff);
  EXPECT_EQ(t.Pages.size(), 3u);
  ASSERT_EQ(ReadTiffStructure(Fixture("plain_tiles_be_float.tif"), t), "");
  EXPECT_TRUE(t.Pages[0].Tiled);
  EXPECT_EQ(t.Pages[0].DataBlocks, 9u); // ceil(45 / 16) * ceil(37 / 16)
}

TEST(ConfocalTiffStructure, Rationals)
{
  std::uint32_t n = 0, d = 0;
  ToTiffRational(1 / 0.3, n, d);
  EXPECT_EQ(n, 3333333333u);
  EXPECT_EQ(d, 1000000000u);
  ToTiffRational(1 / 1.24, n, d);
  EXPECT_EQ(n, 1000000000u);
  EXPECT_EQ(d, 1240000000u);
  ToTiffRational(5.0, n, d);
  EXPECT_EQ(static_cast<double>(n) / d, 5.0);
  ToTiffRational(0.0, n, d);
  EXPECT_EQ(n, 1u);
  EXPECT_EQ(d, 1u);
}

namespace
{
TiffPage GreyPage(std::uint32_t w, std::uint32_t h, std::uint16_t bits = 16)
{
  TiffPage p;
  p.Width = w;
  p.Height = h;
  p.BitsPerSample = bits;
  p.Photometric = 1;
  return p;
}
} // namespace

TEST(ConfocalStackLayout, ImageJDescriptionThatDoesNotAddUpIsAPlainStack)
{
  TiffStructure t;
  for (int k = 0; k < 6; ++k)
  {
    t.Pages.push_back(GreyPage(4, 3));
  }
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nimages=6\nchannels=4\nslices=2\n";
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "s.tif" }, layout), "");
  EXPECT_EQ(layout.Slices, 6);
  EXPECT_EQ(layout.PageChannels, 1);
  ASSERT_EQ(layout.Warnings.size(), 1u);
  EXPECT_NE(layout.Warnings[0].find("do not make images=6"), std::string::npos);
}

TEST(ConfocalStackLayout, CalibrationPriority)
{
  // OME-XML beats the ImageJ-like resolution tags; ImageJ's unit beats ResolutionUnit.
  TiffStructure t;
  t.Pages.push_back(GreyPage(4, 3));
  t.Pages[0].HasResolution = true;
  t.Pages[0].XResolution = 2.0;
  t.Pages[0].YResolution = 4.0;
  t.Pages[0].ResolutionUnit = 3; // cm: 5000 um x 2500 um, z = x
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SpacingSource, "TIFF resolution tags");
  EXPECT_EQ(layout.Spacing[0], 5000.0);
  EXPECT_EQ(layout.Spacing[1], 2500.0);
  EXPECT_EQ(layout.Spacing[2], 5000.0);

  t.Pages[0].ImageDescription = "ImageJ=1.53t\nunit=nm\nspacing=300\n";
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SpacingSource, "ImageJ");
  EXPECT_DOUBLE_EQ(layout.Spacing[0], 0.5e-3);
  EXPECT_DOUBLE_EQ(layout.Spacing[1], 0.25e-3);
  EXPECT_DOUBLE_EQ(layout.Spacing[2], 0.3);

  // ImageJ without a unit takes the ResolutionUnit (cm) for x, y and spacing=.
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nspacing=0.01\n";
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_DOUBLE_EQ(layout.Spacing[2], 100.0);

  t.Pages[0].ImageDescription =
    "<OME><Image><Pixels SizeX='4' SizeY='3' DimensionOrder='XYZCT' PhysicalSizeX='0.2' "
    "PhysicalSizeZ='1' PhysicalSizeZUnit='mm'/></Image></OME>";
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SpacingSource, "OME-XML");
  EXPECT_DOUBLE_EQ(layout.Spacing[0], 0.2);
  EXPECT_DOUBLE_EQ(layout.Spacing[1], 0.2); // Y missing: equal to X
  EXPECT_DOUBLE_EQ(layout.Spacing[2], 1000.0);

  // ImageJ with unit=pixel is uncalibrated even with resolution tags.
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nunit=pixel\n";
  t.Pages[0].ResolutionUnit = 1;
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SpacingUnit, "pixel");
  EXPECT_EQ(layout.Spacing[0], 1.0);
}

TEST(ConfocalStackLayout, SignificantBitsFromImageJRange)
{
  TiffStructure t;
  t.Pages.push_back(GreyPage(4, 3));
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nmin=0.0\nmax=1023.0\n";
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SignificantBits, 10);
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nmin=0.0\nmax=3000.0\n"; // a display choice
  ASSERT_EQ(BuildStackLayout({ t }, { "a.tif" }, layout), "");
  EXPECT_EQ(layout.SignificantBits, 16);
}

TEST(ConfocalUnits, SecondsPerUnit)
{
  EXPECT_EQ(SecondsPerUnit("s"), 1.0);
  EXPECT_EQ(SecondsPerUnit(" sec "), 1.0);
  EXPECT_EQ(SecondsPerUnit("ms"), 1e-3);
  EXPECT_EQ(SecondsPerUnit("\xc2\xb5s"), 1e-6);
  EXPECT_EQ(SecondsPerUnit("min"), 60.0);
  EXPECT_EQ(SecondsPerUnit("hr"), 3600.0);
  EXPECT_EQ(SecondsPerUnit("pixel"), 0.0);
  EXPECT_EQ(SecondsPerUnit("um"), 0.0);
}

TEST(ConfocalImageJ, FrameIntervalAndChannelLuts)
{
  const ImageJDescription d =
    ParseImageJDescription("ImageJ=1.53t\nframes=3\nfinterval=2.5\ntunit=min\n");
  EXPECT_EQ(d.FrameInterval, 2.5);
  EXPECT_EQ(d.TimeUnit, "min");
  EXPECT_EQ(ParseImageJDescription("ImageJ=1.53t\nfinterval=-1\n").FrameInterval, 0.0);
  // tifffile stored a green and a magenta ramp as the "luts" of ij_luts.tif.
  TiffStructure t;
  ASSERT_EQ(ReadTiffStructure(Fixture("ij_luts.tif"), t), "");
  ImageJMetadata m;
  ASSERT_TRUE(ParseImageJMetadata(t.Pages[0].IJMetadata, t.Pages[0].IJMetadataByteCounts, m));
  ASSERT_EQ(m.Luts.size(), 2u);
  EXPECT_EQ(m.Luts[0][255], 0);             // red of the green LUT
  EXPECT_EQ(m.Luts[0][256 + 255], 255);     // its green
  EXPECT_EQ(m.Luts[1][2 * 256 + 200], 200); // blue of the magenta LUT
}

TEST(ConfocalOmeXml, ChannelColorAndTimeIncrement)
{
  OmeMetadata ome;
  ASSERT_EQ(ParseOmeXml("<OME><Image><Pixels SizeX='2' SizeY='2' TimeIncrement='250' "
                        "TimeIncrementUnit='ms' DimensionOrder='XYZCT'>"
                        "<Channel Color='-16776961'/><Channel Color='16711935'/>"
                        "<Channel Color='-1'/><Channel Color='blue'/><Channel/>"
                        "</Pixels></Image></OME>",
              ome),
    "");
  EXPECT_EQ(ome.Pixels.TimeIncrement, 250.0);
  EXPECT_EQ(ome.Pixels.TimeIncrementUnit, "ms");
  const auto& c = ome.Pixels.Channels;
  ASSERT_EQ(c.size(), 5u);
  const std::uint8_t red[4] = { 255, 0, 0, 255 }, green[4] = { 0, 255, 0, 255 },
                     white[4] = { 255, 255, 255, 255 };
  EXPECT_TRUE(c[0].HasColor && std::equal(red, red + 4, c[0].Color));
  EXPECT_TRUE(c[1].HasColor && std::equal(green, green + 4, c[1].Color));
  EXPECT_TRUE(c[2].HasColor && std::equal(white, white + 4, c[2].Color));
  EXPECT_FALSE(c[3].HasColor); // not an integer
  EXPECT_FALSE(c[4].HasColor);
}

TEST(ConfocalPalette, ColourOfALookupTable)
{
  std::vector<std::uint16_t> ramp(256), zero(256, 0), inverted(256);
  for (int i = 0; i < 256; ++i)
  {
    ramp[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(i * 256); // ImageJ's scale
    inverted[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>((255 - i) * 257);
  }
  std::array<double, 3> colour;
  EXPECT_FALSE(LookupTableColor(ramp, ramp, ramp, colour));             // grey
  EXPECT_FALSE(LookupTableColor(inverted, inverted, inverted, colour)); // inverted grey
  EXPECT_FALSE(LookupTableColor(zero, zero, zero, colour));             // black
  ASSERT_TRUE(LookupTableColor(zero, ramp, zero, colour));
  EXPECT_EQ(colour, (std::array<double, 3>{ 0.0, 1.0, 0.0 })); // 65280 / 65280
  ASSERT_TRUE(LookupTableColor(ramp, zero, ramp, colour));
  EXPECT_EQ(colour, (std::array<double, 3>{ 1.0, 0.0, 1.0 }));
  // The brightest entry, not the last: a table that falls back to dark red at its top.
  std::vector<std::uint16_t> r(4), g(4), b(4, 0);
  r = { 0, 100, 200, 50 };
  g = { 0, 100, 200, 0 };
  ASSERT_TRUE(LookupTableColor(r, g, b, colour));
  EXPECT_EQ(colour, (std::array<double, 3>{ 1.0, 1.0, 0.0 }));
  EXPECT_FALSE(LookupTableColor({}, {}, {}, colour));
}

TEST(ConfocalLsm, RecordOfAFileLaidOutAsZeissWrites)
{
  TiffStructure t;
  ASSERT_EQ(ReadTiffStructure(Fixture("lsm_2ch.lsm"), t), "");
  ASSERT_TRUE(t.IsLsm());
  ASSERT_EQ(t.Pages.size(), 10u); // 5 images, each followed by its thumbnail
  for (std::size_t p = 0; p < t.Pages.size(); ++p)
  {
    EXPECT_EQ(t.Pages[p].Reduced, p % 2 == 1) << p;
  }
  // The two BitsPerSample values stored apart: read where the offset points, and patched in.
  EXPECT_EQ(t.Pages[0].BitsPerSample, 8);
  EXPECT_FALSE(t.Pages[0].MixedBitsPerSample);
  EXPECT_EQ(t.Patches.size(), 5u);
  LsmInfo info;
  ASSERT_EQ(ParseLsmInfo(t.Pages[0].LsmInfo, info), "");
  EXPECT_EQ(info.DimensionX, 20);
  EXPECT_EQ(info.DimensionY, 24);
  EXPECT_EQ(info.DimensionZ, 5);
  EXPECT_EQ(info.DimensionChannels, 2);
  EXPECT_EQ(info.DimensionTime, 1);
  EXPECT_EQ(info.DataType, 1);
  EXPECT_EQ(info.VoxelSize[0], 0.0225e-6);
  EXPECT_EQ(info.VoxelSize[2], 0.125e-6);
  ASSERT_EQ(ParseLsmChannelColors(t.LsmChannelColors, info), "");
  EXPECT_EQ(info.Names, (std::vector<std::string>{ "Ch1-T1", "Ch2-T2" }));
  ASSERT_EQ(info.Colors.size(), 2u);
  EXPECT_EQ(info.Colors[1], (std::array<std::uint8_t, 3>{ 255, 0, 255 }));

  // Records that are none.
  std::vector<std::uint8_t> record = t.Pages[0].LsmInfo;
  record[0] ^= 1;
  EXPECT_NE(ParseLsmInfo(record, info).find("magic number"), std::string::npos);
  record = t.Pages[0].LsmInfo;
  record.resize(60);
  EXPECT_NE(ParseLsmInfo(record, info).find("too short"), std::string::npos);
  std::vector<std::uint8_t> block = t.LsmChannelColors;
  block[12] = 250; // the colours' offset past the block
  EXPECT_NE(ParseLsmChannelColors(block, info).find("corrupt"), std::string::npos);
  block.resize(10);
  EXPECT_NE(ParseLsmChannelColors(block, info).find("cut short"), std::string::npos);
}

TEST(ConfocalLsm, ScanTypesThatRunThroughTimeFirst)
{
  bool known = false;
  for (int scan : { 0, 1, 2, 4, 6, 8, 10 })
  {
    EXPECT_FALSE(LsmTimeFirst(scan, known)) << scan;
    EXPECT_TRUE(known);
  }
  for (int scan : { 3, 5, 7, 9 })
  {
    EXPECT_TRUE(LsmTimeFirst(scan, known)) << scan;
  }
  EXPECT_FALSE(LsmTimeFirst(11, known));
  EXPECT_FALSE(known);
}

TEST(ConfocalStackLayout, PalettePages)
{
  TiffStructure t;
  t.Pages.push_back(GreyPage(4, 3, 8));
  t.Pages[0].Photometric = 3;
  t.Pages[0].ColorMapEntries = 256;
  t.Pages.push_back(t.Pages[0]);
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "p.tif" }, layout), "");
  EXPECT_TRUE(layout.Palette);
  EXPECT_EQ(layout.Slices, 2);
  EXPECT_FALSE(layout.HasChannelColor(0)); // (no ColorMap values kept here)
  t.Pages[1].ColorMapEntries = 16;
  EXPECT_EQ(BuildStackLayout({ t }, { "p.tif" }, layout),
    "p.tif: page 1: its palette (ColorMap) has 16 entries, but 8-bit samples need 256");
  t.Pages[1].ColorMapEntries = 0;
  EXPECT_EQ(BuildStackLayout({ t }, { "p.tif" }, layout),
    "p.tif: page 1: it is a palette page without a palette (no ColorMap tag)");
  t.Pages.resize(1);
  t.Pages[0].SamplesPerPixel = 3;
  EXPECT_NE(BuildStackLayout({ t }, { "p.tif" }, layout).find("palette page with 3 samples"),
    std::string::npos);
  t.Pages[0].SamplesPerPixel = 1;
  t.Pages[0].SampleFormat = 3;
  t.Pages[0].BitsPerSample = 32;
  EXPECT_NE(BuildStackLayout({ t }, { "p.tif" }, layout).find("palette page of float32"),
    std::string::npos);
}

TEST(ConfocalStackLayout, ThumbnailsAreNoSlices)
{
  TiffStructure t;
  for (int k = 0; k < 3; ++k)
  {
    t.Pages.push_back(GreyPage(8, 6));
    t.Pages.push_back(GreyPage(4, 3)); // a thumbnail of another size
    t.Pages.back().Reduced = true;
  }
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "t.tif" }, layout), "");
  EXPECT_EQ(layout.Slices, 3);
  EXPECT_EQ(layout.PageOfPlane, (std::vector<int>{ 0, 2, 4 }));
}

TEST(ConfocalStackLayout, SingleRgbPageThatImageJCallsThreeChannels)
{
  TiffStructure t;
  t.Pages.push_back(GreyPage(4, 3));
  t.Pages[0].Photometric = 2;
  t.Pages[0].SamplesPerPixel = 3;
  t.Pages[0].ImageDescription = "ImageJ=1.53t\nchannels=3\nmode=composite\n";
  StackLayout layout;
  ASSERT_EQ(BuildStackLayout({ t }, { "rgb.tif" }, layout), "");
  EXPECT_TRUE(layout.Warnings.empty());
  EXPECT_EQ(layout.PageChannels, 1);
  EXPECT_EQ(layout.NumberOfChannels(), 3);
  EXPECT_EQ(layout.Slices, 1);
}

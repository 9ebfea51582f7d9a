#include "confocalStackLayout.h"

#include "confocalImageJ.h"
#include "confocalLsm.h"
#include "confocalOmeXml.h"
#include "confocalPalette.h"
#include "confocalUnits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace confocal::io
{
namespace
{

// Maps a page's BitsPerSample and SampleFormat to a supported type, or says why not.
std::string PageType(const TiffPage& page, SampleType& type)
{
  if (page.MixedBitsPerSample)
  {
    return "its samples have different bit depths, which is not supported";
  }
  const int bits = page.BitsPerSample;
  const int format = page.SampleFormat == 4 ? 1 : page.SampleFormat; // void: as unsigned
  const std::string what = DescribeSampleType(page);
  const char* supported =
    " (supported: 8/16/32-bit integers, 16/32/64-bit floats, 10/12/14-bit packed unsigned)";
  if (format == 1)
  {
    switch (bits)
    {
      case 8:
        type = SampleType::UInt8;
        return std::string();
      case 16:
        type = SampleType::UInt16;
        return std::string();
      case 32:
        type = SampleType::UInt32;
        return std::string();
      case 10:
      case 12:
      case 14:
        type = SampleType::UInt16Packed;
        return std::string();
      default:
        break;
    }
  }
  else if (format == 2)
  {
    switch (bits)
    {
      case 8:
        type = SampleType::Int8;
        return std::string();
      case 16:
        type = SampleType::Int16;
        return std::string();
      case 32:
        type = SampleType::Int32;
        return std::string();
      default:
        break;
    }
  }
  else if (format == 3)
  {
    switch (bits)
    {
      case 16:
        type = SampleType::Float16;
        return std::string();
      case 32:
        type = SampleType::Float32;
        return std::string();
      case 64:
        type = SampleType::Float64;
        return std::string();
      default:
        break;
    }
  }
  return "its samples are " + what + ", which is not supported" + supported;
}

// Why a palette page cannot be read as its stored indices, or "".
std::string PaletteProblem(const TiffPage& page, SampleType type)
{
  if (page.SamplesPerPixel != 1)
  {
    return "it is a palette page with " + std::to_string(page.SamplesPerPixel) +
      " samples per pixel (a palette indexes one)";
  }
  if (type != SampleType::UInt8 && type != SampleType::UInt16)
  {
    return "it is a palette page of " + DescribeSampleType(page) +
      " samples (a palette is indexed by 8 or 16-bit unsigned samples)";
  }
  if (page.ColorMapEntries == 0)
  {
    return "it is a palette page without a palette (no ColorMap tag)";
  }
  const std::uint64_t needed = 1ULL << page.BitsPerSample;
  if (page.ColorMapEntries < needed)
  {
    return "its palette (ColorMap) has " + std::to_string(page.ColorMapEntries) + " entries, but " +
      std::to_string(page.BitsPerSample) + "-bit samples need " + std::to_string(needed);
  }
  return std::string();
}

std::string PageProblem(const TiffPage& page)
{
  SampleType type;
  const std::string typeProblem = PageType(page, type);
  if (!typeProblem.empty())
  {
    return typeProblem;
  }
  switch (page.Photometric)
  {
    case 0: // min-is-white: values are kept as stored (as tifffile does)
    case 1:
    case 2:
    case 0xFFFF:
      return std::string();
    case 3: // palette: the stored index is the intensity (as ImageJ, tifffile, napari read it)
      return PaletteProblem(page, type);
    default:
      return "its photometric interpretation is " + DescribePhotometric(page.Photometric) +
        ", which is not supported (grey, RGB or palette only)";
  }
}

std::string Size(const TiffPage& p)
{
  return std::to_string(p.Width) + "x" + std::to_string(p.Height);
}

// Why page `p` cannot be a slice of a stack whose reference page is `ref`, or "".
std::string Mismatch(
  const TiffPage& p, const TiffPage& ref, const std::string& thisPage, const std::string& refPage)
{
  if (p.Width != ref.Width || p.Height != ref.Height)
  {
    return thisPage + " is " + Size(p) + ", " + refPage + " is " + Size(ref);
  }
  if (p.SamplesPerPixel != ref.SamplesPerPixel)
  {
    return thisPage + " has " + std::to_string(p.SamplesPerPixel) + " samples per pixel, " +
      refPage + " has " + std::to_string(ref.SamplesPerPixel);
  }
  if (p.BitsPerSample != ref.BitsPerSample || p.SampleFormat != ref.SampleFormat)
  {
    return thisPage + " is " + DescribeSampleType(p) + ", " + refPage + " is " +
      DescribeSampleType(ref);
  }
  if ((p.Photometric == 2) != (ref.Photometric == 2))
  {
    return thisPage + " is " + DescribePhotometric(p.Photometric) + ", " + refPage + " is " +
      DescribePhotometric(ref.Photometric);
  }
  if (p.Photometric == 3)
  {
    SampleType type;
    PageType(p, type);
    if (const std::string problem = PaletteProblem(p, type); !problem.empty())
    {
      return thisPage + ": " + problem;
    }
  }
  return std::string();
}

// The pages of a file that are images of the stack: all but the reduced-resolution ones
// (thumbnails) after the first page.
std::vector<int> FullResolutionPages(const TiffStructure& file, int firstGlobalPage)
{
  std::vector<int> pages;
  for (std::size_t p = 0; p < file.Pages.size(); ++p)
  {
    if (p == 0 || !file.Pages[p].Reduced)
    {
      pages.push_back(firstGlobalPage + static_cast<int>(p));
    }
  }
  return pages;
}

constexpr double NoColor = std::numeric_limits<double>::quiet_NaN();

std::array<double, 3> ByteColor(const std::uint8_t rgb[3])
{
  if (rgb[0] == 0 && rgb[1] == 0 && rgb[2] == 0)
  {
    return { NoColor, NoColor, NoColor }; // black shows nothing: no colour
  }
  return { rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0 };
}

// The colour of a table of n entries per component stored one component after the other.
template <typename T>
std::array<double, 3> TableColor(const T* table, std::size_t n)
{
  std::vector<std::uint16_t> r(table, table + n), g(table + n, table + 2 * n),
    b(table + 2 * n, table + 3 * n);
  std::array<double, 3> colour;
  if (!LookupTableColor(r, g, b, colour))
  {
    return { NoColor, NoColor, NoColor };
  }
  return colour;
}

struct Calibration
{
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  std::string Unit = "pixel";
  std::string Source = "none";
};

Calibration Calibrate(
  const TiffPage& page, const ImageJDescription& ij, const OmeMetadata& ome, bool useOme)
{
  Calibration cal;
  // 1. OME-XML physical sizes.
  if (useOme && ome.IsOme && (ome.Pixels.PhysicalSizeX > 0.0 || ome.Pixels.PhysicalSizeY > 0.0))
  {
    const OmePixels& p = ome.Pixels;
    const double fx = MicrometresPerUnit(p.PhysicalSizeXUnit);
    const double fy = MicrometresPerUnit(p.PhysicalSizeYUnit);
    const double fz = MicrometresPerUnit(p.PhysicalSizeZUnit);
    double dx = p.PhysicalSizeX > 0.0 && fx > 0.0 ? p.PhysicalSizeX * fx : 0.0;
    double dy = p.PhysicalSizeY > 0.0 && fy > 0.0 ? p.PhysicalSizeY * fy : 0.0;
    if (dx == 0.0)
      dx = dy;
    if (dy == 0.0)
      dy = dx;
    if (dx > 0.0)
    {
      const double dz = p.PhysicalSizeZ > 0.0 && fz > 0.0 ? p.PhysicalSizeZ * fz : dx;
      cal.Spacing[0] = dx;
      cal.Spacing[1] = dy;
      cal.Spacing[2] = dz;
      cal.Unit = "um";
      cal.Source = "OME-XML";
      return cal;
    }
  }
  const bool hasResolution = page.HasResolution && page.XResolution > 0.0 &&
    std::isfinite(page.XResolution) && page.YResolution > 0.0 && std::isfinite(page.YResolution);
  // 2. ImageJ: 1/XResolution, 1/YResolution and spacing= in unit= (else in ResolutionUnit).
  if (ij.IsImageJ)
  {
    double f = MicrometresPerUnit(ij.Unit);
    if (f == 0.0 && hasResolution)
    {
      f = MicrometresPerResolutionUnit(page.ResolutionUnit);
    }
    if (f > 0.0)
    {
      double fy = ij.YUnit.empty() ? f : MicrometresPerUnit(ij.YUnit);
      double fz = ij.ZUnit.empty() ? f : MicrometresPerUnit(ij.ZUnit);
      fy = fy > 0.0 ? fy : f;
      fz = fz > 0.0 ? fz : f;
      cal.Spacing[0] = (hasResolution ? 1.0 / page.XResolution : 1.0) * f;
      cal.Spacing[1] = (hasResolution ? 1.0 / page.YResolution : 1.0) * fy;
      cal.Spacing[2] = ij.Spacing * fz;
      cal.Unit = "um";
      cal.Source = "ImageJ";
      return cal;
    }
    return cal; // ImageJ says uncalibrated; do not reinterpret its resolution tags
  }
  // 3. TIFF resolution tags in inch or centimetre.
  const double f = MicrometresPerResolutionUnit(page.ResolutionUnit);
  if (hasResolution && f > 0.0)
  {
    cal.Spacing[0] = f / page.XResolution;
    cal.Spacing[1] = f / page.YResolution;
    cal.Spacing[2] = cal.Spacing[0];
    cal.Unit = "um";
    cal.Source = "TIFF resolution tags";
  }
  return cal;
}

// b if value is 2^b - 1 for 8 < b < 16, else 0.
int BitsOfMaximum(double value)
{
  for (int b = 9; b < 16; ++b)
  {
    if (value == static_cast<double>((1 << b) - 1))
    {
      return b;
    }
  }
  return 0;
}

int SignificantBitsOf(SampleType type, int bitsPerSample, const ImageJDescription& ij,
  const ImageJMetadata& ijm, int channels)
{
  switch (type)
  {
    case SampleType::Float16:
    case SampleType::Float32:
    case SampleType::Float64:
      return 0;
    case SampleType::UInt16Packed:
      return bitsPerSample;
    case SampleType::UInt16:
    {
      // ImageJ's display range 0..2^b-1 is how 10/12/14-bit camera data is usually marked.
      if (ij.HasRange && ij.Min >= 0.0 && BitsOfMaximum(ij.Max) > 0)
      {
        return BitsOfMaximum(ij.Max);
      }
      if (static_cast<int>(ijm.Ranges.size()) == 2 * channels && channels > 0)
      {
        int bits = 0;
        double top = 0.0;
        for (int c = 0; c < channels; ++c)
        {
          top = std::max(top, ijm.Ranges[static_cast<std::size_t>(2 * c + 1)]);
        }
        bits = BitsOfMaximum(top);
        if (bits > 0)
        {
          return bits;
        }
      }
      return 16;
    }
    default:
      return bitsPerSample;
  }
}

std::string DefaultChannelName(int channel, int samplesPerPage, bool rgb)
{
  static const char* rgba[] = { "red", "green", "blue", "alpha" };
  if (rgb && samplesPerPage >= 3 && channel < samplesPerPage && channel < 4)
  {
    return rgba[channel];
  }
  return "channel " + std::to_string(channel);
}

} // namespace

const char* SampleTypeName(SampleType type)
{
  switch (type)
  {
    case SampleType::UInt8:
      return "uint8";
    case SampleType::Int8:
      return "int8";
    case SampleType::UInt16:
      return "uint16";
    case SampleType::Int16:
      return "int16";
    case SampleType::UInt32:
      return "uint32";
    case SampleType::Int32:
      return "int32";
    case SampleType::Float16:
      return "float16";
    case SampleType::Float32:
      return "float32";
    case SampleType::Float64:
      return "float64";
    case SampleType::UInt16Packed:
      return "uint16 (packed)";
  }
  return "?";
}

void StackLayout::Locate(int page, int& file, int& localPage) const
{
  // The last file whose first page is <= page.
  const auto next =
    std::upper_bound(this->FirstPageOfFile.begin(), this->FirstPageOfFile.end() - 1, page);
  file = static_cast<int>(next - this->FirstPageOfFile.begin()) - 1;
  localPage = page - this->FirstPageOfFile[static_cast<std::size_t>(file)];
}

std::string BuildStackLayout(const std::vector<TiffStructure>& files,
  const std::vector<std::string>& names, StackLayout& layout)
{
  layout = StackLayout();
  if (files.empty() || files.size() != names.size() || files[0].Pages.empty())
  {
    return "no pages to read";
  }
  const std::string& name0 = names[0];
  const TiffPage& page0 = files[0].Pages[0];
  if (const std::string problem = PageProblem(page0); !problem.empty())
  {
    return name0 + ": page 0: " + problem;
  }
  PageType(page0, layout.Type);
  layout.Width = static_cast<int>(page0.Width);
  layout.Height = static_cast<int>(page0.Height);
  layout.SamplesPerPage = page0.SamplesPerPixel;
  layout.BitsPerSample = page0.BitsPerSample;
  layout.Photometric = page0.Photometric == 2;
  layout.MinIsWhite = page0.Photometric == 0;
  layout.Palette = page0.Photometric == 3;
  layout.FirstPageOfFile.push_back(0);
  std::vector<int> images; // the full-resolution pages of all files, in order
  for (const TiffStructure& f : files)
  {
    const std::vector<int> full = FullResolutionPages(f, layout.FirstPageOfFile.back());
    images.insert(images.end(), full.begin(), full.end());
    layout.FirstPageOfFile.push_back(
      layout.FirstPageOfFile.back() + static_cast<int>(f.Pages.size()));
    for (const TiffPage& p : f.Pages)
    {
      layout.PageCompression.push_back(p.Compression);
    }
  }
  const int totalImages = static_cast<int>(images.size());
  const auto everyImageASlice = [&]()
  {
    layout.Slices = totalImages;
    layout.PageOfPlane = images;
  };

  const ImageJDescription ij = ParseImageJDescription(page0.ImageDescription);
  ImageJMetadata ijm;
  if (ij.IsImageJ)
  {
    ParseImageJMetadata(page0.IJMetadata, page0.IJMetadataByteCounts, ijm);
  }
  OmeMetadata ome;
  if (const std::string problem = ParseOmeXml(page0.ImageDescription, ome); !problem.empty())
  {
    return name0 + ": " + problem;
  }
  const bool series = files.size() > 1;
  const bool lsm = !series && !ome.IsOme && files[0].IsLsm();
  LsmInfo lsmi;
  const int S = layout.SamplesPerPage;

  if (series)
  {
    layout.Kind = "file series";
    everyImageASlice();
    for (std::size_t f = 0; f < files.size(); ++f)
    {
      for (std::size_t p = 0; p < files[f].Pages.size(); ++p)
      {
        if (p > 0 && files[f].Pages[p].Reduced)
        {
          continue;
        }
        const std::string problem = Mismatch(files[f].Pages[p], page0,
          files[f].Pages.size() > 1 ? "page " + std::to_string(p) : std::string("it"),
          name0 + (files[0].Pages.size() > 1 ? " page 0" : ""));
        if (!problem.empty())
        {
          return names[f] + ": " + problem;
        }
      }
    }
  }
  else if (ome.IsOme)
  {
    layout.Kind = "OME-TIFF";
    const OmePixels& px = ome.Pixels;
    if (px.SizeX != layout.Width || px.SizeY != layout.Height)
    {
      return name0 + ": OME-XML says the planes are " + std::to_string(px.SizeX) + "x" +
        std::to_string(px.SizeY) + ", page 0 is " + Size(page0);
    }
    if (px.SizeC % S != 0)
    {
      return name0 + ": OME-XML SizeC=" + std::to_string(px.SizeC) + " is not a multiple of the " +
        std::to_string(S) + " samples per page";
    }
    layout.PageChannels = px.SizeC / S;
    layout.Slices = px.SizeZ;
    layout.TimePoints = px.SizeT;
    if (const std::string problem = MapOmePlanes(
          px, layout.PageChannels, static_cast<int>(files[0].Pages.size()), layout.PageOfPlane);
        !problem.empty())
    {
      return name0 + ": " + problem;
    }
    if (ome.NumberOfImages > 1)
    {
      layout.Warnings.push_back("the file holds " + std::to_string(ome.NumberOfImages) +
        " OME images; only the first is read");
    }
  }
  else if (lsm)
  {
    layout.Kind = "LSM";
    if (const std::string problem = ParseLsmInfo(page0.LsmInfo, lsmi); !problem.empty())
    {
      return name0 + ": " + problem;
    }
    const std::string record = name0 + ": its CZ_LSMINFO record (tag 34412) ";
    if (lsmi.DimensionX != layout.Width || lsmi.DimensionY != layout.Height)
    {
      return record + "says the images are " + std::to_string(lsmi.DimensionX) + "x" +
        std::to_string(lsmi.DimensionY) + ", page 0 is " + Size(page0);
    }
    if (lsmi.DimensionChannels != S)
    {
      return record + "says DimensionChannels=" + std::to_string(lsmi.DimensionChannels) +
        " but page 0 has " + std::to_string(S) + (S == 1 ? " sample" : " samples") +
        " per pixel (an LSM page holds every channel as a sample)";
    }
    if (lsmi.DimensionP > 1 || lsmi.DimensionM > 1)
    {
      return record + "describes " + std::to_string(std::max(lsmi.DimensionP, 1)) +
        " positions (DimensionP) and " + std::to_string(std::max(lsmi.DimensionM, 1)) +
        " mosaic tiles (DimensionM): multi-position LSM files are not supported";
    }
    const long long planes = static_cast<long long>(lsmi.DimensionZ) * lsmi.DimensionTime;
    if (lsmi.DimensionZ < 1 || lsmi.DimensionTime < 1 || planes != totalImages)
    {
      return record + "describes " + std::to_string(lsmi.DimensionZ) + " x " +
        std::to_string(lsmi.DimensionTime) +
        " images (DimensionZ x DimensionTime) but the file has " + std::to_string(totalImages) +
        " full-resolution pages";
    }
    if (page0.Compression != 1)
    {
      // (LSM writers store the uncompressed size in the StripByteCounts of compressed pages)
      return name0 + ": its pages are compressed (" + DescribeCompression(page0.Compression) +
        "): compressed LSM files are not supported";
    }
    if (files[0].FileSize >= (1ULL << 32))
    {
      return name0 + ": it is larger than 4 GiB: LSM files store 32-bit offsets that wrap " +
        "around there, which is not supported";
    }
    bool known = true;
    const bool timeFirst = LsmTimeFirst(lsmi.ScanType, known);
    if (!known)
    {
      layout.Warnings.push_back("its CZ_LSMINFO ScanType " + std::to_string(lsmi.ScanType) +
        " is unknown; the pages are read as those of a stack (z first, then time)");
    }
    layout.Slices = lsmi.DimensionZ;
    layout.TimePoints = lsmi.DimensionTime;
    layout.PageOfPlane.resize(static_cast<std::size_t>(totalImages));
    for (int t = 0; t < layout.TimePoints; ++t)
    {
      for (int z = 0; z < layout.Slices; ++z)
      {
        const int image = timeFirst ? t + layout.TimePoints * z : z + layout.Slices * t;
        layout.PageOfPlane[static_cast<std::size_t>(z + layout.Slices * t)] =
          images[static_cast<std::size_t>(image)];
      }
    }
    layout.Photometric = false; // the samples are detector channels, RGB or not
    if (!files[0].LsmChannelColors.empty())
    {
      if (const std::string problem = ParseLsmChannelColors(files[0].LsmChannelColors, lsmi);
          !problem.empty())
      {
        layout.Warnings.push_back(problem + "; the channels get no names or colours from it");
        lsmi.Colors.clear();
        lsmi.Names.clear();
      }
    }
  }
  else if (ij.IsImageJ)
  {
    layout.Kind = "ImageJ hyperstack";
    const int pages = totalImages;
    const int declared = ij.Images > 0 ? ij.Images : pages;
    if (declared != pages)
    {
      std::string msg = name0 + ": the ImageJ description says images=" + std::to_string(declared) +
        " but the file has " + std::to_string(pages) + (pages == 1 ? " page" : " pages");
      if (pages == 1)
      {
        msg += " (ImageJ's contiguous format for stacks over 4 GiB is not supported)";
      }
      return msg;
    }
    // ImageJ opens an RGB page of S samples as S channels and may describe it so (channels=3
    // for a 48-bit RGB composite): those channels are the samples, not pages.
    const int described = ij.Channels > 0 ? ij.Channels : 1;
    const int C = S > 1 && described == S ? 1 : described;
    const int T = ij.Frames > 0 ? ij.Frames : 1;
    // C and T are at most 10^8 each: their product needs 64 bits.
    const long long CT = static_cast<long long>(C) * T;
    const int Z = ij.Slices > 0 ? ij.Slices : static_cast<int>(declared / CT);
    if (Z > 0 && CT * Z == declared)
    {
      layout.PageChannels = C;
      layout.Slices = Z;
      layout.TimePoints = T;
    }
    else
    {
      // ImageJ does the same: a description that does not add up is a plain stack.
      layout.Warnings.push_back("the ImageJ description's channels=" + std::to_string(described) +
        " slices=" + std::to_string(Z) + " frames=" + std::to_string(T) + " do not make images=" +
        std::to_string(declared) + "; read as " + std::to_string(declared) + " slices");
      layout.Slices = declared;
    }
    layout.PageOfPlane = images;
  }
  else
  {
    layout.Kind = "TIFF";
    everyImageASlice();
  }

  if (!series)
  {
    // Every page the stack uses must look like page 0.
    std::vector<bool> checked(files[0].Pages.size(), false);
    for (const int p : layout.PageOfPlane)
    {
      if (checked[static_cast<std::size_t>(p)])
      {
        continue;
      }
      checked[static_cast<std::size_t>(p)] = true;
      const std::string problem = Mismatch(
        files[0].Pages[static_cast<std::size_t>(p)], page0, "page " + std::to_string(p), "page 0");
      if (!problem.empty())
      {
        return name0 + ": " + problem;
      }
    }
  }

  // Channel names.
  const int NC = layout.NumberOfChannels();
  layout.ChannelNames.resize(static_cast<std::size_t>(NC));
  for (int c = 0; c < NC; ++c)
  {
    layout.ChannelNames[static_cast<std::size_t>(c)] =
      DefaultChannelName(c, S, layout.Photometric && layout.PageChannels == 1);
  }
  std::vector<std::string> given(static_cast<std::size_t>(NC));
  if (!series && ome.IsOme)
  {
    const auto& channels = ome.Pixels.Channels;
    if (static_cast<int>(channels.size()) == NC)
    {
      for (int c = 0; c < NC; ++c)
      {
        given[static_cast<std::size_t>(c)] = channels[static_cast<std::size_t>(c)].Name;
      }
    }
  }
  else if (lsm)
  {
    if (static_cast<int>(lsmi.Names.size()) == NC)
    {
      given = lsmi.Names;
    }
    else if (!lsmi.Names.empty())
    {
      layout.Warnings.push_back("its LSM ChannelColors block has " +
        std::to_string(lsmi.Names.size()) + " names for " + std::to_string(NC) +
        " channels; the channels are named channel 0, channel 1, ...");
    }
  }
  else if (!series && ij.IsImageJ && !ijm.Labels.empty() && S == 1)
  {
    if (static_cast<int>(ijm.Labels.size()) == NC && NC > 1)
    {
      given = ijm.Labels; // one label per channel (as tifffile writes them)
    }
    else if (NC > 1 && ijm.Labels.size() == files[0].Pages.size())
    {
      for (int c = 0; c < NC; ++c) // ImageJ's slice labels of the first slice's channels
      {
        given[static_cast<std::size_t>(c)] =
          ijm.Labels[static_cast<std::size_t>(layout.Page(c, 0, 0))];
      }
    }
  }
  for (int c = 0; c < NC; ++c)
  {
    if (!given[static_cast<std::size_t>(c)].empty())
    {
      layout.ChannelNames[static_cast<std::size_t>(c)] = given[static_cast<std::size_t>(c)];
    }
  }

  // Channel colours: the first source that has one per channel.
  layout.ChannelColors.assign(static_cast<std::size_t>(NC), { NoColor, NoColor, NoColor });
  if (!series && ome.IsOme && static_cast<int>(ome.Pixels.Channels.size()) == NC)
  {
    for (int c = 0; c < NC; ++c)
    {
      const OmeChannel& channel = ome.Pixels.Channels[static_cast<std::size_t>(c)];
      if (channel.HasColor)
      {
        layout.ChannelColors[static_cast<std::size_t>(c)] = ByteColor(channel.Color);
      }
    }
  }
  else if (lsm && !lsmi.Colors.empty() && static_cast<int>(lsmi.Colors.size()) != NC)
  {
    layout.Warnings.push_back("its LSM ChannelColors block has " +
      std::to_string(lsmi.Colors.size()) + " colours for " + std::to_string(NC) +
      " channels; the channels get no colours from it");
  }
  else if (lsm && static_cast<int>(lsmi.Colors.size()) == NC)
  {
    for (int c = 0; c < NC; ++c)
    {
      layout.ChannelColors[static_cast<std::size_t>(c)] =
        ByteColor(lsmi.Colors[static_cast<std::size_t>(c)].data());
    }
  }
  else if (!series && ij.IsImageJ && !ijm.Luts.empty() &&
    (static_cast<int>(ijm.Luts.size()) != NC || S != 1))
  {
    layout.Warnings.push_back("the IJMetadata holds " + std::to_string(ijm.Luts.size()) +
      " channel LUTs for " + std::to_string(NC) +
      " channels; the channels get no colours from them");
  }
  else if (!series && ij.IsImageJ && static_cast<int>(ijm.Luts.size()) == NC && S == 1)
  {
    for (int c = 0; c < NC; ++c)
    {
      layout.ChannelColors[static_cast<std::size_t>(c)] =
        TableColor(ijm.Luts[static_cast<std::size_t>(c)].data(), 256);
    }
  }
  else if (NC == 1 && !page0.ColorMap.empty())
  {
    // A palette's, or the display LUT ImageJ stores with 16-bit grey pages.
    layout.ChannelColors[0] = TableColor(page0.ColorMap.data(), page0.ColorMap.size() / 3);
  }

  // Time between time points, in seconds.
  if (!series && ome.IsOme && ome.Pixels.TimeIncrement > 0.0)
  {
    const double f = SecondsPerUnit(ome.Pixels.TimeIncrementUnit);
    if (f > 0.0)
    {
      layout.TimeInterval = ome.Pixels.TimeIncrement * f;
    }
    else
    {
      layout.Warnings.push_back("OME-XML TimeIncrementUnit \"" + ome.Pixels.TimeIncrementUnit +
        "\" is not a time unit; the time points are numbered 0, 1, 2, ... instead");
    }
  }
  else if (lsm && std::isfinite(lsmi.TimeInterval) && lsmi.TimeInterval > 0.0)
  {
    layout.TimeInterval = lsmi.TimeInterval;
  }
  else if (!series && ij.IsImageJ && ij.FrameInterval > 0.0)
  {
    const double f = ij.TimeUnit.empty() ? 1.0 : SecondsPerUnit(ij.TimeUnit);
    if (f > 0.0)
    {
      layout.TimeInterval = ij.FrameInterval * f;
    }
    else
    {
      layout.Warnings.push_back("the ImageJ description's tunit=" + ij.TimeUnit +
        " is not a time unit; the time points are numbered 0, 1, 2, ... instead");
    }
  }
  if (!(layout.TimeInterval < 1e12))
  {
    layout.TimeInterval = 0.0; // (a day is 86400 s: 10^12 s is no frame interval)
  }

  // Voxel size and significant bits.
  Calibration cal;
  if (lsm)
  {
    if (std::all_of(lsmi.VoxelSize, lsmi.VoxelSize + 3, [](double d) { return d > 0.0; }))
    {
      for (int i = 0; i < 3; ++i)
      {
        cal.Spacing[i] = lsmi.VoxelSize[i] * 1e6; // metres to micrometres
      }
      cal.Unit = "um";
      cal.Source = "LSM";
    }
    else
    {
      layout.Warnings.push_back("its CZ_LSMINFO voxel size is not given (VoxelSizeX/Y/Z are not "
                                "all positive); the stack is read uncalibrated");
    }
  }
  else
  {
    cal = Calibrate(page0, ij, ome, true);
  }
  // A resolution of 1e-300 pixels per unit, or spacing=1e308 in metres, is no voxel size: say
  // so and read the stack uncalibrated rather than pass infinities on.
  const bool usable = std::all_of(cal.Spacing, cal.Spacing + 3,
    [](double d) { return std::isfinite(d) && d >= 1e-6 && d <= 1e9; });
  if (!usable)
  {
    std::ostringstream msg;
    msg << "the voxel size from " << cal.Source << " (" << cal.Spacing[0] << ", " << cal.Spacing[1]
        << ", " << cal.Spacing[2]
        << " um) is not a length in [1e-6, 1e9] um; the stack is read uncalibrated";
    layout.Warnings.push_back(msg.str());
    cal = Calibration();
  }
  for (int i = 0; i < 3; ++i)
  {
    layout.Spacing[i] = cal.Spacing[i];
  }
  layout.SpacingUnit = cal.Unit;
  layout.SpacingSource = cal.Source;
  layout.SignificantBits = SignificantBitsOf(layout.Type, layout.BitsPerSample, ij, ijm, NC);
  if (lsm && lsmi.DataType == 2 && layout.Type == SampleType::UInt16)
  {
    layout.SignificantBits = 12; // CZ_LSMINFO DataType 2: 12-bit data
  }
  return std::string();
}

} // namespace confocal::io

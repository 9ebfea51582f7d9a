#include "vtkConfocalStackReader.h"

#include "confocalFileSeries.h"
#include "confocalMemory.h"
#include "confocalStackLayout.h"
#include "confocalTiffStructure.h"
#include "vtkConfocalChannelRanges.h"
#include "vtkConfocalPieces.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <sys/stat.h>
#include <vector>

vtkStandardNewMacro(vtkConfocalStackReader);

namespace
{

int VTKType(confocal::io::SampleType type)
{
  using confocal::io::SampleType;
  switch (type)
  {
    case SampleType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case SampleType::Int8:
      return VTK_SIGNED_CHAR;
    case SampleType::UInt16:
    case SampleType::UInt16Packed:
      return VTK_UNSIGNED_SHORT;
    case SampleType::Int16:
      return VTK_SHORT;
    case SampleType::UInt32:
      return VTK_UNSIGNED_INT;
    case SampleType::Int32:
      return VTK_INT;
    case SampleType::Float16:
    case SampleType::Float32:
      return VTK_FLOAT;
    case SampleType::Float64:
      return VTK_DOUBLE;
  }
  return VTK_VOID;
}

// The type OpenImageIO converts the pages to: the output array's (half floats widen to float).
OIIO::TypeDesc OIIOType(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return OIIO::TypeDesc::UINT8;
    case VTK_SIGNED_CHAR:
      return OIIO::TypeDesc::INT8;
    case VTK_UNSIGNED_SHORT:
      return OIIO::TypeDesc::UINT16;
    case VTK_SHORT:
      return OIIO::TypeDesc::INT16;
    case VTK_UNSIGNED_INT:
      return OIIO::TypeDesc::UINT32;
    case VTK_INT:
      return OIIO::TypeDesc::INT32;
    case VTK_FLOAT:
      return OIIO::TypeDesc::FLOAT;
    default:
      return OIIO::TypeDesc::DOUBLE;
  }
}

// Whether something of that name exists (the directory walker says what is wrong with it if it
// is not a regular file).
bool FileExists(const std::string& name)
{
  struct stat s;
  return ::stat(name.c_str(), &s) == 0;
}

std::string OneLine(std::string text)
{
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ')
  {
    text.pop_back();
  }
  return text;
}

// Reads rows [y0, y1) of a strip page, channels [chBegin, chEnd), into `data` (file row 0) with
// the given strides. Through `scratch`, a contiguous buffer of the file's own sample type:
// OpenImageIO 2.4's read_scanlines into another type or strided memory (interleaved channels,
// rows flipped) allocates 64 MB per call, however few rows it is asked for.
bool ReadRows(OIIO::ImageInput& input, int page, const OIIO::ImageSpec& spec, int y0, int y1,
  int chBegin, int chEnd, OIIO::TypeDesc format, char* data, OIIO::stride_t xstride,
  OIIO::stride_t ystride, std::vector<char>& scratch)
{
  if (!spec.channelformats.empty()) // channels of different types: OpenImageIO converts them
  {
    return input.read_scanlines(page, 0, spec.y + y0, spec.y + y1, spec.z, chBegin, chEnd, format,
      data + y0 * ystride, xstride, ystride);
  }
  const auto pixel = static_cast<OIIO::stride_t>(spec.format.size()) * (chEnd - chBegin);
  const OIIO::stride_t row = pixel * spec.width;
  scratch.resize(static_cast<std::size_t>(row) * static_cast<std::size_t>(y1 - y0));
  return input.read_scanlines(page, 0, spec.y + y0, spec.y + y1, spec.z, chBegin, chEnd,
           OIIO::TypeDesc::UNKNOWN, scratch.data(), pixel, row) &&
    OIIO::convert_image(chEnd - chBegin, spec.width, y1 - y0, 1, scratch.data(), spec.format, pixel,
      row, OIIO::AutoStride, data + y0 * ystride, format, xstride, ystride, OIIO::AutoStride);
}

// Reads channels [chBegin, chBegin + chCount) of one page to `data` (file row 0) with the
// given strides (ystride may be negative); stops early (returning true) when `aborted()`
// becomes true. Uncompressed strips a block of rows per call (a few MB, so that an abort is
// seen within milliseconds), uncompressed tiles whole. Compressed pages one scanline or one
// tile per call on purpose: OpenImageIO 2.4 reads several strips at once through a path that
// ignores decoding errors (a corrupt Deflate or LZW strip comes back as zeros with success),
// and decodes several Deflate tiles in parallel without waiting for their status; single
// scanlines and single tiles report every libtiff/zlib error.
bool ReadPage(OIIO::ImageInput& input, int page, const OIIO::ImageSpec& spec, bool uncompressed,
  int chBegin, int chCount, OIIO::TypeDesc format, char* data, OIIO::stride_t xstride,
  OIIO::stride_t ystride, std::vector<char>& scratch, const std::function<bool()>& aborted)
{
  const int chEnd = chBegin + chCount;
  const bool tiled = spec.tile_width > 0 && spec.tile_height > 0;
  if (uncompressed && tiled)
  {
    // Nothing to decode, and the directory walker checked that every tile lies in the file.
    return input.read_image(page, 0, chBegin, chEnd, format, data, xstride, ystride);
  }
  if (tiled)
  {
    for (int ty = 0; ty < spec.height && !aborted(); ty += spec.tile_height)
    {
      for (int tx = 0; tx < spec.width; tx += spec.tile_width)
      {
        const int x1 = std::min(tx + spec.tile_width, spec.width);
        const int y1 = std::min(ty + spec.tile_height, spec.height);
        char* p = data + ty * ystride + tx * xstride;
        if (!input.read_tiles(page, 0, spec.x + tx, spec.x + x1, spec.y + ty, spec.y + y1, spec.z,
              spec.z + 1, chBegin, chEnd, format, p, xstride, ystride, OIIO::AutoStride))
        {
          return false;
        }
      }
    }
    return true;
  }
  const auto rowBytes = static_cast<std::size_t>(spec.width) * spec.nchannels * format.size();
  const int rows =
    uncompressed ? static_cast<int>(std::max<std::size_t>(1, (8u << 20) / rowBytes)) : 1;
  for (int y = 0; y < spec.height && !aborted(); y += rows)
  {
    const int y1 = std::min(spec.height, y + rows);
    if (!ReadRows(
          input, page, spec, y, y1, chBegin, chEnd, format, data, xstride, ystride, scratch))
    {
      return false;
    }
  }
  return true;
}

// The file as the decoder is to see it: a few bytes of its directories replaced (palette pages
// shown as min-is-black, the BitsPerSample of old LSM writers put in place; see
// confocalTiffStructure.h). The patches are sorted by offset and at most 8 bytes long.
class PatchedFile : public OIIO::Filesystem::IOFile
{
public:
  PatchedFile(const std::string& name, const std::vector<confocal::io::TiffPatch>& patches)
    : IOFile(name, IOProxy::Read)
    , Patches(patches)
  {
  }
  size_t read(void* buffer, size_t size) override
  {
    const int64_t at = this->tell();
    const size_t n = IOFile::read(buffer, size);
    this->Apply(buffer, n, at);
    return n;
  }
  size_t pread(void* buffer, size_t size, int64_t offset) override
  {
    const size_t n = IOFile::pread(buffer, size, offset);
    this->Apply(buffer, n, offset);
    return n;
  }

private:
  // (IOFile::read may call pread: patching twice writes the same bytes.)
  void Apply(void* buffer, size_t n, int64_t at) const
  {
    const auto begin = static_cast<std::uint64_t>(std::max<int64_t>(at, 0));
    const std::uint64_t end = begin + n;
    auto patch =
      std::lower_bound(this->Patches.begin(), this->Patches.end(), begin < 8 ? 0 : begin - 8,
        [](const confocal::io::TiffPatch& p, std::uint64_t offset) { return p.Offset < offset; });
    for (; patch != this->Patches.end() && patch->Offset < end; ++patch)
    {
      for (std::size_t k = 0; k < patch->Bytes.size(); ++k)
      {
        const std::uint64_t byte = patch->Offset + k;
        if (byte >= begin && byte < end)
        {
          static_cast<unsigned char*>(buffer)[byte - begin] = patch->Bytes[k];
        }
      }
    }
  }

  const std::vector<confocal::io::TiffPatch>& Patches;
};

// Decodes pages (z, page channel) into the output array; one job per page, run by
// vtkSMPTools. Each thread keeps its own open file. Errors go to Errors[job] (one line).
struct PageReader
{
  struct Job
  {
    int Z;
    int PageChannel;
    int GlobalPage;
  };
  struct ThreadState
  {
    int File = -1;
    std::shared_ptr<PatchedFile> Proxy; // (declared first: destroyed after Input)
    std::shared_ptr<OIIO::ImageInput> Input;
    std::vector<char> Page; // one page, for a sub-rectangle request
    std::vector<char> Rows; // rows as the file stores them (ReadRows)
  };

  const confocal::io::StackLayout* Layout = nullptr;
  const std::vector<std::string>* Files = nullptr;
  const std::vector<std::vector<confocal::io::TiffPatch>>* Patches = nullptr; // per file
  OIIO::TypeDesc Format;
  int ChBegin = 0;
  int ChCount = 1;
  bool FileLowerLeft = false;
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  char* Base = nullptr;
  OIIO::stride_t PixelStride = 0, RowStride = 0, SliceStride = 0;
  std::function<int(int)> ComponentOfPageChannel;
  std::vector<Job> Jobs;
  std::vector<std::string> Errors;
  vtkSMPThreadLocal<ThreadState> States;
  vtkAlgorithm* Algorithm = nullptr;
  std::atomic<bool> Aborted{ false };

  void operator()(vtkIdType begin, vtkIdType end)
  {
    ThreadState& state = this->States.Local();
    for (vtkIdType j = begin; j < end && !this->Aborted; ++j)
    {
      this->Errors[static_cast<std::size_t>(j)] =
        this->Read(this->Jobs[static_cast<std::size_t>(j)], state);
    }
  }

  // AbortExecute is set by another thread (a GUI, a signal watcher) while the pages are read;
  // it is looked at between blocks of rows, so that a read stops within milliseconds.
  bool CheckAbort()
  {
    if (!this->Aborted && this->Algorithm->GetAbortExecute())
    {
      this->Aborted = true;
    }
    return this->Aborted;
  }

  std::string Read(const Job& job, ThreadState& state)
  {
    const confocal::io::StackLayout& layout = *this->Layout;
    int file = 0, local = 0;
    layout.Locate(job.GlobalPage, file, local);
    const std::string& name = (*this->Files)[static_cast<std::size_t>(file)];
    if (file != state.File)
    {
      state.File = -1;
      state.Input.reset();
      state.Proxy.reset();
      state.Input.reset(OIIO::ImageInput::create("tiff").release());
      OIIO::ImageSpec config, spec;
      config.attribute("oiio:UnassociatedAlpha", 1); // keep alpha samples as stored
      const auto& patches = (*this->Patches)[static_cast<std::size_t>(file)];
      if (!patches.empty())
      {
        state.Proxy = std::make_shared<PatchedFile>(name, patches);
        if (!state.Proxy->opened())
        {
          return name + ": cannot open (" + state.Proxy->error() + ")";
        }
        OIIO::Filesystem::IOProxy* proxy = state.Proxy.get();
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
      }
      if (!state.Input || !state.Input->open(name, spec, config))
      {
        return name + ": cannot open (" +
          (state.Input ? state.Input->geterror() : OIIO::geterror()) + ")";
      }
      state.File = file;
    }
    OIIO::ImageInput& input = *state.Input;
    const OIIO::ImageSpec spec = input.spec_dimensions(local, 0);
    if (spec.width != layout.Width || spec.height != layout.Height ||
      spec.nchannels != layout.SamplesPerPage)
    {
      return name + ": page " + std::to_string(local) + " is not what its directory says (" +
        std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", " +
        std::to_string(spec.nchannels) + " channels)";
    }
    const bool uncompressed = layout.PageCompression[static_cast<std::size_t>(job.GlobalPage)] == 1;
    const auto es = static_cast<OIIO::stride_t>(this->Format.size());
    const int* ext = this->Extent;
    const int nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1;
    char* slice = this->Base + (job.Z - ext[4]) * this->SliceStride +
      this->ComponentOfPageChannel(job.PageChannel) * es;
    bool ok;
    if (nx == layout.Width && ny == layout.Height)
    {
      // Straight into the interleaved output, rows flipped by a negative row stride.
      char* first = this->FileLowerLeft ? slice : slice + (ny - 1) * this->RowStride;
      ok = ReadPage(input, local, spec, uncompressed, this->ChBegin, this->ChCount, this->Format,
        first, this->PixelStride, this->FileLowerLeft ? this->RowStride : -this->RowStride,
        state.Rows, [this] { return this->CheckAbort(); });
    }
    else
    {
      const OIIO::stride_t pagePixel = es * this->ChCount;
      state.Page.resize(static_cast<std::size_t>(pagePixel) * layout.Width * layout.Height);
      ok = ReadPage(input, local, spec, uncompressed, this->ChBegin, this->ChCount, this->Format,
        state.Page.data(), pagePixel, pagePixel * layout.Width, state.Rows,
        [this] { return this->CheckAbort(); });
      for (int j = 0; ok && j < ny; ++j)
      {
        const int y = ext[2] + j;
        const int row = this->FileLowerLeft ? y : layout.Height - 1 - y;
        const char* src = state.Page.data() +
          (static_cast<OIIO::stride_t>(row) * layout.Width + ext[0]) * pagePixel;
        char* dst = slice + j * this->RowStride;
        for (int i = 0; i < nx; ++i)
        {
          std::memcpy(
            dst + i * this->PixelStride, src + i * pagePixel, static_cast<size_t>(pagePixel));
        }
      }
    }
    if (!ok)
    {
      return name + ": page " + std::to_string(local) + ": cannot decode the pixels (" +
        input.geterror() + ")";
    }
    this->CheckAbort();
    return std::string();
  }
};

// Replaces a string that vtkImageReader2 owns (and frees with delete[]); true if it changed.
bool ReplaceString(char*& target, const char* value)
{
  if ((!target && !value) || (target && value && std::strcmp(target, value) == 0))
  {
    return false;
  }
  delete[] target;
  target = nullptr;
  if (value)
  {
    target = new char[std::strlen(value) + 1];
    std::strcpy(target, value);
  }
  return true;
}

// The frame of the time steps `steps` (increasing) for a requested time: the last one that
// starts at or before it (to a millionth of a step), the first one before them all.
int FrameAt(const std::vector<double>& steps, double time)
{
  const double step = steps.size() > 1 ? steps[1] - steps[0] : 1.0;
  int frame = 0;
  for (std::size_t k = 1; k < steps.size(); ++k)
  {
    if (steps[k] <= time + 1e-6 * step)
    {
      frame = static_cast<int>(k);
    }
  }
  return frame;
}

// Registers the reader with vtkImageReader2Factory when the library is loaded, so that VTK
// applications that ask the factory (by extension: .lsm) get it.
struct FactoryRegistration
{
  FactoryRegistration()
  {
    vtkNew<vtkConfocalStackReader> prototype;
    vtkImageReader2Factory::RegisterReader(prototype);
  }
} const Registration;

} // namespace

struct vtkConfocalStackReader::Internals
{
  bool Valid = false;
  std::vector<std::string> Files;
  std::vector<std::vector<confocal::io::TiffPatch>> Patches; // per file, sorted by offset
  confocal::io::StackLayout Layout;
  int ScalarType = VTK_VOID;
  double FileSpacing[3] = { 1.0, 1.0, 1.0 };
  std::string SpacingUnit;
  std::vector<double> TimeSteps; ///< seconds (or frame numbers), one per time point
};

vtkConfocalStackReader::vtkConfocalStackReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
  ReplaceString(this->FilePattern, nullptr); // vtkImageReader2's "%s.%d"
  this->FileNames = vtkStringArray::New();
  this->ChannelNames = vtkStringArray::New();
  this->ChannelValueRanges = vtkStringArray::New();
  this->DataScalarType = VTK_VOID;
  this->FileDimensionality = 3;
}

void vtkConfocalStackReader::SetFileName(const char* name)
{
  if (ReplaceString(this->FileName, name))
  {
    this->Modified();
  }
}

void vtkConfocalStackReader::SetFilePattern(const char* pattern)
{
  if (ReplaceString(this->FilePattern, pattern))
  {
    this->Modified();
  }
}

vtkConfocalStackReader::~vtkConfocalStackReader()
{
  // (vtkImageReader2 frees FileName, FileNames and FilePattern)
  this->ChannelNames->Delete();
  this->ChannelValueRanges->Delete();
}

void vtkConfocalStackReader::SetFileNames(vtkStringArray* names)
{
  if (names && names == this->FileNames)
  {
    return;
  }
  if (!this->FileNames) // (vtkImageReader2::SetFilePrefix deletes it)
  {
    this->FileNames = vtkStringArray::New();
  }
  this->FileNames->Initialize();
  if (names)
  {
    this->FileNames->DeepCopy(names);
  }
  this->Modified();
}

void vtkConfocalStackReader::AddFileName(const char* name)
{
  if (name)
  {
    if (!this->FileNames)
    {
      this->FileNames = vtkStringArray::New();
    }
    this->FileNames->InsertNextValue(name);
    this->Modified();
  }
}

void vtkConfocalStackReader::RemoveAllFileNames()
{
  if (this->FileNames && this->FileNames->GetNumberOfValues() > 0)
  {
    this->FileNames->Initialize();
    this->Modified();
  }
}

vtkMTimeType vtkConfocalStackReader::GetMTime()
{
  const vtkMTimeType mtime = this->Superclass::GetMTime();
  return this->FileNames ? std::max(mtime, this->FileNames->GetMTime()) : mtime;
}

int vtkConfocalStackReader::CanReadFile(const char* name)
{
  if (!name || !confocal::io::HasTiffSignature(name))
  {
    return 0;
  }
  std::vector<confocal::io::TiffStructure> structure(1);
  confocal::io::StackLayout layout;
  const bool whole = confocal::io::ReadTiffStructure(name, structure[0]).empty() &&
    confocal::io::BuildStackLayout(structure, { name }, layout).empty();
  return whole ? 3 : 0;
}

int vtkConfocalStackReader::GetNumberOfChannels() const
{
  return this->Internal->Valid ? this->Internal->Layout.NumberOfChannels() : 0;
}

const char* vtkConfocalStackReader::GetChannelName(int channel) const
{
  const auto& names = this->Internal->Layout.ChannelNames;
  if (!this->Internal->Valid || channel < 0 || channel >= static_cast<int>(names.size()))
  {
    return nullptr;
  }
  return names[static_cast<std::size_t>(channel)].c_str();
}

bool vtkConfocalStackReader::GetChannelColor(int channel, double rgb[3]) const
{
  const confocal::io::StackLayout& layout = this->Internal->Layout;
  if (!this->Internal->Valid || channel < 0 || channel >= layout.NumberOfChannels() ||
    !layout.HasChannelColor(channel))
  {
    return false;
  }
  std::copy_n(layout.ChannelColors[static_cast<std::size_t>(channel)].data(), 3, rgb);
  return true;
}

double vtkConfocalStackReader::GetTimeInterval() const
{
  return this->Internal->Valid ? this->Internal->Layout.TimeInterval : 0.0;
}

int vtkConfocalStackReader::GetNumberOfSlices() const
{
  return this->Internal->Valid ? this->Internal->Layout.Slices : 0;
}

int vtkConfocalStackReader::GetNumberOfTimePoints() const
{
  return this->Internal->Valid ? this->Internal->Layout.TimePoints : 0;
}

const char* vtkConfocalStackReader::GetSpacingUnit() const
{
  return this->Internal->Valid ? this->Internal->SpacingUnit.c_str() : "";
}

const char* vtkConfocalStackReader::GetSpacingSource() const
{
  if (!this->Internal->Valid)
  {
    return "";
  }
  return this->OverrideSpacing ? "DataSpacing" : this->Internal->Layout.SpacingSource.c_str();
}

const char* vtkConfocalStackReader::GetStackKind() const
{
  return this->Internal->Valid ? this->Internal->Layout.Kind.c_str() : "";
}

int vtkConfocalStackReader::GetSignificantBits() const
{
  return this->Internal->Valid ? this->Internal->Layout.SignificantBits : 0;
}

void vtkConfocalStackReader::GetFileSpacing(double spacing[3]) const
{
  for (int i = 0; i < 3; ++i)
  {
    spacing[i] = this->Internal->Valid ? this->Internal->FileSpacing[i] : 1.0;
  }
}

int vtkConfocalStackReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  in = Internals();
  this->ChannelNames->Initialize();
  this->ChannelValueRanges->Initialize();
  this->ChannelRange[0] = this->ChannelRange[1] = -1;
  this->TimePointRange[0] = 0;
  this->TimePointRange[1] = -1;
  this->DataScalarType = VTK_VOID;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  // Whatever an earlier update left in the output must not pass for this file's data.
  if (vtkImageData* output = vtkImageData::GetData(outInfo))
  {
    output->Initialize();
  }
  auto fail = [&](const std::string& message)
  {
    vtkErrorMacro(<< OneLine(message));
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    in = Internals();
    return 0;
  };

  // 1. The files, by the priority documented in the header.
  std::vector<std::string> files;
  if (this->FileNames && this->FileNames->GetNumberOfValues() > 0)
  {
    for (vtkIdType i = 0; i < this->FileNames->GetNumberOfValues(); ++i)
    {
      files.push_back(this->FileNames->GetValue(i));
    }
    confocal::io::NaturalSort(files);
    if (const std::size_t gap = confocal::io::FindSeriesGap(files); gap > 0)
    {
      return fail(files[gap] +
        ": the file series has a gap before this file (the previous one is " + files[gap - 1] +
        ")");
    }
  }
  else if (this->FileName && *this->FileName)
  {
    files.push_back(this->FileName);
  }
  else if (this->FilePattern && *this->FilePattern)
  {
    const std::string problem = confocal::io::ExpandFilePattern(
      this->FilePattern, this->FileRange[0], this->FileRange[1], files);
    if (!problem.empty())
    {
      return fail(std::string(this->FilePattern) + ": " + problem);
    }
    for (std::size_t i = 0; i < files.size(); ++i)
    {
      if (!FileExists(files[i]))
      {
        return fail(files[i] + ": missing from the series " + this->FilePattern + " [" +
          std::to_string(this->FileRange[0]) + ", " + std::to_string(this->FileRange[1]) +
          "] (no such file)");
      }
    }
  }
  else
  {
    return fail("no file to read: set FileName, FileNames or FilePattern");
  }

  // 2. Their TIFF directories (no pixel data is read).
  std::vector<confocal::io::TiffStructure> structures(files.size());
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    const std::string problem = confocal::io::ReadTiffStructure(files[i], structures[i]);
    if (!problem.empty())
    {
      return fail(files[i] + ": " + problem);
    }
  }

  // 3. Channels, slices, time points, type, calibration.
  confocal::io::StackLayout layout;
  if (const std::string problem = confocal::io::BuildStackLayout(structures, files, layout);
      !problem.empty())
  {
    return fail(problem);
  }
  for (const std::string& warning : layout.Warnings)
  {
    vtkWarningMacro(<< files[0] << ": " << warning);
  }
  const int channels = layout.NumberOfChannels();
  if (this->Channel >= channels)
  {
    return fail(files[0] + ": Channel " + std::to_string(this->Channel) +
      " is out of range (the stack has " + std::to_string(channels) +
      (channels == 1 ? " channel)" : " channels)"));
  }
  if (this->TimePoint >= layout.TimePoints)
  {
    return fail(files[0] + ": TimePoint " + std::to_string(this->TimePoint) +
      " is out of range (the stack has " + std::to_string(layout.TimePoints) +
      (layout.TimePoints == 1 ? " time point)" : " time points)"));
  }

  // The whole stack's size must be a number: 2^31 x 2^31 pages of a million slices overflow
  // 64 bits (its voxels are counted in vtkIdType downstream).
  const int scalarType = VTKType(layout.Type);
  std::uint64_t stackBytes = 0;
  if (!confocal::io::CheckedProduct(
        { static_cast<std::uint64_t>(layout.Width), static_cast<std::uint64_t>(layout.Height),
          static_cast<std::uint64_t>(layout.Slices), static_cast<std::uint64_t>(channels),
          static_cast<std::uint64_t>(vtkDataArray::GetDataTypeSize(scalarType)) },
        stackBytes) ||
    stackBytes > (1ULL << 62))
  {
    return fail(files[0] + ": the stack declares " + std::to_string(layout.Width) + " x " +
      std::to_string(layout.Height) + " x " + std::to_string(layout.Slices) + " voxels of " +
      std::to_string(channels) + " channel(s): more than 2^62 bytes, which no computer holds");
  }

  in.Files = files;
  for (confocal::io::TiffStructure& structure : structures)
  {
    std::sort(structure.Patches.begin(), structure.Patches.end(),
      [](const auto& a, const auto& b) { return a.Offset < b.Offset; });
    in.Patches.push_back(std::move(structure.Patches));
  }
  in.Layout = layout;
  in.ScalarType = scalarType;
  std::copy(layout.Spacing, layout.Spacing + 3, in.FileSpacing);
  in.SpacingUnit = this->OverrideSpacing ? "um" : layout.SpacingUnit;
  in.Valid = true;
  for (const std::string& name : layout.ChannelNames)
  {
    this->ChannelNames->InsertNextValue(name);
  }
  this->ChannelRange[1] = channels - 1;
  this->TimePointRange[1] = layout.TimePoints - 1;
  const int components = this->Channel >= 0 ? 1 : channels;
  this->DataScalarType = scalarType;
  this->NumberOfScalarComponents = components;

  const int extent[6] = { 0, layout.Width - 1, 0, layout.Height - 1, 0, layout.Slices - 1 };
  std::copy(extent, extent + 6, this->DataExtent);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(
    vtkDataObject::SPACING(), this->OverrideSpacing ? this->DataSpacing : in.FileSpacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->DataOrigin, 3);
  // Any sub-extent, and pieces: z slabs that read only their pages (vtkConfocalPieces).
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, in.ScalarType, components);

  // The time points: in seconds when the file gives the interval, else numbered.
  for (int t = 0; t < layout.TimePoints; ++t)
  {
    in.TimeSteps.push_back(layout.TimeInterval > 0.0 ? t * layout.TimeInterval : t);
  }
  if (layout.TimePoints > 1)
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), in.TimeSteps.data(),
      static_cast<int>(in.TimeSteps.size()));
    const double range[2] = { in.TimeSteps.front(), in.TimeSteps.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkConfocalStackReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  const Internals& in = *this->Internal;
  if (!in.Valid)
  {
    return 0; // RequestInformation reported the problem
  }
  const confocal::io::StackLayout& layout = in.Layout;

  // The requested extent (a piece's slab and its ghost slices), clipped to the stack.
  const vtkConfocalPieces::Extents piece = vtkConfocalPieces::Requested(outInfo);
  int ext[6];
  std::copy(piece.WithGhosts, piece.WithGhosts + 6, ext);
  this->PagesRead = 0;
  const int whole[6] = { 0, layout.Width - 1, 0, layout.Height - 1, 0, layout.Slices - 1 };
  for (int i = 0; i < 3; ++i)
  {
    ext[2 * i] = std::max(ext[2 * i], whole[2 * i]);
    ext[2 * i + 1] = std::min(ext[2 * i + 1], whole[2 * i + 1]);
  }
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return 1; // nothing requested: an empty image
  }
  const int nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1, nz = ext[5] - ext[4] + 1;

  // The time point: the one a time request names (ParaView's time controls), else TimePoint.
  int frame = this->TimePoint;
  if (layout.TimePoints > 1 && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    frame =
      FrameAt(in.TimeSteps, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }

  const int S = layout.SamplesPerPage;
  const int components = this->Channel >= 0 ? 1 : layout.NumberOfChannels();
  // Page channels to read, and the samples of each page that are wanted.
  const int pcFirst = this->Channel >= 0 ? this->Channel / S : 0;
  const int pcLast = this->Channel >= 0 ? this->Channel / S : layout.PageChannels - 1;
  const int chBegin = this->Channel >= 0 ? this->Channel % S : 0;
  const int chCount = this->Channel >= 0 ? 1 : S;

  auto fail = [&](const std::string& message)
  {
    vtkErrorMacro(<< OneLine(message));
    output->Initialize();
    return 0;
  };
  const OIIO::TypeDesc format = OIIOType(in.ScalarType);
  const auto es = static_cast<OIIO::stride_t>(format.size());

  // The memory it takes, asked before allocating: the voxels, and for a sub-rectangle one
  // decoded page per thread. (RequestInformation made sure these products fit in 64 bits.)
  const std::uint64_t voxels = static_cast<std::uint64_t>(nx) * ny * nz;
  std::uint64_t bytes = voxels * components * static_cast<std::uint64_t>(es);
  if (nx != layout.Width || ny != layout.Height)
  {
    std::uint64_t pages = 0;
    if (!confocal::io::CheckedProduct(
          { static_cast<std::uint64_t>(layout.Width), static_cast<std::uint64_t>(layout.Height),
            static_cast<std::uint64_t>(chCount), static_cast<std::uint64_t>(es),
            static_cast<std::uint64_t>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())) },
          pages) ||
      __builtin_add_overflow(bytes, pages, &bytes))
    {
      bytes = std::numeric_limits<std::uint64_t>::max();
    }
  }
  if (const std::string problem = confocal::io::CheckMemory(bytes, "reading the stack");
      !problem.empty())
  {
    return fail(in.Files[0] + ": " + problem);
  }
  vtkSmartPointer<vtkDataArray> scalars;
  scalars.TakeReference(vtkDataArray::CreateDataArray(in.ScalarType));
  scalars->SetName(vtkConfocalStackMetadata::IntensityArrayName);
  scalars->SetNumberOfComponents(components);
  if (!scalars->SetNumberOfValues(static_cast<vtkIdType>(voxels * components)))
  {
    return fail(
      in.Files[0] + ": cannot allocate " + confocal::io::FormatBytes(bytes) + " for the voxels");
  }
  char* base = static_cast<char*>(scalars->GetVoidPointer(0));
  const OIIO::stride_t pixelStride = es * components;
  const OIIO::stride_t rowStride = pixelStride * nx;
  const OIIO::stride_t sliceStride = rowStride * ny;

  PageReader reader;
  reader.Algorithm = this;
  reader.Layout = &layout;
  reader.Files = &in.Files;
  reader.Patches = &in.Patches;
  reader.Format = format;
  reader.ChBegin = chBegin;
  reader.ChCount = chCount;
  reader.FileLowerLeft = this->FileLowerLeft;
  std::copy(ext, ext + 6, reader.Extent);
  reader.Base = base;
  reader.PixelStride = pixelStride;
  reader.RowStride = rowStride;
  reader.SliceStride = sliceStride;
  reader.ComponentOfPageChannel = [&](int pc) { return this->Channel >= 0 ? 0 : pc * S; };

  // Pages are decoded in parallel (one OpenImageIO reader per thread and file), a batch of
  // slices at a time so that progress and abort are handled between batches.
  const int batch = std::max(1, nz / 10);
  for (int z0 = ext[4]; z0 <= ext[5]; z0 += batch)
  {
    const int z1 = std::min(ext[5], z0 + batch - 1);
    reader.Jobs.clear();
    for (int z = z0; z <= z1; ++z)
    {
      for (int pc = pcFirst; pc <= pcLast; ++pc)
      {
        reader.Jobs.push_back({ z, pc, layout.Page(pc, z, frame) });
      }
    }
    reader.Errors.assign(reader.Jobs.size(), std::string());
    vtkSMPTools::For(0, static_cast<vtkIdType>(reader.Jobs.size()), 1, reader);
    this->PagesRead += static_cast<vtkIdType>(reader.Jobs.size());
    for (const std::string& error : reader.Errors)
    {
      if (!error.empty())
      {
        return fail(error);
      }
    }
    if (reader.CheckAbort())
    {
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(static_cast<double>(z1 - ext[4] + 1) / nz);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 0;
    }
  }

  if (layout.Type == confocal::io::SampleType::UInt16Packed)
  {
    // OpenImageIO widens n-bit samples to 16 bits by bit replication; shift them back.
    const int shift = 16 - layout.BitsPerSample;
    auto* v = static_cast<unsigned short*>(scalars->GetVoidPointer(0));
    const vtkIdType n = scalars->GetNumberOfValues();
    for (vtkIdType i = 0; i < n; ++i)
    {
      v[i] = static_cast<unsigned short>(v[i] >> shift);
    }
  }

  if (layout.MinIsWhite && layout.Type == confocal::io::SampleType::UInt8)
  {
    // OpenImageIO inverts 8-bit min-is-white samples (and only those); keep them as stored.
    auto* v = static_cast<unsigned char*>(scalars->GetVoidPointer(0));
    const vtkIdType n = scalars->GetNumberOfValues();
    for (vtkIdType i = 0; i < n; ++i)
    {
      v[i] = static_cast<unsigned char>(255 - v[i]);
    }
  }

  output->SetExtent(ext);
  output->GetPointData()->SetScalars(scalars);
  vtkConfocalPieces::MarkGhosts(output, piece);
  vtkConfocalStackMetadata metadata;
  if (this->Channel >= 0)
  {
    const auto c = static_cast<std::size_t>(this->Channel);
    metadata.ChannelNames.push_back(layout.ChannelNames[c]);
    metadata.ChannelColors.push_back(layout.ChannelColors[c]);
  }
  else
  {
    metadata.ChannelNames = layout.ChannelNames;
    metadata.ChannelColors = layout.ChannelColors;
  }
  metadata.SpacingUnit = in.SpacingUnit;
  metadata.SignificantBits = layout.SignificantBits;
  metadata.WriteTo(output, scalars);
  output->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), in.TimeSteps[static_cast<std::size_t>(frame)]);

  // What the channels read hold, for ParaView's information: an all-NaN float channel has no
  // range (VTK's would be a placeholder from FLT_MAX down to -FLT_MAX).
  this->ChannelValueRanges->Initialize();
  std::vector<double> ranges(2 * static_cast<std::size_t>(scalars->GetNumberOfComponents()));
  vtkConfocalChannelRanges::Compute(scalars, ranges.data());
  for (int c = 0; c < components; ++c)
  {
    const double* range = ranges.data() + 2 * c;
    char text[64];
    std::snprintf(text, sizeof text, "%.9g .. %.9g", range[0], range[1]);
    this->ChannelValueRanges->InsertNextValue(range[0] <= range[1] ? text : "no finite values");
  }
  return 1;
}

void vtkConfocalStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  // (vtkImageReader2 prints FileName, FilePattern, DataSpacing, DataOrigin, FileLowerLeft, ...)
  this->Superclass::PrintSelf(os, indent);
  const vtkIdType names = this->FileNames ? this->FileNames->GetNumberOfValues() : 0;
  os << indent << "FileNames (" << names << "):\n";
  for (vtkIdType i = 0; i < names; ++i)
  {
    os << indent.GetNextIndent() << this->FileNames->GetValue(i) << "\n";
  }
  os << indent << "FileRange: " << this->FileRange[0] << " " << this->FileRange[1] << "\n";
  os << indent << "Channel: " << this->Channel << "\n";
  os << indent << "TimePoint: " << this->TimePoint << "\n";
  os << indent << "OverrideSpacing: " << (this->OverrideSpacing ? "On" : "Off") << "\n";
  os << indent << "ChannelRange: " << this->ChannelRange[0] << " " << this->ChannelRange[1] << "\n";
  os << indent << "TimePointRange: " << this->TimePointRange[0] << " " << this->TimePointRange[1]
     << "\n";
  os << indent << "PagesRead: " << this->PagesRead << "\n";
  os << indent << "ChannelValueRanges:";
  for (vtkIdType c = 0; c < this->ChannelValueRanges->GetNumberOfValues(); ++c)
  {
    os << (c ? ", " : " ") << this->ChannelValueRanges->GetValue(c);
  }
  os << "\n";
  const Internals& in = *this->Internal;
  if (in.Valid)
  {
    const confocal::io::StackLayout& l = in.Layout;
    os << indent << "StackKind: " << l.Kind << "\n";
    os << indent << "Dimensions: " << l.Width << " x " << l.Height << " x " << l.Slices << "\n";
    os << indent << "NumberOfChannels: " << l.NumberOfChannels() << "\n";
    for (int c = 0; c < l.NumberOfChannels(); ++c)
    {
      const auto& rgb = l.ChannelColors[static_cast<std::size_t>(c)];
      os << indent.GetNextIndent() << l.ChannelNames[static_cast<std::size_t>(c)];
      if (l.HasChannelColor(c))
      {
        os << " (colour " << rgb[0] << " " << rgb[1] << " " << rgb[2] << ")";
      }
      os << "\n";
    }
    os << indent << "NumberOfTimePoints: " << l.TimePoints << "\n";
    os << indent << "TimeInterval: " << l.TimeInterval << " s\n";
    os << indent << "ScalarType: " << confocal::io::SampleTypeName(l.Type)
       << (l.Palette ? " (palette indices)" : "") << "\n";
    os << indent << "SignificantBits: " << l.SignificantBits << "\n";
    os << indent << "FileSpacing: " << in.FileSpacing[0] << " " << in.FileSpacing[1] << " "
       << in.FileSpacing[2] << " (" << l.SpacingUnit << ", from " << l.SpacingSource << ")\n";
  }
  else
  {
    os << indent << "Stack: (no valid information)\n";
  }
}

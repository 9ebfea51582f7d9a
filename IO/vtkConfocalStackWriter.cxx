#include "vtkConfocalStackWriter.h"

#include "confocalImageJ.h"
#include "confocalTiffStructure.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkConfocalStackWriter);

namespace
{

const char* TypeWords(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return "uint8";
    case VTK_UNSIGNED_SHORT:
      return "uint16";
    case VTK_FLOAT:
      return "float32";
    default:
      return nullptr;
  }
}

} // namespace

vtkConfocalStackWriter::vtkConfocalStackWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
  // The array to write: the active point scalars unless SetInputArrayToProcess chooses.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkConfocalStackWriter::~vtkConfocalStackWriter()
{
  this->SetFileName(nullptr);
}

int vtkConfocalStackWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkConfocalStackWriter::Write()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro(<< (this->FileName ? this->FileName : "(no file name)") << ": no input to write");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 0;
  }
  this->Modified(); // write even if nothing changed since the last Write()
  this->Update();
  return this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

int vtkConfocalStackWriter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole stack, always.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

int vtkConfocalStackWriter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string name = this->FileName ? this->FileName : "";
  auto fail = [&](const std::string& problem, unsigned long code)
  {
    vtkErrorMacro(<< (name.empty() ? std::string("(no file name)") : name) << ": " << problem);
    this->SetErrorCode(code);
    return 0;
  };
  if (name.empty())
  {
    return fail("no file name to write to (SetFileName)", vtkErrorCode::NoFileNameError);
  }
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkDataArray* scalars = input ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (!scalars || input->GetNumberOfPoints() < 1)
  {
    return fail("the input has no point array to write (the active point scalars, or the array "
                "chosen with SetInputArrayToProcess)",
      vtkErrorCode::UnknownError);
  }
  const int type = scalars->GetDataType();
  if (!TypeWords(type))
  {
    return fail(std::string("the input is ") + scalars->GetDataTypeAsString() +
        ", which an ImageJ hyperstack cannot hold (uint8, uint16 or float32 only)",
      vtkErrorCode::FileFormatError);
  }
  int dims[3];
  input->GetDimensions(dims);
  const int C = scalars->GetNumberOfComponents();
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  if (static_cast<long long>(C) * nz > 2147483647LL)
  {
    return fail("too many pages", vtkErrorCode::FileFormatError);
  }
  const vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(input, C);
  const bool calibrated = metadata.SpacingUnit == "um";
  double spacing[3];
  input->GetSpacing(spacing);
  for (int i = 0; i < 3; ++i)
  {
    spacing[i] = std::fabs(spacing[i]);
    if (calibrated && !(spacing[i] > 0.0 && std::isfinite(spacing[i])))
    {
      return fail("the spacing must be positive and finite", vtkErrorCode::FileFormatError);
    }
  }

  confocal::io::ImageJHyperstack stack;
  stack.Channels = C;
  stack.Slices = nz;
  if (calibrated)
  {
    stack.Unit = "micron";
    stack.Spacing = spacing[2];
  }
  const int bits = metadata.SignificantBits;
  if (type == VTK_UNSIGNED_SHORT && bits > 8 && bits < 16)
  {
    stack.HasRange = true;
    stack.Min = 0.0;
    stack.Max = static_cast<double>((1 << bits) - 1);
  }

  const OIIO::TypeDesc format = type == VTK_UNSIGNED_CHAR ? OIIO::TypeDesc::UINT8
    : type == VTK_UNSIGNED_SHORT                          ? OIIO::TypeDesc::UINT16
                                                          : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec page(nx, ny, 1, format);
  page.attribute("compression", "none");
  page.attribute("ResolutionUnit", "none");
  page.attribute("Software", "ConfocalDVR vtkConfocalStackWriter");
  {
    // One time for the whole stack (OpenImageIO would stamp each page when it opens it).
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    char stamp[20] = "";
    if (localtime_r(&now, &local) &&
      std::strftime(stamp, sizeof(stamp), "%Y:%m:%d %H:%M:%S", &local))
    {
      page.attribute("DateTime", stamp);
    }
  }
  // OpenImageIO stores no resolution below 1 and forces YResolution = XResolution * aspect:
  // write placeholders, then the exact values (RewriteTiffResolution below).
  page.attribute("XResolution", 1.0f);
  page.attribute("YResolution", 1.0f);
  const int pages = C * nz;
  std::vector<OIIO::ImageSpec> specs(static_cast<std::size_t>(pages), page);
  specs[0].attribute("ImageDescription", confocal::io::FormatImageJDescription(stack));

  // Into a temporary file beside the target, renamed when complete.
  const std::string temporary =
    name + ".part" + std::to_string(static_cast<long>(::getpid())) + ".tmp";
  auto discard = [&](const std::string& problem, unsigned long code)
  {
    std::remove(temporary.c_str());
    return fail(problem, code);
  };
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("tiff");
  if (!out)
  {
    return fail(
      "OpenImageIO has no TIFF writer (" + OIIO::geterror() + ")", vtkErrorCode::UnknownError);
  }
  if (!out->open(temporary, pages, specs.data()))
  {
    std::string why = out->geterror();
    out.reset();
    return discard("cannot open for writing (" + why + ")", vtkErrorCode::CannotOpenFileError);
  }

  const char* base = static_cast<const char*>(scalars->GetVoidPointer(0));
  const auto es = static_cast<OIIO::stride_t>(format.size());
  const OIIO::stride_t pixelStride = es * C;
  const OIIO::stride_t rowStride = pixelStride * nx;
  const OIIO::stride_t sliceStride = rowStride * ny;
  for (int z = 0; z < nz; ++z)
  {
    for (int c = 0; c < C; ++c) // XYCZT: the channels of a slice follow each other
    {
      const int index = c + C * z;
      if (this->GetAbortExecute()) // (set by another thread: a GUI, a signal watcher)
      {
        out.reset();
        return discard("aborted: nothing was written", vtkErrorCode::UserError);
      }
      if (index > 0 &&
        !out->open(
          temporary, specs[static_cast<std::size_t>(index)], OIIO::ImageOutput::AppendSubimage))
      {
        std::string why = out->geterror();
        out.reset();
        return discard("cannot add page " + std::to_string(index) + " (" + why + ")",
          vtkErrorCode::OutOfDiskSpaceError);
      }
      const char* slice = base + z * sliceStride + c * es;
      // The file's top row first: VTK's row ny - 1, unless FileLowerLeft.
      const char* first = this->FileLowerLeft ? slice : slice + (ny - 1) * rowStride;
      if (!out->write_image(
            format, first, pixelStride, this->FileLowerLeft ? rowStride : -rowStride))
      {
        std::string why = out->geterror();
        out.reset();
        return discard("cannot write page " + std::to_string(index) + " (" + why + ")",
          vtkErrorCode::OutOfDiskSpaceError);
      }
    }
    this->UpdateProgress(static_cast<double>(z + 1) / nz);
  }
  if (!out->close())
  {
    std::string why = out->geterror();
    out.reset();
    return discard("cannot finish the file (" + why + ")", vtkErrorCode::OutOfDiskSpaceError);
  }
  out.reset();

  const double xres = calibrated ? 1.0 / spacing[0] : 1.0;
  const double yres = calibrated ? 1.0 / spacing[1] : 1.0;
  if (const std::string problem = confocal::io::RewriteTiffResolution(temporary, xres, yres, 1);
      !problem.empty())
  {
    return discard("cannot store the resolution (" + problem + ")", vtkErrorCode::UnknownError);
  }
  if (this->GetAbortExecute())
  {
    return discard("aborted: nothing was written", vtkErrorCode::UserError);
  }
  if (std::rename(temporary.c_str(), name.c_str()) != 0)
  {
    return discard(
      "cannot rename the finished file into place (" + std::string(std::strerror(errno)) + ")",
      vtkErrorCode::CannotOpenFileError);
  }
  return 1;
}

void vtkConfocalStackWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileLowerLeft: " << (this->FileLowerLeft ? "On" : "Off") << "\n";
}

#include "FuzzReaderCommon.h"

#include "vtkConfocalStackReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/mman.h>
#include <unistd.h>
#include <vector>

namespace confocalfuzz
{
namespace
{
bool Verbose = false;

[[noreturn]] void Broken(const std::string& what)
{
  std::fprintf(stderr, "confocal fuzz: broken promise: %s\n", what.c_str());
  std::abort();
}

// Collects the messages of ErrorEvents; warnings are observed too, so that VTK prints nothing.
// (vtkObject::GlobalWarningDisplayOff() would silence the events as well.)
struct Errors
{
  std::vector<std::string> Messages;
  vtkNew<vtkCallbackCommand> Command;
  vtkNew<vtkCallbackCommand> Ignore;
  Errors()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        static_cast<Errors*>(client)->Messages.push_back(
          call ? static_cast<const char*>(call) : "(null)");
      });
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Ignore);
  }
};

// The reader's own text of a vtkErrorMacro message ("ERROR: In f, line n\nclass (0x..): text").
std::string Text(const std::string& message)
{
  const std::size_t start = message.find("): ");
  std::string text = start == std::string::npos ? message : message.substr(start + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

// What the reader announced after RequestInformation.
struct Announced
{
  int Channels = 0;
  int Slices = 0;
};

// Reads `path` (the whole stack, or `box` of it with one channel) into `image`; returns the
// reader's first error text, "" on success.
std::string Read(const std::string& path, int channel, const int* box,
  vtkSmartPointer<vtkImageData>& image, Announced* announced = nullptr)
{
  vtkNew<vtkConfocalStackReader> reader;
  Errors errors;
  errors.Watch(reader);
  errors.Watch(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->SetChannel(channel);
  if (box)
  {
    reader->UpdateInformation();
    reader->UpdateExtent(box);
  }
  else
  {
    reader->Update();
  }
  image = reader->GetOutput();
  if (announced)
  {
    announced->Channels = reader->GetNumberOfChannels();
    announced->Slices = reader->GetNumberOfSlices();
  }
  return errors.Messages.empty() ? std::string() : Text(errors.Messages.front());
}
} // namespace

// The checks of ReadAndCheck, without the report.
Outcome Check(const std::string& path);

void Initialize()
{
  OIIO::attribute("threads", 1);
  ::setenv("CONFOCAL_MEMORY_LIMIT", "256M", 0);
  const char* verbose = std::getenv("CONFOCAL_FUZZ_VERBOSE");
  Verbose = verbose && *verbose && std::strcmp(verbose, "0") != 0;
}

const std::string& WriteInput(const std::uint8_t* data, std::size_t size)
{
  static int fd = -1;
  static std::string path;
  if (fd < 0)
  {
    fd = ::memfd_create("confocal-fuzz.tif", 0);
    if (fd < 0)
    {
      Broken("memfd_create failed");
    }
    path = "/proc/self/fd/" + std::to_string(fd);
  }
  if (::ftruncate(fd, 0) != 0 ||
    (size > 0 && ::pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)))
  {
    Broken("cannot write the input to the memory file");
  }
  return path;
}

Outcome ReadAndCheck(const std::string& path)
{
  const Outcome outcome = Check(path);
  if (Verbose)
  {
    if (outcome.Read)
    {
      std::printf("  read %d x %d x %d, %d channel(s)\n", outcome.Dimensions[0],
        outcome.Dimensions[1], outcome.Dimensions[2], outcome.Channels);
    }
    else
    {
      std::printf("  error: %s\n", outcome.Message.c_str());
    }
  }
  return outcome;
}

Outcome Check(const std::string& path)
{
  Outcome outcome;
  vtkSmartPointer<vtkImageData> full;
  Announced announced;
  outcome.Message = Read(path, -1, nullptr, full, &announced);
  const vtkIdType points = full ? full->GetNumberOfPoints() : 0;
  if (!outcome.Message.empty())
  {
    // A clean error: one line, naming the file, and nothing passed off as data.
    if (outcome.Message.find('\n') != std::string::npos)
    {
      Broken("a message of several lines: " + outcome.Message);
    }
    if (outcome.Message.compare(0, path.size() + 2, path + ": ") != 0)
    {
      Broken("a message that does not start with the file name: " + outcome.Message);
    }
    if (points != 0)
    {
      Broken("an error (" + outcome.Message + ") with " + std::to_string(points) +
        " voxels in the output");
    }
    return outcome;
  }
  // A valid image: dimensions, components and spacing as announced.
  vtkDataArray* scalars = full->GetPointData()->GetScalars();
  const int channels = announced.Channels;
  full->GetDimensions(outcome.Dimensions);
  outcome.Channels = channels;
  if (!scalars || points < 1 || channels < 1 || scalars->GetNumberOfTuples() != points ||
    scalars->GetNumberOfComponents() != channels || outcome.Dimensions[2] != announced.Slices)
  {
    Broken("a successful read whose output does not match its information");
  }
  const double* spacing = full->GetSpacing();
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::isfinite(spacing[i]) && spacing[i] > 0.0))
    {
      Broken("a spacing that is not a positive number: " + std::to_string(spacing[i]));
    }
  }
  // The last channel of an inner box read again must be the same voxels (the sub-rectangle and
  // single-channel paths of the reader).
  const int* d = outcome.Dimensions;
  const int box[6] = { d[0] / 3, d[0] - 1 - d[0] / 4, d[1] / 4, d[1] - 1 - d[1] / 3, d[2] / 2,
    d[2] - 1 };
  vtkSmartPointer<vtkImageData> part;
  const std::string error = Read(path, channels - 1, box, part);
  if (!error.empty())
  {
    Broken("the whole stack reads but a box of its last channel does not: " + error);
  }
  vtkDataArray* partScalars = part->GetPointData()->GetScalars();
  int partDims[3];
  part->GetDimensions(partDims);
  if (!partScalars || partScalars->GetNumberOfComponents() != 1 ||
    partDims[0] != box[1] - box[0] + 1 || partDims[1] != box[3] - box[2] + 1 ||
    partDims[2] != box[5] - box[4] + 1)
  {
    Broken("a box read with the wrong shape");
  }
  for (int k = box[4]; k <= box[5]; ++k)
  {
    for (int j = box[2]; j <= box[3]; ++j)
    {
      for (int i = box[0]; i <= box[1]; ++i)
      {
        const vtkIdType a = (static_cast<vtkIdType>(k) * d[1] + j) * d[0] + i;
        const vtkIdType b =
          (static_cast<vtkIdType>(k - box[4]) * partDims[1] + (j - box[2])) * partDims[0] +
          (i - box[0]);
        const double u = scalars->GetComponent(a, channels - 1);
        const double v = partScalars->GetComponent(b, 0);
        if (!(u == v || (std::isnan(u) && std::isnan(v))))
        {
          Broken("voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
            std::to_string(k) + ") differs between the whole read and a box");
        }
      }
    }
  }
  outcome.Read = true;
  return outcome;
}

} // namespace confocalfuzz

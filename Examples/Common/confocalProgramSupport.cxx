#include "confocalProgramSupport.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace confocal
{

namespace
{
// The state of Interruption: the signal (0 until one comes), a pipe the handler writes to (it
// wakes the watcher thread), the algorithms to abort.
std::atomic<int> SignalNumber{ 0 };
int WakeUp[2] = { -1, -1 };
struct WatchList
{
  std::mutex Mutex;
  std::vector<vtkSmartPointer<vtkAlgorithm>> Algorithms;
};
// Never destroyed: the watcher thread may still look at it while the program exits.
WatchList& Watched()
{
  static WatchList* list = new WatchList;
  return *list;
}

extern "C" void OnSignal(int signal)
{
  if (SignalNumber.load() != 0)
  {
    std::signal(signal, SIG_DFL); // a second Ctrl-C: stop now
    std::raise(signal);
    return;
  }
  SignalNumber.store(signal);
  const char byte = 1;
  if (WakeUp[1] >= 0 && ::write(WakeUp[1], &byte, 1) < 0)
  {
    // nothing to be done in a signal handler; the next Check() still sees the signal
  }
}

void AbortWatched()
{
  char byte;
  while (::read(WakeUp[0], &byte, 1) < 0 && errno == EINTR)
  {
  }
  while (true)
  {
    {
      std::lock_guard<std::mutex> lock(Watched().Mutex);
      for (vtkAlgorithm* algorithm : Watched().Algorithms)
      {
        if (!algorithm->GetAbortExecute())
        {
          algorithm->SetAbortExecute(1);
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
} // namespace

Interrupted::Interrupted(int signal)
  : std::runtime_error(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM"))
  , Signal(signal)
{
}

void Interruption::Install()
{
  if (WakeUp[0] >= 0 || ::pipe(WakeUp) != 0)
  {
    return;
  }
  std::thread(AbortWatched).detach();
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

bool Interruption::Requested()
{
  return SignalNumber.load() != 0;
}

void Interruption::Check()
{
  if (const int signal = SignalNumber.load())
  {
    throw Interrupted(signal);
  }
}

void Interruption::Watch(vtkAlgorithm* algorithm)
{
  std::lock_guard<std::mutex> lock(Watched().Mutex);
  Watched().Algorithms.emplace_back(algorithm);
}

void Interruption::Forget(vtkAlgorithm* algorithm)
{
  std::lock_guard<std::mutex> lock(Watched().Mutex);
  auto& list = Watched().Algorithms;
  list.erase(std::remove(list.begin(), list.end(), algorithm), list.end());
}

void Interruption::ForgetAll()
{
  std::lock_guard<std::mutex> lock(Watched().Mutex);
  Watched().Algorithms.clear();
}

void ErrorCollector::Watch(vtkAlgorithm* algorithm)
{
  // The executive adds its own "Algorithm ... returned failure for request" after the
  // algorithm's message: collect it too, so that it is not printed.
  algorithm->AddObserver(vtkCommand::ErrorEvent, this);
  algorithm->AddObserver(vtkCommand::WarningEvent, this);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
}

void ErrorCollector::Execute(vtkObject*, unsigned long event, void* callData)
{
  if ((event != vtkCommand::ErrorEvent && event != vtkCommand::WarningEvent) || !callData)
  {
    return;
  }
  std::string text = static_cast<const char*>(callData);
  // vtkErrorMacro: "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n", and
  // vtkWarningMacro alike with "Warning: In".
  const std::size_t start = text.find("): ");
  if ((text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0) &&
    start != std::string::npos)
  {
    text = text.substr(start + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  if (event == vtkCommand::WarningEvent)
  {
    std::cerr << this->WarningPrefix << text << "\n";
    return;
  }
  this->Messages.push_back(text);
}

void ErrorCollector::Check(const std::string& context) const
{
  Interruption::Check();
  if (!this->Messages.empty())
  {
    throw RunError(
      context.empty() ? this->Messages.front() : context + ": " + this->Messages.front());
  }
}

void ProgressBar::Watch(vtkAlgorithm* algorithm, const std::string& label)
{
  this->Labels.emplace_back(algorithm, label);
  algorithm->AddObserver(vtkCommand::ProgressEvent, this);
}

void ProgressBar::Execute(vtkObject* caller, unsigned long event, void* callData)
{
  if (event != vtkCommand::ProgressEvent)
  {
    return;
  }
  std::string label = "working";
  for (const auto& entry : this->Labels)
  {
    if (entry.first == caller)
    {
      label = entry.second;
    }
  }
  this->Show(label, callData ? *static_cast<double*>(callData) : 0.0);
}

void ProgressBar::Show(const std::string& label, double fraction)
{
  if (!this->Enabled || !isatty(STDERR_FILENO))
  {
    return;
  }
  const int percent = static_cast<int>(std::lround(100.0 * std::clamp(fraction, 0.0, 1.0)));
  if (percent == this->LastPercent)
  {
    return;
  }
  this->LastPercent = percent;
  const int width = 30;
  const int filled = percent * width / 100;
  std::cerr << "\r" << std::left << std::setw(12) << label << " [" << std::string(filled, '=')
            << (filled < width ? ">" : "") << std::string(std::max(0, width - filled - 1), ' ')
            << "] " << std::right << std::setw(3) << percent << "%" << std::flush;
  this->Drawn = true;
}

void ProgressBar::Finish()
{
  if (this->Drawn)
  {
    std::cerr << "\n";
    this->Drawn = false;
    this->LastPercent = -1;
  }
}

std::string Json::String(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (unsigned char c : text)
  {
    switch (c)
    {
      case '"':
        out << "\\\"";
        break;
      case '\\':
        out << "\\\\";
        break;
      case '\n':
        out << "\\n";
        break;
      case '\t':
        out << "\\t";
        break;
      default:
        if (c < 0x20)
        {
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
              << std::dec;
        }
        else
        {
          out << c;
        }
    }
  }
  out << '"';
  return out.str();
}

std::string Json::Number(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

std::string Json::Array(const std::vector<std::string>& items)
{
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    text += (i ? ", " : "") + items[i];
  }
  return text + "]";
}

std::string Json::Object(
  const std::vector<std::pair<std::string, std::string>>& members, int indent)
{
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  std::string text = "{\n";
  for (std::size_t i = 0; i < members.size(); ++i)
  {
    text += pad + String(members[i].first) + ": " + members[i].second +
      (i + 1 < members.size() ? ",\n" : "\n");
  }
  return text + std::string(static_cast<std::size_t>(indent), ' ') + "}";
}

namespace
{
// Writes `pixels` (top row first, `channels` interleaved values of `format`) to `fileName`
// through a temporary file in the same directory, renamed when complete.
void WriteAtomically(const std::string& fileName, int width, int height, int channels,
  OIIO::TypeDesc format, const void* pixels)
{
  const std::string extension = LowerCaseExtension(fileName);
  const std::string temporary = fileName + ".partial." + std::to_string(getpid()) + "." + extension;
  auto out = OIIO::ImageOutput::create(temporary);
  if (!out)
  {
    throw RunError(fileName + ": cannot write this kind of file (use .png or .tif)");
  }
  OIIO::ImageSpec spec(width, height, channels, format);
  if (extension == "tif" || extension == "tiff")
  {
    // OIIO's default deflate with a (floating-point) predictor is misread by ImageJ 1.53t and
    // needs the imagecodecs package in tifffile: write plain strips every reader knows.
    spec.attribute("compression", "none");
  }
  if (!out->open(temporary, spec) || !out->write_image(format, pixels) || !out->close())
  {
    const std::string reason = out->geterror();
    std::remove(temporary.c_str());
    throw RunError(fileName + ": cannot write: " + reason);
  }
  if (Interruption::Requested()) // stopped while writing: the file must not appear
  {
    std::remove(temporary.c_str());
    Interruption::Check();
  }
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw RunError(fileName + ": cannot write (rename failed)");
  }
}

// The picture's width and height: the image's first two axes, or (x, z) / (y, z) for an image
// collapsed along y / x (the projections along those axes).
void PlaneSize(vtkImageData* image, int& width, int& height)
{
  int dims[3];
  image->GetDimensions(dims);
  const int u = dims[2] == 1 ? 0 : (dims[1] == 1 ? 0 : 1);
  const int v = dims[2] == 1 ? 1 : 2;
  width = dims[u];
  height = dims[v];
}
} // namespace

namespace
{
// The picture's pixels, top row first, quantised to `bits` (8 or 16) per channel.
template <typename T>
std::vector<T> QuantisedPixels(
  vtkImageData* rgb, const std::string& fileName, int& width, int& height)
{
  vtkDataArray* scalars = rgb->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 3)
  {
    throw RunError(fileName + ": internal error: the picture is not RGB");
  }
  PlaneSize(rgb, width, height);
  const double scale = static_cast<double>(std::numeric_limits<T>::max());
  std::vector<T> pixels(static_cast<std::size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row)
  {
    const vtkIdType sourceRow = height - 1 - row; // VTK's rows go up, files' rows go down
    for (int x = 0; x < width; ++x)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double v = std::clamp(scalars->GetComponent(sourceRow * width + x, k), 0.0, 1.0);
        pixels[(static_cast<std::size_t>(row) * width + x) * 3 + k] =
          static_cast<T>(std::lround(v * scale));
      }
    }
  }
  return pixels;
}
} // namespace

void WritePicture(vtkImageData* rgb, const std::string& fileName)
{
  const std::string extension = LowerCaseExtension(fileName);
  int width, height;
  if (extension == "tif" || extension == "tiff")
  {
    const auto pixels = QuantisedPixels<unsigned short>(rgb, fileName, width, height);
    WriteAtomically(fileName, width, height, 3, OIIO::TypeDesc::UINT16, pixels.data());
  }
  else
  {
    const auto pixels = QuantisedPixels<unsigned char>(rgb, fileName, width, height);
    WriteAtomically(fileName, width, height, 3, OIIO::TypeDesc::UINT8, pixels.data());
  }
}

void WriteAnimatedGif(const std::vector<vtkSmartPointer<vtkImageData>>& frames,
  const std::string& fileName, double framesPerSecond)
{
  if (frames.empty())
  {
    throw RunError(fileName + ": no frames to write");
  }
  const std::string temporary = fileName + ".partial." + std::to_string(getpid()) + ".gif";
  auto out = OIIO::ImageOutput::create(temporary);
  if (!out || !out->supports("multiimage"))
  {
    throw RunError(fileName + ": this OpenImageIO cannot write animated GIFs");
  }
  std::vector<std::vector<unsigned char>> pixels;
  int width = 0, height = 0;
  for (const auto& frame : frames)
  {
    pixels.push_back(QuantisedPixels<unsigned char>(frame, fileName, width, height));
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  const int rate[2] = { static_cast<int>(std::lround(framesPerSecond * 100)), 100 };
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("oiio:LoopCount", 0); // loop forever
  const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  bool ok = out->open(temporary, static_cast<int>(specs.size()), specs.data());
  for (std::size_t f = 0; ok && f < pixels.size() && !Interruption::Requested(); ++f)
  {
    ok = (f == 0 || out->open(temporary, spec, OIIO::ImageOutput::AppendSubimage)) &&
      out->write_image(OIIO::TypeDesc::UINT8, pixels[f].data());
  }
  ok = out->close() && ok;
  if (Interruption::Requested()) // (also between frames: OpenImageIO takes ~50 ms per frame)
  {
    std::remove(temporary.c_str());
    Interruption::Check();
  }
  if (!ok || std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    const std::string reason = out->geterror();
    std::remove(temporary.c_str());
    throw RunError(fileName + ": cannot write: " + (reason.empty() ? "rename failed" : reason));
  }
}

void WriteFloatTiff(vtkImageData* image, const std::string& fileName)
{
  const std::string extension = LowerCaseExtension(fileName);
  if (extension != "tif" && extension != "tiff")
  {
    throw RunError(fileName + ": float output needs a .tif file");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    throw RunError(fileName + ": internal error: nothing to write");
  }
  int width, height;
  PlaneSize(image, width, height);
  const int channels = scalars->GetNumberOfComponents();
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * channels);
  for (int row = 0; row < height; ++row)
  {
    const vtkIdType sourceRow = height - 1 - row;
    for (int x = 0; x < width; ++x)
    {
      for (int k = 0; k < channels; ++k)
      {
        pixels[(static_cast<std::size_t>(row) * width + x) * channels + k] =
          static_cast<float>(scalars->GetComponent(sourceRow * width + x, k));
      }
    }
  }
  WriteAtomically(fileName, width, height, channels, OIIO::TypeDesc::FLOAT, pixels.data());
}

} // namespace confocal

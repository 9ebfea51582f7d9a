#include "confocalProgramSupport.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace confocal
{

void ErrorCollector::Watch(vtkAlgorithm* algorithm)
{
  // The executive adds its own "Algorithm ... returned failure for request" after the
  // algorithm's message: collect it too, so that it is not printed.
  algorithm->AddObserver(vtkCommand::ErrorEvent, this);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
}

void ErrorCollector::Execute(vtkObject*, unsigned long event, void* callData)
{
  if (event != vtkCommand::ErrorEvent || !callData)
  {
    return;
  }
  std::string text = static_cast<const char*>(callData);
  // vtkErrorMacro: "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n".
  const std::size_t start = text.find("): ");
  if (text.rfind("ERROR: In ", 0) == 0 && start != std::string::npos)
  {
    text = text.substr(start + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  this->Messages.push_back(text);
}

void ErrorCollector::Check(const std::string& context) const
{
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
  if (event != vtkCommand::ProgressEvent || !this->Enabled || !isatty(STDERR_FILENO))
  {
    return;
  }
  const double progress = callData ? *static_cast<double*>(callData) : 0.0;
  const int percent = static_cast<int>(std::lround(100.0 * std::clamp(progress, 0.0, 1.0)));
  if (percent == this->LastPercent)
  {
    return;
  }
  this->LastPercent = percent;
  std::string label = "working";
  for (const auto& entry : this->Labels)
  {
    if (entry.first == caller)
    {
      label = entry.second;
    }
  }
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

std::string LowerCaseExtension(const std::string& fileName)
{
  const std::size_t dot = fileName.find_last_of('.');
  const std::size_t slash = fileName.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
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

void WritePicture(vtkImageData* rgb, const std::string& fileName)
{
  vtkDataArray* scalars = rgb->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 3)
  {
    throw RunError(fileName + ": internal error: the picture is not RGB");
  }
  int width, height;
  PlaneSize(rgb, width, height);
  const std::string extension = LowerCaseExtension(fileName);
  const bool sixteenBits = extension == "tif" || extension == "tiff";
  const double scale = sixteenBits ? 65535.0 : 255.0;
  std::vector<unsigned short> wide;
  std::vector<unsigned char> narrow;
  (sixteenBits ? wide.resize(static_cast<std::size_t>(width) * height * 3)
               : narrow.resize(static_cast<std::size_t>(width) * height * 3));
  for (int row = 0; row < height; ++row)
  {
    const vtkIdType sourceRow = height - 1 - row; // VTK's rows go up, files' rows go down
    for (int x = 0; x < width; ++x)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double v = std::clamp(scalars->GetComponent(sourceRow * width + x, k), 0.0, 1.0);
        const std::size_t index = (static_cast<std::size_t>(row) * width + x) * 3 + k;
        if (sixteenBits)
        {
          wide[index] = static_cast<unsigned short>(std::lround(v * scale));
        }
        else
        {
          narrow[index] = static_cast<unsigned char>(std::lround(v * scale));
        }
      }
    }
  }
  if (sixteenBits)
  {
    WriteAtomically(fileName, width, height, 3, OIIO::TypeDesc::UINT16, wide.data());
  }
  else
  {
    WriteAtomically(fileName, width, height, 3, OIIO::TypeDesc::UINT8, narrow.data());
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

// phong-spheres: renders the paper's Fig. 5, five balls lit by three lights, with the recursive
// Phong ray tracer (confocalPhongTracer.h), to a grey picture. See --help and
// docs/phong-spheres.md.
#include "confocalCommandLine.h"
#include "confocalPhongScene.h"
#include "confocalPhongTracer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
struct Options
{
  std::string Output = "phong-spheres.png";
  int Width = 480;
  int Height = 360;
  int Depth = 5;
  int Samples = 1;
  int Threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  bool Help = false;
};

constexpr int MaximumSize = 8192;
constexpr int MaximumDepth = 64;

void ParseSize(const std::string& text, Options& o)
{
  const std::size_t x = text.find('x');
  const std::string what = "--size: '" + text + "' is not WxH with sides 1 to " +
    std::to_string(MaximumSize) + " (e.g. 480x360)";
  if (x == std::string::npos)
  {
    throw confocal::UsageError(what);
  }
  try
  {
    o.Width = confocal::ParseInteger(text.substr(0, x), "--size");
    o.Height = confocal::ParseInteger(text.substr(x + 1), "--size");
  }
  catch (const confocal::UsageError&)
  {
    throw confocal::UsageError(what);
  }
  if (o.Width < 1 || o.Height < 1 || o.Width > MaximumSize || o.Height > MaximumSize)
  {
    throw confocal::UsageError(what);
  }
}

int ParseBounded(const std::string& text, const std::string& what, int lo, int hi)
{
  const int value = confocal::ParseInteger(text, what);
  if (value < lo || value > hi)
  {
    throw confocal::UsageError(
      what + ": " + text + " is not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return value;
}

Options Parse(int argc, char** argv, std::string& help)
{
  Options o;
  confocal::CommandLine cli("phong-spheres", "[-o out.png] [--size WxH] [--depth N] [--samples K]",
    "Renders the paper's Fig. 5 (five balls, three lights, eq. 1) with a recursive Phong ray\n"
    "tracer: grey levels, hard shadows, mirror reflection weighted by s (docs/phong-spheres.md).");
  cli.AddOption("--output", "-o", "FILE",
    "the picture (default phong-spheres.png; .tif gives 16 bits)",
    [&](const std::string& v) { o.Output = v; });
  cli.AddOption("--size", "", "WxH", "width x height in pixels (default 480x360)",
    [&](const std::string& v) { ParseSize(v, o); });
  cli.AddOption("--depth", "", "N", "surfaces per ray (default 5; 1: no mirrors; 0: black)",
    [&](const std::string& v) { o.Depth = ParseBounded(v, "--depth", 0, MaximumDepth); });
  cli.AddOption("--samples", "", "K", "K x K rays per pixel, averaged (default 1)",
    [&](const std::string& v)
    { o.Samples = ParseBounded(v, "--samples", 1, confocal::MaximumSamples); });
  cli.AddOption("--threads", "", "N", "threads (default: the number of cores)",
    [&](const std::string& v) { o.Threads = ParseBounded(v, "--threads", 1, 256); });
  cli.AddFlag("--help", "-h", "this text", [&] { o.Help = true; });
  cli.SetEpilog("Intensities are written linearly, clipped to [0, 1].\n");
  if (!cli.Parse(argc, argv).empty())
  {
    throw confocal::UsageError("no positional arguments are taken (see --help)");
  }
  help = cli.Help();
  return o;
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

// Writes the grey picture (row 0 at the top) clipped to [0, 1]: 16 bits to a TIFF, 8 bits
// otherwise. The file appears whole or not at all (a temporary name, renamed when complete).
void WritePicture(const std::vector<float>& picture, int width, int height, const std::string& file)
{
  const std::string extension = LowerCaseExtension(file);
  const bool sixteenBits = extension == "tif" || extension == "tiff";
  const OIIO::TypeDesc format = sixteenBits ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  const double scale = sixteenBits ? 65535.0 : 255.0;
  std::vector<unsigned short> wide(sixteenBits ? picture.size() : 0);
  std::vector<unsigned char> narrow(sixteenBits ? 0 : picture.size());
  for (std::size_t k = 0; k < picture.size(); ++k)
  {
    const long v = std::lround(std::clamp(static_cast<double>(picture[k]), 0.0, 1.0) * scale);
    if (sixteenBits)
    {
      wide[k] = static_cast<unsigned short>(v);
    }
    else
    {
      narrow[k] = static_cast<unsigned char>(v);
    }
  }
  const std::string temporary =
    file + ".partial." + std::to_string(getpid()) + (extension.empty() ? "" : "." + extension);
  auto out = OIIO::ImageOutput::create(temporary);
  if (!out)
  {
    throw std::runtime_error(file + ": cannot write this kind of file (use .png or .tif)");
  }
  OIIO::ImageSpec spec(width, height, 1, format);
  if (sixteenBits)
  {
    spec.attribute("compression", "none");
  }
  const void* pixels = sixteenBits ? static_cast<const void*>(wide.data()) : narrow.data();
  if (!out->open(temporary, spec) || !out->write_image(format, pixels) || !out->close())
  {
    const std::string reason = out->geterror();
    std::remove(temporary.c_str());
    throw std::runtime_error(file + ": cannot write: " + reason);
  }
  if (std::rename(temporary.c_str(), file.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw std::runtime_error(file + ": cannot write (rename failed)");
  }
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    std::string help;
    const Options o = Parse(argc, argv, help);
    if (o.Help)
    {
      std::cout << help;
      return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    const confocal::PhongTracer tracer(confocal::Figure5Scene());
    const std::vector<float> picture = confocal::RenderPicture(
      tracer, confocal::Figure5View(), o.Width, o.Height, o.Depth, o.Threads, o.Samples);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WritePicture(picture, o.Width, o.Height, o.Output);
    std::cout << o.Output << ": " << o.Width << "x" << o.Height << ", depth " << o.Depth << ", "
              << o.Samples * o.Samples << " ray(s) per pixel, " << o.Threads
              << " thread(s), rendered in " << seconds << " s\n";
    return 0;
  }
  catch (const confocal::UsageError& e)
  {
    std::cerr << "phong-spheres: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "phong-spheres: " << e.what() << "\n";
    return 1;
  }
}

#include "confocalRenderOptions.h"

namespace confocal
{

namespace
{
std::array<int, 2> ParseIntegerPair(const std::string& text, const std::string& what)
{
  const std::vector<std::string> items = SplitList(text);
  if (items.size() != 2)
  {
    throw UsageError(what + ": expected two comma-separated integers, got '" + text + "'");
  }
  return { ParseInteger(items[0], what), ParseInteger(items[1], what) };
}
} // namespace

void ParseRenderOptions(int argc, const char* const* argv, RenderOptions& o, std::string& help)
{
  CommandLine cli("confocal-render", "[INPUT ...] [options]",
    "Renders a confocal z-stack (a multi-page TIFF, ImageJ hyperstack, OME-TIFF or a series of\n"
    "single-page files) or the built-in cell phantom to a picture. With no INPUT the phantom\n"
    "is used.");

  cli.AddSection("Input");
  cli.AddOption("--phantom", "", "NAME",
    "phantom preset used when no INPUT is given (default paramecium-18):\n"
    "paramecium-18, tobacco-100, paramecium-56, euplotes-2x27, sphere, cube",
    [&](const std::string& v) { o.Phantom = v; });
  cli.AddOption("--seed", "", "N", "phantom noise seed (default 1)",
    [&](const std::string& v) { o.Seed = ParseInteger(v, "--seed"); });
  cli.AddFlag("--clean", "", "the phantom's noise-free volume", [&] { o.Clean = true; });
  cli.AddOption("--range", "", "FIRST,LAST",
    "with INPUT a printf pattern such as slice_%03d.tif: the file numbers",
    [&](const std::string& v) { o.FileRange = ParseIntegerPair(v, "--range"); });
  cli.AddOption("--spacing", "", "X,Y,Z", "voxel size in micrometres, overriding the file's",
    [&](const std::string& v)
    {
      const std::vector<double> s = ParseNumbers(v, 3, "--spacing");
      for (double x : s)
      {
        if (!(x > 0))
        {
          throw UsageError("--spacing: values must be positive, got '" + v + "'");
        }
      }
      o.Spacing = std::array<double, 3>{ s[0], s[1], s[2] };
    });
  cli.AddOption("--frame", "", "T", "time point to read from a time series (default 0)",
    [&](const std::string& v) { o.Frame = ParseInteger(v, "--frame"); });

  cli.AddSection("Projection (the paper's Fig. 6)");
  cli.AddOption("--mode", "", "MODE",
    "fip (first value above --threshold), mip (maximum), sip (sum) or aip (average)\n"
    "along each column (default mip)",
    [&](const std::string& v)
    {
      ParseChoice(v, { "fip", "mip", "sip", "aip" }, "--mode");
      o.Mode = v;
    });
  cli.AddOption("--axis", "", "x|y|z", "the axis the columns run along (default z)",
    [&](const std::string& v) {
      o.Axis = ParseChoice(v, { "x", "y", "z" }, "--axis");
    });
  cli.AddOption("--slab", "", "FIRST,LAST", "only slices FIRST..LAST (indices along the axis)",
    [&](const std::string& v)
    {
      o.Slab = ParseIntegerPair(v, "--slab");
      if ((*o.Slab)[0] > (*o.Slab)[1])
      {
        throw UsageError("--slab: FIRST must not exceed LAST, got '" + v + "'");
      }
    });
  cli.AddOption("--threshold", "", "T",
    "fip: values strictly above T count (data units, default 0)",
    [&](const std::string& v) { o.Threshold = ParseNumber(v, "--threshold"); });
  cli.AddFlag(
    "--from-end", "", "fip: walk the columns from the last slice", [&] { o.FromHighEnd = true; });

  cli.AddSection("Display");
  cli.AddOption("--channel", "", "LIST",
    "channels to show, by index or name, comma-separated (default all)",
    [&](const std::string& v) { o.Channels = SplitList(v); });
  cli.AddOption("--colors", "", "LIST",
    "pseudocolour of each shown channel: red, green, blue, cyan, magenta,\n"
    "yellow, grey (default grey for one channel, red,green for two, r,g,b for three)",
    [&](const std::string& v) { o.Colors = SplitList(v); });
  cli.AddOption("--window", "", "auto|LOW,HIGH",
    "intensity window in data units (default auto: percentiles per channel)",
    [&](const std::string& v)
    {
      if (v == "auto")
      {
        o.Window.reset();
        return;
      }
      const std::vector<double> w = ParseNumbers(v, 2, "--window");
      o.Window = std::array<double, 2>{ w[0], w[1] };
    });
  cli.AddOption("--percentiles", "", "LOW,HIGH",
    "percentiles of the automatic window (default 0.1,99.9)",
    [&](const std::string& v)
    {
      const std::vector<double> p = ParseNumbers(v, 2, "--percentiles");
      if (p[0] < 0 || p[1] > 100 || p[0] >= p[1])
      {
        throw UsageError("--percentiles: need 0 <= LOW < HIGH <= 100, got '" + v + "'");
      }
      o.Percentiles = { p[0], p[1] };
    });

  cli.AddSection("Output");
  cli.AddOption("--output", "-o", "FILE",
    "the picture: .png (8-bit RGB) or .tif (16-bit RGB); with --float a .tif of\n"
    "the unwindowed values (32-bit float, one channel per input channel)",
    [&](const std::string& v) { o.Output = v; });
  cli.AddFlag(
    "--float", "", "write raw float values instead of a windowed picture", [&] { o.Float = true; });
  cli.AddOption("--write-volume", "", "FILE.tif",
    "also write the input volume as an ImageJ hyperstack TIFF (spacing kept)",
    [&](const std::string& v) { o.WriteVolume = v; });
  cli.AddFlag("--info", "", "print the input's metadata as JSON and exit", [&] { o.Info = true; });
  cli.AddFlag("--json", "", "print parameters and timings as JSON", [&] { o.Json = true; });
  cli.AddFlag("--no-progress", "", "no progress bar (it is shown only on a terminal)",
    [&] { o.Progress = false; });
  cli.AddOption("--threads", "", "N", "number of threads (default: all cores)",
    [&](const std::string& v)
    {
      o.Threads = ParseInteger(v, "--threads");
      if (o.Threads < 1 || o.Threads > 1024)
      {
        throw UsageError("--threads: need 1..1024, got '" + v + "'");
      }
    });
  cli.AddFlag("--help", "-h", "this text", [&] { o.Help = true; });
  cli.AddFlag("--version", "", "print the version", [&] { o.Version = true; });

  cli.SetEpilog(
    "Exit status: 0 on success, 1 when the input or output fails, 2 for a usage error.\n"
    "Examples:\n"
    "  confocal-render -o phantom.png\n"
    "  confocal-render cells.tif --mode aip --colors red,green -o cells.png\n"
    "  confocal-render 'slice_%03d.tif' --range 1,56 --info");
  help = cli.Help();
  o.Inputs = cli.Parse(argc, argv);
  if (o.Help || o.Version)
  {
    return;
  }
  if (o.Output.empty() && !o.Info)
  {
    throw UsageError("no output: give -o FILE (or --info)");
  }
  if (o.FileRange && o.Inputs.size() != 1)
  {
    throw UsageError("--range needs exactly one INPUT pattern");
  }
}

} // namespace confocal

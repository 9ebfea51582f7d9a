#include "confocalRenderOptions.h"

#include "confocalFileSeries.h"

namespace confocal
{

std::vector<std::pair<std::string, std::string>> PaperPresets()
{
  return {
    { "fig10-threshold10",
      "Fig. 10 left: tobacco-100, FtB, intersection algorithm (exact), threshold 10, "
      "central projection 35 degrees" },
    { "fig10-threshold20", "Fig. 10 right: the same with threshold 20" },
    { "fig11",
      "Fig. 11: paramecium-56, FtB, intersection algorithm (exact), no filter, no shading, "
      "central projection 10 degrees, I0 = 0.1, t = 0.9 (fig16's 'before')" },
    { "fig12",
      "Fig. 12: euplotes-2x27, BtF, intersection algorithm (exact), no filter, no shading, "
      "central projection 10 degrees, I0 = 0.2, t = 0.85 (fig17's 'before')" },
    { "fig15",
      "Fig. 15: tobacco-100, BtF, I0 = 0.2, t = 0.85, n = r_max = 3, central 15 degrees, Phong "
      "with one light, Ia = 0.2, s = d = 0.4, a = 0.2" },
    { "fig16",
      "Fig. 16: paramecium-56, BtF, I0 = 0.1, t = 0.9, n = r_max = 3, central 15 degrees, Phong as "
      "fig15" },
    { "fig17",
      "Fig. 17: euplotes-2x27, BtF, I0 = 0.2, t = 0.85, n = r_max = 3, central 15 degrees, Phong "
      "as fig15" },
    { "fig18",
      "Fig. 18: euplotes-2x27 with the camera inside the cell, BtF, I0 = 0.2, t = 0.85, "
      "n = r_max = 3, central 40 degrees, Phong as fig15" },
  };
}

namespace
{
// Sets the parameters of a paper figure. Thresholds are the paper's 8-bit values as fractions
// of the value range (10/255, 20/255). What the captions leave open is our choice, the same for
// all: a threshold of 20/255 (the background of the phantoms lies below it) for figures 15-18, the
// view from 30 degrees of azimuth and elevation, the Bresenham traversal of §3.1 for the paper's
// own method (figures 15-18) and the intersection algorithm the text names for figures 10-12.
void ApplyPaperPreset(const std::string& name, RenderOptions& o)
{
  bool known = false;
  for (const auto& preset : PaperPresets())
  {
    known = known || preset.first == name;
  }
  if (!known)
  {
    std::string list;
    for (const auto& preset : PaperPresets())
    {
      list += (list.empty() ? "" : ", ") + preset.first;
    }
    throw UsageError("--preset: unknown preset '" + name + "' (" + list + ")");
  }
  o.Preset = name;
  o.Camera.Azimuth = 30;
  o.Camera.Elevation = 30;
  o.Camera.Parallel = false;
  if (name.rfind("fig10", 0) == 0)
  {
    o.Input.Phantom = "tobacco-100";
    o.Mode = "ftb";
    o.Traversal = "exact";
    o.ThresholdFraction = (name == "fig10-threshold10" ? 10.0 : 20.0) / 255.0;
    o.Camera.ViewAngle = 35;
    return;
  }
  if (name == "fig11" || name == "fig12")
  {
    // The paper's "common" algorithms (Fig. 11 FtB, Fig. 12 BtF) with the intersection
    // algorithm, no filter and no shading; I0 and t of the figures they are compared with
    // (16 and 17), so that the pairs differ by the paper's method only.
    const bool paramecium = name == "fig11";
    o.Input.Phantom = paramecium ? "paramecium-56" : "euplotes-2x27";
    o.Mode = paramecium ? "ftb" : "btf";
    o.Traversal = "exact";
    o.ThresholdFraction = 20.0 / 255.0;
    o.Camera.ViewAngle = 10;
    o.Ambient = paramecium ? 0.1 : 0.2;
    o.Transparency = paramecium ? 0.9 : 0.85;
    return;
  }
  o.Mode = "btf";
  o.Traversal = "bresenham";
  o.ThresholdFraction = 20.0 / 255.0;
  o.Hanning = 3;
  o.ActivityRadius = 3;
  o.Camera.ViewAngle = 15;
  o.Shade = true;
  o.Phong = std::array<double, 5>{ 0.2, 0.2, 0.4, 0.4, 10 };
  o.Lights = { { 1, 1, 1, 1 } };
  o.Ambient = 0.2;
  o.Transparency = 0.85;
  if (name == "fig15")
  {
    o.Input.Phantom = "tobacco-100";
  }
  else if (name == "fig16")
  {
    o.Input.Phantom = "paramecium-56";
    o.Ambient = 0.1;
    o.Transparency = 0.9;
  }
  else
  {
    o.Input.Phantom = "euplotes-2x27";
    if (name == "fig18")
    {
      o.Camera.ViewAngle = 40;
      o.CameraInside = true;
    }
  }
}
} // namespace

namespace
{
// The option groups of --help, in its order; each sets its own members of RenderOptions.

void AddComputeOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--mode", "", "MODE",
    "fip (first value above --threshold), mip (maximum), sip (sum), aip (average)\n"
    "along each ray or column; btf / ftb: back-to-front / front-to-back\n"
    "compositing (eq. 5 / eq. 6; volume rendering only). Default mip",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode");
      o.Mode = v;
    });
  cli.AddOption("--axis", "", "x|y|z",
    "project along an axis of the stack (the paper's Fig. 6) instead of\n"
    "rendering the volume along the camera's rays. The picture has the\n"
    "specimen's aspect ratio: its rows are resampled (linearly) to the pixel\n"
    "size of its columns, e.g. the slices of a side view to the x/y pixel size",
    [&o](const std::string& v) {
      o.Axis = ParseChoice(v, { "x", "y", "z" }, "--axis");
    });
  cli.AddOption("--slab", "", "FIRST,LAST",
    "--axis: only slices FIRST..LAST (indices along the axis)",
    [&o](const std::string& v)
    {
      o.Slab = ParseIntegerPair(v, "--slab");
      if ((*o.Slab)[0] > (*o.Slab)[1])
      {
        throw UsageError("--slab: FIRST must not exceed LAST, got '" + v + "'");
      }
    });
  cli.AddOption("--threshold", "", "T",
    "fip, and btf/ftb's transparency model: values strictly above T count\n"
    "(data units, default 0)",
    [&o](const std::string& v)
    {
      o.Threshold = ParseNumber(v, "--threshold");
      o.ThresholdFraction.reset();
    });
  cli.AddFlag("--from-end", "", "--axis fip: walk the columns from the last slice",
    [&o] { o.FromHighEnd = true; });
  cli.AddFlag("--raw-voxels", "",
    "--axis: one picture pixel per voxel (no resampling to the physical\n"
    "aspect ratio; --float output is never resampled)",
    [&o] { o.RawVoxels = true; });
}

void AddVolumeRenderingOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--traversal", "", "NAME",
    "bresenham (3D Bresenham, the paper's §3.1; default), exact (every voxel a\n"
    "ray crosses, weighted by its chord) or trilinear (samples every --step)",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "bresenham", "exact", "trilinear" }, "--traversal");
      o.Traversal = v;
    });
  cli.AddOption("--step", "", "S",
    "trilinear sample distance in voxels (smallest spacing), default 1",
    [&o](const std::string& v) { o.Step = ParseInRange(v, "--step", "S", 0.001, 1000); });
  cli.AddOption("--size", "", "WxH", "output image size in pixels (default 512x512)",
    [&o](const std::string& v) { o.Size = ParseSize(v, "--size", 1, 32768); });
  cli.AddOption("--range", "", "LOW,HIGH",
    "data values mapped to 0 and 1 (default: the data's min and max over all\n"
    "channels); --ambient, --phong, the output values are in these units",
    [&o](const std::string& v)
    {
      const std::vector<double> r = ParseNumbers(v, 2, "--range");
      if (!(r[1] > r[0]))
      {
        throw UsageError("--range: need LOW < HIGH, got '" + v + "'");
      }
      o.Range = std::array<double, 2>{ r[0], r[1] };
    });
  cli.AddOption("--transparency", "", "t",
    "btf/ftb: transparency t of a sample above the threshold (default 0.85)",
    [&o](const std::string& v) { o.Transparency = ParseInRange(v, "--transparency", "t", 0, 1); });
  cli.AddOption("--ambient", "", "I0",
    "btf/ftb: light entering from behind, I0 of eq. 5-6 (normalised, default 0)",
    [&o](const std::string& v) { o.Ambient = ParseInRange(v, "--ambient", "I0", 0, 1e6); });
  cli.AddOption("--opacity", "", "V:O,...",
    "btf/ftb with a transfer function instead of the transparency model:\n"
    "opacity O per micrometre at data value V, linear in between",
    [&o](const std::string& v)
    {
      o.Opacity.clear();
      for (const std::string& point : SplitList(v))
      {
        const std::vector<std::string> vo = SplitList(point, ':');
        if (vo.size() != 2)
        {
          throw UsageError("--opacity: expected VALUE:OPACITY pairs, got '" + point + "'");
        }
        const double opacity = ParseNumber(vo[1], "--opacity");
        if (opacity < 0 || opacity > 1)
        {
          throw UsageError("--opacity: opacities must be in [0, 1], got '" + point + "'");
        }
        o.Opacity.push_back({ ParseNumber(vo[0], "--opacity"), opacity });
      }
    });
  cli.AddFlag("--shade", "", "btf/ftb: Phong illumination (eq. 1) with gradient normals",
    [&o] { o.Shade = true; });
  cli.AddOption("--light", "", "X,Y,Z[,I]",
    "a directional light: direction towards it (world), intensity I (default 1);\n"
    "repeatable. Without one, a headlight",
    [&o](const std::string& v) { o.Lights.push_back(ParseLight(v, "--light")); });
  cli.AddOption("--phong", "", "Ia,a,d,s,h",
    "Phong terms: ambient light, ambient, diffuse, specular, shininess\n"
    "(default 0.2,0.2,0.4,0.4,10: the paper's Fig. 15-18)",
    [&o](const std::string& v) { o.Phong = ParsePhong(v, "--phong", 1024); });
}

void AddHanningOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--hanning", "", "n[,RMAX]",
    "the paper's neighbourhood filter (eq. 14-16): (2n+1)^3 voxels around each\n"
    "sample, Hanning-weighted by their distance from the ray, RMAX in voxels\n"
    "(default n); 0 turns it off",
    [&o](const std::string& v)
    {
      const std::vector<std::string> items = SplitList(v);
      if (items.empty() || items.size() > 2)
      {
        throw UsageError("--hanning: expected n or n,RMAX, got '" + v + "'");
      }
      o.Hanning = ParseInteger(items[0], "--hanning");
      if (o.Hanning < 0 || o.Hanning > 8)
      {
        throw UsageError("--hanning: n must be 0..8, got '" + v + "'");
      }
      o.ActivityRadius.reset();
      if (items.size() == 2)
      {
        o.ActivityRadius = ParseNumber(items[1], "--hanning");
        if (!(*o.ActivityRadius >= 0 && *o.ActivityRadius <= 1000))
        {
          throw UsageError("--hanning: RMAX must be 0..1000, got '" + v + "'");
        }
      }
    });
  cli.AddOption("--hanning-units", "", "voxel|physical",
    "--hanning: measure the distances (eq. 14) and RMAX between voxel indices\n"
    "(voxel: a neighbour one slice away is 1 away) or in micrometres, RMAX in\n"
    "units of the smallest spacing (physical, the default: docs/hanning.md)",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "voxel", "physical" }, "--hanning-units");
      o.HanningUnits = v;
    });
  cli.AddOption("--filter", "", "auto|exact|fast",
    "--hanning: sum the neighbourhood at every sample (exact), filter the\n"
    "volume once per view direction (fast), or fast unless exact costs less\n"
    "(auto, the default: small images, blocks far from the eye; --json says\n"
    "which was used)",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "auto", "exact", "fast" }, "--filter");
      o.FilterMethod = v;
    });
  cli.AddOption("--filter-memory", "", "MIB",
    "--filter fast: the most memory the filtered volume keeps between bands of\n"
    "16 rows, in MiB; bricks beyond it are filtered again when needed (the same\n"
    "picture, more time). 0: no limit. Default 256",
    [&o](const std::string& v)
    { o.FilterMemory = ParseInRange(v, "--filter-memory", "MIB", 0.0, 1.0e9, false); });
  cli.AddOption("--preset", "", "NAME",
    "the parameters of one of the paper's figures (then changed by the other\n"
    "options): fig10-threshold10, fig10-threshold20, fig11, fig12, fig15, fig16,\n"
    "fig17, fig18",
    [&o](const std::string& v)
    {
      if (v != o.Preset)
      {
        throw UsageError("--preset: give it once");
      }
    });
}

void AddDisplayOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--channel", "", "LIST",
    "channels to show, by index or name, comma-separated (default all)",
    [&o](const std::string& v) { o.Channels = SplitList(v); });
  cli.AddOption("--colors", "", "auto|LIST",
    "pseudocolour of each shown channel: red, green, blue, cyan, magenta,\n"
    "yellow, grey, or auto: the channel's colour in the file (an ImageJ LUT,\n"
    "a palette, LSM or OME colour), else grey for one channel, red,green for\n"
    "two, r,g,b for three. Default auto",
    [&o](const std::string& v) { o.Colors = SplitList(v); });
  cli.AddOption("--window", "", "auto|LOW,HIGH",
    "intensity window in the output's units: data units for --axis, normalised\n"
    "for volume rendering (default auto: percentiles per channel)",
    [&o](const std::string& v)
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
    [&o](const std::string& v)
    {
      const std::vector<double> p = ParseNumbers(v, 2, "--percentiles");
      if (p[0] < 0 || p[1] > 100 || p[0] >= p[1])
      {
        throw UsageError("--percentiles: need 0 <= LOW < HIGH <= 100, got '" + v + "'");
      }
      o.Percentiles = { p[0], p[1] };
    });
}

void AddTurntableOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--turntable", "", "N",
    "N views orbiting the volume, 360/N degrees of --azimuth apart (the paper's\n"
    "video); -o is an animated .gif or a pattern such as frames/turn_%03d.png",
    [&o](const std::string& v)
    {
      o.Turntable = ParseInteger(v, "--turntable");
      if (o.Turntable < 1 || o.Turntable > 3600)
      {
        throw UsageError("--turntable: need 1..3600 frames, got '" + v + "'");
      }
    });
  cli.AddOption("--fps", "", "F", "--turntable to a .gif: frames per second (default 12)",
    [&o](const std::string& v)
    {
      o.FramesPerSecond = ParseNumber(v, "--fps");
      if (!(o.FramesPerSecond >= 0.1 && o.FramesPerSecond <= 100))
      {
        throw UsageError("--fps: need 0.1..100, got '" + v + "'");
      }
    });
}

void AddOutputOptions(CommandLine& cli, RenderOptions& o)
{
  cli.AddOption("--output", "-o", "FILE",
    "the picture: .png (8-bit RGB) or .tif (16-bit RGB); with --float a .tif of\n"
    "the unwindowed values (32-bit float, one channel per input channel)",
    [&o](const std::string& v) { o.Output = v; });
  cli.AddFlag("--float", "", "write raw float values instead of a windowed picture",
    [&o] { o.Float = true; });
  cli.AddOption("--write-volume", "", "FILE.tif",
    "also write the input volume as an ImageJ hyperstack TIFF (spacing kept)",
    [&o](const std::string& v) { o.WriteVolume = v; });
  cli.AddFlag("--info", "", "print the input's metadata as JSON and exit", [&o] { o.Info = true; });
  cli.AddFlag("--json", "", "print parameters and timings as JSON", [&o] { o.Json = true; });
  cli.AddFlag("--no-progress", "", "no progress bar (it is shown only on a terminal)",
    [&o] { o.Progress = false; });
  cli.AddOption("--threads", "", "N", "number of threads (default: all cores)",
    [&o](const std::string& v)
    {
      o.Threads = ParseInteger(v, "--threads");
      if (o.Threads < 1 || o.Threads > 1024)
      {
        throw UsageError("--threads: need 1..1024, got '" + v + "'");
      }
    });
  cli.AddFlag("--help", "-h", "this text", [&o] { o.Help = true; });
  cli.AddFlag("--version", "", "print the version", [&o] { o.Version = true; });
}

// A preset first, so that the options given with it change its parameters.
void ApplyPresetGiven(int argc, const char* const* argv, RenderOptions& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--preset" && i + 1 < argc)
    {
      ApplyPaperPreset(argv[i + 1], o);
    }
    else if (argument.rfind("--preset=", 0) == 0)
    {
      ApplyPaperPreset(argument.substr(9), o);
    }
  }
}

// What only the whole command line can show: an output, and options that fit together.
void CheckRenderOptions(RenderOptions& o)
{
  if (o.Output.empty() && !o.Info)
  {
    throw UsageError("no output: give -o FILE (or --info)");
  }
  const bool compositing = o.Mode == "btf" || o.Mode == "ftb";
  if (o.Axis && compositing)
  {
    throw UsageError(
      "--mode " + o.Mode + " composites along rays: it needs volume rendering, not --axis");
  }
  if (o.Turntable > 0)
  {
    if (o.Axis)
    {
      throw UsageError("--turntable orbits the camera: it needs volume rendering, not --axis");
    }
    if (o.Float)
    {
      throw UsageError("--turntable writes pictures: --float is not supported with it");
    }
    std::vector<std::string> names;
    if (LowerCaseExtension(o.Output) != "gif")
    {
      const std::string problem = io::ExpandFilePattern(o.Output, 0, o.Turntable - 1, names);
      if (!problem.empty())
      {
        throw UsageError("--turntable: -o must be a .gif or a pattern such as turn_%03d.png: " +
          o.Output + ": " + problem);
      }
    }
  }
  CheckStackInputOptions(o.Input);
}
} // namespace

void ParseRenderOptions(int argc, const char* const* argv, RenderOptions& o, std::string& help)
{
  CommandLine cli("confocal-render", "[INPUT ...] [options]",
    "Renders a confocal z-stack (a multi-page TIFF, ImageJ hyperstack, OME-TIFF or a series of\n"
    "single-page files) or the built-in cell phantom to a picture. With no INPUT the phantom\n"
    "is used.");
  cli.AddSection("Input");
  AddStackInputOptions(cli, o.Input);
  cli.AddSection("What to compute");
  AddComputeOptions(cli, o);
  cli.AddSection("Volume rendering (when --axis is not given)");
  AddVolumeRenderingOptions(cli, o);
  AddHanningOptions(cli, o);
  cli.AddSection("Camera (volume rendering; world coordinates in micrometres)");
  AddCameraOptions(cli, o.Camera);
  cli.AddSection("Display");
  AddDisplayOptions(cli, o);
  AddTurntableOptions(cli, o);
  cli.AddSection("Output");
  AddOutputOptions(cli, o);
  cli.SetEpilog(
    "Exit status: 0 on success, 1 when the input or output fails, 2 for a usage error.\n"
    "Examples:\n"
    "  confocal-render -o phantom.png\n"
    "  confocal-render cells.tif --mode aip --colors red,green -o cells.png\n"
    "  confocal-render 'slice_%03d.tif' --range 1,56 --info");
  help = cli.Help();
  ApplyPresetGiven(argc, argv, o);
  o.Input.Inputs = cli.Parse(argc, argv);
  if (!o.Help && !o.Version)
  {
    CheckRenderOptions(o);
  }
}

} // namespace confocal

#include "confocalRenderOptions.h"

#include "confocalFileSeries.h"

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
  o.Azimuth = 30;
  o.Elevation = 30;
  o.Parallel = false;
  if (name.rfind("fig10", 0) == 0)
  {
    o.Phantom = "tobacco-100";
    o.Mode = "ftb";
    o.Traversal = "exact";
    o.ThresholdFraction = (name == "fig10-threshold10" ? 10.0 : 20.0) / 255.0;
    o.ViewAngle = 35;
    return;
  }
  if (name == "fig11" || name == "fig12")
  {
    // The paper's "common" algorithms (Fig. 11 FtB, Fig. 12 BtF) with the intersection
    // algorithm, no filter and no shading; I0 and t of the figures they are compared with
    // (16 and 17), so that the pairs differ by the paper's method only.
    const bool paramecium = name == "fig11";
    o.Phantom = paramecium ? "paramecium-56" : "euplotes-2x27";
    o.Mode = paramecium ? "ftb" : "btf";
    o.Traversal = "exact";
    o.ThresholdFraction = 20.0 / 255.0;
    o.ViewAngle = 10;
    o.Ambient = paramecium ? 0.1 : 0.2;
    o.Transparency = paramecium ? 0.9 : 0.85;
    return;
  }
  o.Mode = "btf";
  o.Traversal = "bresenham";
  o.ThresholdFraction = 20.0 / 255.0;
  o.Hanning = 3;
  o.ActivityRadius = 3;
  o.ViewAngle = 15;
  o.Shade = true;
  o.Phong = std::array<double, 5>{ 0.2, 0.2, 0.4, 0.4, 10 };
  o.Lights = { { 1, 1, 1, 1 } };
  o.Ambient = 0.2;
  o.Transparency = 0.85;
  if (name == "fig15")
  {
    o.Phantom = "tobacco-100";
  }
  else if (name == "fig16")
  {
    o.Phantom = "paramecium-56";
    o.Ambient = 0.1;
    o.Transparency = 0.9;
  }
  else
  {
    o.Phantom = "euplotes-2x27";
    if (name == "fig18")
    {
      o.ViewAngle = 40;
      o.CameraInside = true;
    }
  }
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
  cli.AddOption("--files", "", "FIRST,LAST",
    "with INPUT a printf pattern such as slice_%03d.tif: the file numbers",
    [&](const std::string& v) { o.FileRange = ParseIntegerPair(v, "--files"); });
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

  cli.AddSection("What to compute");
  cli.AddOption("--mode", "", "MODE",
    "fip (first value above --threshold), mip (maximum), sip (sum), aip (average)\n"
    "along each ray or column; btf / ftb: back-to-front / front-to-back\n"
    "compositing (eq. 5 / eq. 6; volume rendering only). Default mip",
    [&](const std::string& v)
    {
      ParseChoice(v, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode");
      o.Mode = v;
    });
  cli.AddOption("--axis", "", "x|y|z",
    "project along an axis of the stack (the paper's Fig. 6) instead of\n"
    "rendering the volume along the camera's rays. The picture has the\n"
    "specimen's aspect ratio: its rows are resampled (linearly) to the pixel\n"
    "size of its columns, e.g. the slices of a side view to the x/y pixel size",
    [&](const std::string& v) {
      o.Axis = ParseChoice(v, { "x", "y", "z" }, "--axis");
    });
  cli.AddOption("--slab", "", "FIRST,LAST",
    "--axis: only slices FIRST..LAST (indices along the axis)",
    [&](const std::string& v)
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
    [&](const std::string& v)
    {
      o.Threshold = ParseNumber(v, "--threshold");
      o.ThresholdFraction.reset();
    });
  cli.AddFlag("--from-end", "", "--axis fip: walk the columns from the last slice",
    [&] { o.FromHighEnd = true; });
  cli.AddFlag("--raw-voxels", "",
    "--axis: one picture pixel per voxel (no resampling to the physical\n"
    "aspect ratio; --float output is never resampled)",
    [&] { o.RawVoxels = true; });

  cli.AddSection("Volume rendering (when --axis is not given)");
  cli.AddOption("--traversal", "", "NAME",
    "bresenham (3D Bresenham, the paper's §3.1; default), exact (every voxel a\n"
    "ray crosses, weighted by its chord) or trilinear (samples every --step)",
    [&](const std::string& v)
    {
      ParseChoice(v, { "bresenham", "exact", "trilinear" }, "--traversal");
      o.Traversal = v;
    });
  cli.AddOption("--step", "", "S",
    "trilinear sample distance in voxels (smallest spacing), default 1",
    [&](const std::string& v)
    {
      o.Step = ParseNumber(v, "--step");
      if (!(o.Step >= 0.001 && o.Step <= 1000))
      {
        throw UsageError("--step: need 0.001 <= S <= 1000, got '" + v + "'");
      }
    });
  cli.AddOption("--size", "", "WxH", "output image size in pixels (default 512x512)",
    [&](const std::string& v)
    {
      const std::size_t x = v.find('x');
      if (x == std::string::npos)
      {
        throw UsageError("--size: expected WxH such as 512x512, got '" + v + "'");
      }
      const int w = ParseInteger(v.substr(0, x), "--size");
      const int h = ParseInteger(v.substr(x + 1), "--size");
      if (w < 1 || h < 1 || w > 32768 || h > 32768)
      {
        throw UsageError("--size: width and height must be 1..32768, got '" + v + "'");
      }
      o.Size = { w, h };
    });
  cli.AddOption("--range", "", "LOW,HIGH",
    "data values mapped to 0 and 1 (default: the data's min and max over all\n"
    "channels); --ambient, --phong, the output values are in these units",
    [&](const std::string& v)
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
    [&](const std::string& v)
    {
      const double t = ParseNumber(v, "--transparency");
      if (t < 0 || t > 1)
      {
        throw UsageError("--transparency: need 0 <= t <= 1, got '" + v + "'");
      }
      o.Transparency = t;
    });
  cli.AddOption("--ambient", "", "I0",
    "btf/ftb: light entering from behind, I0 of eq. 5-6 (normalised, default 0)",
    [&](const std::string& v)
    {
      o.Ambient = ParseNumber(v, "--ambient");
      if (o.Ambient < 0)
      {
        throw UsageError("--ambient: need I0 >= 0, got '" + v + "'");
      }
    });
  cli.AddOption("--opacity", "", "V:O,...",
    "btf/ftb with a transfer function instead of the transparency model:\n"
    "opacity O per micrometre at data value V, linear in between",
    [&](const std::string& v)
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
    [&] { o.Shade = true; });
  cli.AddOption("--light", "", "X,Y,Z[,I]",
    "a directional light: direction towards it (world), intensity I (default 1);\n"
    "repeatable. Without one, a headlight",
    [&](const std::string& v)
    {
      const std::vector<double> l = ParseNumbers(v, 0, "--light");
      if (l.size() != 3 && l.size() != 4)
      {
        throw UsageError("--light: expected X,Y,Z or X,Y,Z,I, got '" + v + "'");
      }
      if (l[0] == 0 && l[1] == 0 && l[2] == 0)
      {
        throw UsageError("--light: the direction must not be zero");
      }
      o.Lights.push_back({ l[0], l[1], l[2], l.size() == 4 ? l[3] : 1.0 });
    });
  cli.AddOption("--phong", "", "Ia,a,d,s,h",
    "Phong terms: ambient light, ambient, diffuse, specular, shininess\n"
    "(default 0.2,0.2,0.4,0.4,10: the paper's Fig. 15-18)",
    [&](const std::string& v)
    {
      const std::vector<double> p = ParseNumbers(v, 5, "--phong");
      if (p[0] < 0 || p[1] < 0 || p[1] > 1 || p[2] < 0 || p[2] > 1 || p[3] < 0 || p[3] > 1 ||
        p[4] < 0 || p[4] > 1024)
      {
        throw UsageError("--phong: need Ia >= 0, a, d, s in [0, 1], h in [0, 1024]");
      }
      o.Phong = std::array<double, 5>{ p[0], p[1], p[2], p[3], p[4] };
    });

  cli.AddOption("--hanning", "", "n[,RMAX]",
    "the paper's neighbourhood filter (eq. 14-16): (2n+1)^3 voxels around each\n"
    "sample, Hanning-weighted by their distance from the ray, RMAX in voxels\n"
    "(default n); 0 turns it off",
    [&](const std::string& v)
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
    [&](const std::string& v)
    {
      ParseChoice(v, { "voxel", "physical" }, "--hanning-units");
      o.HanningUnits = v;
    });
  cli.AddOption("--filter", "", "exact|fast",
    "--hanning: sum the neighbourhood at every sample (exact) or filter the\n"
    "volume once per view direction (fast, the default)",
    [&](const std::string& v)
    {
      ParseChoice(v, { "exact", "fast" }, "--filter");
      o.FilterMethod = v;
    });
  cli.AddOption("--preset", "", "NAME",
    "the parameters of one of the paper's figures (then changed by the other\n"
    "options): fig10-threshold10, fig10-threshold20, fig11, fig12, fig15, fig16,\n"
    "fig17, fig18",
    [&](const std::string& v)
    {
      if (v != o.Preset)
      {
        throw UsageError("--preset: give it once");
      }
    });

  cli.AddSection("Camera (volume rendering; world coordinates in micrometres)");
  cli.AddOption("--projection", "", "central|parallel", "central (default, eq. 7) or parallel",
    [&](const std::string& v) {
      o.Parallel = ParseChoice(v, { "central", "parallel" }, "--projection") == 1;
    });
  cli.AddOption("--view-angle", "", "DEG",
    "vertical view angle of the central projection (default 30)",
    [&](const std::string& v)
    {
      o.ViewAngle = ParseNumber(v, "--view-angle");
      if (!(o.ViewAngle > 0 && o.ViewAngle < 180))
      {
        throw UsageError("--view-angle: need 0 < DEG < 180, got '" + v + "'");
      }
    });
  auto vector3 = [](const std::string& v, const std::string& what)
  {
    const std::vector<double> x = ParseNumbers(v, 3, what);
    return std::array<double, 3>{ x[0], x[1], x[2] };
  };
  cli.AddOption("--camera-position", "", "X,Y,Z", "the eye (may be inside the volume)",
    [&](const std::string& v) { o.CameraPosition = vector3(v, "--camera-position"); });
  cli.AddOption("--focal-point", "", "X,Y,Z", "the point looked at (default the volume's centre)",
    [&](const std::string& v) { o.FocalPoint = vector3(v, "--focal-point"); });
  cli.AddOption("--view-up", "", "X,Y,Z", "the up direction of the picture (default 0,1,0)",
    [&](const std::string& v) { o.ViewUp = vector3(v, "--view-up"); });
  cli.AddOption("--azimuth", "", "DEG",
    "turn the default view about the view-up (vtkCamera::Azimuth)",
    [&](const std::string& v) { o.Azimuth = ParseNumber(v, "--azimuth"); });
  cli.AddOption("--elevation", "", "DEG",
    "tilt the default view up or down, within (-90, 90) (vtkCamera::Elevation)",
    [&](const std::string& v)
    {
      o.Elevation = ParseNumber(v, "--elevation");
      if (!(o.Elevation > -90 && o.Elevation < 90))
      {
        throw UsageError("--elevation: need -90 < DEG < 90, got '" + v + "'");
      }
    });
  cli.AddOption("--zoom", "", "F",
    "magnify by F > 0: move the eye F times closer (central) or scale the\n"
    "view (parallel)",
    [&](const std::string& v)
    {
      o.Zoom = ParseNumber(v, "--zoom");
      if (!(o.Zoom > 0 && o.Zoom <= 1e6))
      {
        throw UsageError("--zoom: need F > 0, got '" + v + "'");
      }
    });

  cli.AddSection("Display");
  cli.AddOption("--channel", "", "LIST",
    "channels to show, by index or name, comma-separated (default all)",
    [&](const std::string& v) { o.Channels = SplitList(v); });
  cli.AddOption("--colors", "", "auto|LIST",
    "pseudocolour of each shown channel: red, green, blue, cyan, magenta,\n"
    "yellow, grey, or auto: the channel's colour in the file (an ImageJ LUT,\n"
    "a palette, LSM or OME colour), else grey for one channel, red,green for\n"
    "two, r,g,b for three. Default auto",
    [&](const std::string& v) { o.Colors = SplitList(v); });
  cli.AddOption("--window", "", "auto|LOW,HIGH",
    "intensity window in the output's units: data units for --axis, normalised\n"
    "for volume rendering (default auto: percentiles per channel)",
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

  cli.AddOption("--turntable", "", "N",
    "N views orbiting the volume, 360/N degrees of --azimuth apart (the paper's\n"
    "video); -o is an animated .gif or a pattern such as frames/turn_%03d.png",
    [&](const std::string& v)
    {
      o.Turntable = ParseInteger(v, "--turntable");
      if (o.Turntable < 1 || o.Turntable > 3600)
      {
        throw UsageError("--turntable: need 1..3600 frames, got '" + v + "'");
      }
    });
  cli.AddOption("--fps", "", "F", "--turntable to a .gif: frames per second (default 12)",
    [&](const std::string& v)
    {
      o.FramesPerSecond = ParseNumber(v, "--fps");
      if (!(o.FramesPerSecond >= 0.1 && o.FramesPerSecond <= 100))
      {
        throw UsageError("--fps: need 0.1..100, got '" + v + "'");
      }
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
  // A preset first, so that the options given with it change its parameters.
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
  o.Inputs = cli.Parse(argc, argv);
  if (o.Help || o.Version)
  {
    return;
  }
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
  if (o.FileRange && o.Inputs.size() != 1)
  {
    throw UsageError("--files needs exactly one INPUT pattern");
  }
  if (o.FileRange)
  {
    // The pattern's syntax and the range are the command line's; missing files are the input's.
    std::vector<std::string> names;
    const std::string problem =
      io::ExpandFilePattern(o.Inputs.front(), (*o.FileRange)[0], (*o.FileRange)[1], names);
    if (!problem.empty())
    {
      throw UsageError("--files: " + problem);
    }
  }
}

} // namespace confocal

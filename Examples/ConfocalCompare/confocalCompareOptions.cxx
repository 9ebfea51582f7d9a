#include "confocalCompareOptions.h"

#include "confocalCommandLine.h"

#include <sstream>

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

std::array<double, 3> ParseVector3(const std::string& text, const std::string& what)
{
  const std::vector<double> x = ParseNumbers(text, 3, what);
  return { x[0], x[1], x[2] };
}

double ParseInRange(
  const std::string& text, const std::string& what, double low, double high, bool open = false)
{
  const double x = ParseNumber(text, what);
  if (open ? !(x > low && x < high) : !(x >= low && x <= high))
  {
    std::ostringstream message;
    message << what << ": need " << low << (open ? " < x < " : " <= x <= ") << high << ", got '"
            << text << "'";
    throw UsageError(message.str());
  }
  return x;
}
} // namespace

void ParseCompareOptions(int argc, const char* const* argv, CompareOptions& o, std::string& help)
{
  CommandLine cli("confocal-compare", "[INPUT ...] -o OUT.png [options]",
    "Surface fitting against direct volume rendering, side by side (the paper's Fig. 9 and\n"
    "Fig. 15): a Marching Cubes surface (vtkMarchingCubes at an iso-value, Otsu's threshold\n"
    "by default) rendered by VTK's OpenGL with one Phong light, next to the ray caster's DVR\n"
    "with the same camera (one vtkCamera object) and light, and the AIP and MIP along z in\n"
    "pseudocolour. Writes one labelled picture and a table (JSON, Markdown) of times,\n"
    "triangles, memory and, on the phantom, agreement with the ground truth. With no INPUT\n"
    "the phantom is used. Needs an X display for OpenGL (xvfb-run on a server).");

  cli.AddSection("Input");
  cli.AddOption("--phantom", "", "NAME",
    "phantom preset when no INPUT is given (default paramecium-18): paramecium-18,\n"
    "tobacco-100, paramecium-56, euplotes-2x27, sphere, cube",
    [&](const std::string& v) { o.Phantom = v; });
  cli.AddOption("--seed", "", "N", "phantom seed (default 1)",
    [&](const std::string& v) { o.Seed = ParseInteger(v, "--seed"); });
  cli.AddOption("--files", "", "FIRST,LAST",
    "with INPUT a printf pattern such as slice_%03d.tif: the file numbers",
    [&](const std::string& v) { o.FileRange = ParseIntegerPair(v, "--files"); });
  cli.AddOption("--spacing", "", "X,Y,Z", "voxel size in micrometres, overriding the file's",
    [&](const std::string& v)
    {
      const std::array<double, 3> s = ParseVector3(v, "--spacing");
      if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
      {
        throw UsageError("--spacing: values must be positive, got '" + v + "'");
      }
      o.Spacing = s;
    });
  cli.AddOption("--frame", "", "T", "time point of a time series (default 0)",
    [&](const std::string& v) { o.Frame = ParseInteger(v, "--frame"); });
  cli.AddOption("--channel", "", "C", "the channel both reconstructions show (default 0)",
    [&](const std::string& v)
    {
      o.Channel = ParseInteger(v, "--channel");
      if (o.Channel < 0)
      {
        throw UsageError("--channel: need an index >= 0, got '" + v + "'");
      }
    });

  cli.AddSection("Surface fitting");
  cli.AddOption("--iso", "", "V",
    "iso-value in data units (default: Otsu's threshold of the channel)",
    [&](const std::string& v) { o.Iso = ParseNumber(v, "--iso"); });
  cli.AddOption("--smooth", "", "N",
    "vtkWindowedSincPolyDataFilter iterations on the surface (default 0: none)",
    [&](const std::string& v)
    {
      o.Smooth = ParseInteger(v, "--smooth");
      if (o.Smooth < 0 || o.Smooth > 1000)
      {
        throw UsageError("--smooth: need 0..1000 iterations, got '" + v + "'");
      }
    });
  cli.AddOption("--pass-band", "", "B", "--smooth: pass band in (0, 2) (default 0.1)",
    [&](const std::string& v) { o.PassBand = ParseInRange(v, "--pass-band", 0, 2, true); });

  cli.AddSection("Volume rendering");
  cli.AddOption("--mode", "", "MODE",
    "btf (default, eq. 5), ftb (eq. 6), fip, mip, sip or aip along the rays",
    [&](const std::string& v)
    {
      ParseChoice(v, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode");
      o.Mode = v;
    });
  cli.AddOption("--traversal", "", "NAME", "bresenham (default), exact or trilinear",
    [&](const std::string& v)
    {
      ParseChoice(v, { "bresenham", "exact", "trilinear" }, "--traversal");
      o.Traversal = v;
    });
  cli.AddOption("--threshold", "", "T",
    "samples strictly above T count (data units; default: the iso-value)",
    [&](const std::string& v) { o.Threshold = ParseNumber(v, "--threshold"); });
  cli.AddOption("--transparency", "", "t", "transparency of a sample (default 0.85)",
    [&](const std::string& v) { o.Transparency = ParseInRange(v, "--transparency", 0, 1); });
  cli.AddOption("--ambient", "", "I0", "light from behind, eq. 5-6 (normalised, default 0.2)",
    [&](const std::string& v) { o.Background = ParseInRange(v, "--ambient", 0, 1e6); });
  cli.AddFlag("--no-shade", "", "no Phong illumination in the DVR", [&] { o.Shade = false; });
  cli.AddOption("--neighbourhood", "", "N",
    "the paper's Hanning filter of the DVR samples (eq. 14-16): cubic\n"
    "neighbourhood of (2N+1)^3 voxels, 0..8 (default 0: off; the paper's 3)",
    [&](const std::string& v)
    {
      o.Neighbourhood = ParseInteger(v, "--neighbourhood");
      if (o.Neighbourhood < 0 || o.Neighbourhood > 8)
      {
        throw UsageError("--neighbourhood: need 0..8, got '" + v + "'");
      }
    });
  cli.AddOption("--radius", "", "R",
    "--neighbourhood: radius of activity r_max of eq. 15, voxels (default 3)",
    [&](const std::string& v) { o.ActivityRadius = ParseInRange(v, "--radius", 0, 100); });

  cli.AddSection("Shared scene: light, Phong, camera (world coordinates in micrometres)");
  cli.AddOption("--light", "", "X,Y,Z[,I]",
    "the one directional light: direction towards it, intensity I (default 1);\n"
    "default a headlight (from the eye)",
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
      if (l.size() == 4 && !(l[3] >= 0))
      {
        throw UsageError("--light: the intensity must be >= 0");
      }
      o.Light = std::array<double, 4>{ l[0], l[1], l[2], l.size() == 4 ? l[3] : 1.0 };
    });
  cli.AddOption("--phong", "", "Ia,a,d,s,h",
    "ambient light, ambient, diffuse, specular, shininess of both (default\n"
    "0.2,0.2,0.4,0.4,10: the paper's Fig. 15)",
    [&](const std::string& v)
    {
      const std::vector<double> p = ParseNumbers(v, 5, "--phong");
      if (p[0] < 0 || p[1] < 0 || p[1] > 1 || p[2] < 0 || p[2] > 1 || p[3] < 0 || p[3] > 1 ||
        p[4] < 0 || p[4] > 128)
      {
        throw UsageError("--phong: need Ia >= 0, a, d, s in [0, 1], h in [0, 128]");
      }
      o.Phong = std::array<double, 5>{ p[0], p[1], p[2], p[3], p[4] };
    });
  cli.AddOption("--projection", "", "central|parallel", "central (default) or parallel",
    [&](const std::string& v) {
      o.Parallel = ParseChoice(v, { "central", "parallel" }, "--projection") == 1;
    });
  cli.AddOption("--view-angle", "", "DEG", "vertical view angle (default 25, as Fig. 9)",
    [&](const std::string& v) { o.ViewAngle = ParseInRange(v, "--view-angle", 0, 180, true); });
  cli.AddOption("--azimuth", "", "DEG", "turn the default view about the view-up (default 0)",
    [&](const std::string& v) { o.Azimuth = ParseNumber(v, "--azimuth"); });
  cli.AddOption("--elevation", "", "DEG",
    "tilt the default view, within (-90, 90) (default -35: the cells from the side)",
    [&](const std::string& v) { o.Elevation = ParseInRange(v, "--elevation", -90, 90, true); });
  cli.AddOption("--zoom", "", "F", "move the eye F times closer (default 1)",
    [&](const std::string& v) { o.Zoom = ParseInRange(v, "--zoom", 0, 1e6, true); });
  cli.AddOption("--camera-position", "", "X,Y,Z", "the eye",
    [&](const std::string& v) { o.CameraPosition = ParseVector3(v, "--camera-position"); });
  cli.AddOption("--focal-point", "", "X,Y,Z", "the point looked at",
    [&](const std::string& v) { o.FocalPoint = ParseVector3(v, "--focal-point"); });
  cli.AddOption("--view-up", "", "X,Y,Z", "the up direction of the pictures",
    [&](const std::string& v) { o.ViewUp = ParseVector3(v, "--view-up"); });
  cli.AddOption("--size", "", "WxH", "size of each of the four panels (default 320x320)",
    [&](const std::string& v)
    {
      const std::size_t x = v.find('x');
      if (x == std::string::npos)
      {
        throw UsageError("--size: expected WxH such as 320x320, got '" + v + "'");
      }
      const int w = ParseInteger(v.substr(0, x), "--size");
      const int h = ParseInteger(v.substr(x + 1), "--size");
      if (w < 64 || h < 64 || w > 4096 || h > 4096)
      {
        throw UsageError("--size: width and height must be 64..4096, got '" + v + "'");
      }
      o.Size = { w, h };
    });

  cli.AddSection("Output");
  cli.AddOption("--output", "-o", "FILE.png", "the labelled side-by-side picture",
    [&](const std::string& v) { o.Output = v; });
  cli.AddOption("--json", "", "FILE", "the table as JSON (- for standard output)",
    [&](const std::string& v) { o.Json = v; });
  cli.AddOption("--markdown", "", "FILE", "the table as Markdown (- for standard output)",
    [&](const std::string& v) { o.Markdown = v; });
  cli.AddOption("--panels", "", "PREFIX",
    "also write the panels alone, unlabelled: PREFIX-surface.png, PREFIX-dvr.png,\n"
    "PREFIX-aip.png, PREFIX-mip.png",
    [&](const std::string& v) { o.Panels = v; });
  cli.AddOption("--write-surface", "", "FILE.vtp", "also write the surface (VTK XML PolyData)",
    [&](const std::string& v)
    {
      if (LowerCaseExtension(v) != "vtp")
      {
        throw UsageError("--write-surface: the file must end in .vtp, got '" + v + "'");
      }
      o.Surface = v;
    });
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

  cli.SetEpilog("Exit status: 0 on success, 1 when reading, rendering or writing fails, 2 for a\n"
                "usage error.\n"
                "Examples:\n"
                "  xvfb-run -a confocal-compare -o compare.png --markdown -\n"
                "  xvfb-run -a confocal-compare --phantom tobacco-100 --smooth 20 -o t.png\n"
                "  xvfb-run -a confocal-compare cells.tif --channel 1 --iso 40 -o cells.png");
  help = cli.Help();
  o.Inputs = cli.Parse(argc, argv);
  if (o.Help || o.Version)
  {
    return;
  }
  if (o.Output.empty())
  {
    throw UsageError("no output: give -o FILE.png");
  }
  if (LowerCaseExtension(o.Output) != "png")
  {
    throw UsageError("-o: the picture must be a .png file, got '" + o.Output + "'");
  }
  if (o.FileRange && o.Inputs.size() != 1)
  {
    throw UsageError("--files needs exactly one INPUT pattern");
  }
}

} // namespace confocal

#include "confocalCompareOptions.h"

#include "confocalCommandLine.h"

namespace confocal
{

namespace
{
// The option groups of --help, in its order; each sets its own members of CompareOptions.

void AddChannelOption(CommandLine& cli, CompareOptions& o)
{
  cli.AddOption("--channel", "", "C", "the channel both reconstructions show (default 0)",
    [&o](const std::string& v)
    {
      o.Channel = ParseInteger(v, "--channel");
      if (o.Channel < 0)
      {
        throw UsageError("--channel: need an index >= 0, got '" + v + "'");
      }
    });
}

void AddSurfaceOptions(CommandLine& cli, CompareOptions& o)
{
  cli.AddOption("--iso", "", "V",
    "iso-value in data units (default: Otsu's threshold of the channel)",
    [&o](const std::string& v) { o.Iso = ParseNumber(v, "--iso"); });
  cli.AddOption("--smooth", "", "N",
    "vtkWindowedSincPolyDataFilter iterations on the surface (default 0: none)",
    [&o](const std::string& v)
    {
      o.Smooth = ParseInteger(v, "--smooth");
      if (o.Smooth < 0 || o.Smooth > 1000)
      {
        throw UsageError("--smooth: need 0..1000 iterations, got '" + v + "'");
      }
    });
  cli.AddOption("--pass-band", "", "B", "--smooth: pass band in (0, 2) (default 0.1)",
    [&o](const std::string& v) { o.PassBand = ParseInRange(v, "--pass-band", "B", 0, 2, true); });
}

void AddVolumeRenderingOptions(CommandLine& cli, CompareOptions& o)
{
  cli.AddOption("--mode", "", "MODE",
    "btf (default, eq. 5), ftb (eq. 6), fip, mip, sip or aip along the rays",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "fip", "mip", "sip", "aip", "btf", "ftb" }, "--mode");
      o.Mode = v;
    });
  cli.AddOption("--traversal", "", "NAME", "bresenham (default), exact or trilinear",
    [&o](const std::string& v)
    {
      ParseChoice(v, { "bresenham", "exact", "trilinear" }, "--traversal");
      o.Traversal = v;
    });
  cli.AddOption("--threshold", "", "T",
    "samples strictly above T count (data units; default: the iso-value)",
    [&o](const std::string& v) { o.Threshold = ParseNumber(v, "--threshold"); });
  cli.AddOption("--transparency", "", "t", "transparency of a sample (default 0.85)",
    [&o](const std::string& v) { o.Transparency = ParseInRange(v, "--transparency", "t", 0, 1); });
  cli.AddOption("--ambient", "", "I0", "light from behind, eq. 5-6 (normalised, default 0.2)",
    [&o](const std::string& v) { o.Background = ParseInRange(v, "--ambient", "I0", 0, 1e6); });
  cli.AddFlag("--no-shade", "", "no Phong illumination in the DVR", [&o] { o.Shade = false; });
  cli.AddOption("--neighbourhood", "", "N",
    "the paper's Hanning filter of the DVR samples (eq. 14-16): cubic\n"
    "neighbourhood of (2N+1)^3 voxels, 0..8 (default 0: off; the paper's 3)",
    [&o](const std::string& v)
    {
      o.Neighbourhood = ParseInteger(v, "--neighbourhood");
      if (o.Neighbourhood < 0 || o.Neighbourhood > 8)
      {
        throw UsageError("--neighbourhood: need 0..8, got '" + v + "'");
      }
    });
  cli.AddOption("--radius", "", "R",
    "--neighbourhood: radius of activity r_max of eq. 15, voxels (default 3)",
    [&o](const std::string& v) { o.ActivityRadius = ParseInRange(v, "--radius", "R", 0, 100); });
}

void AddSceneOptions(CommandLine& cli, CompareOptions& o)
{
  cli.AddOption("--light", "", "X,Y,Z[,I]",
    "the one directional light: direction towards it, intensity I (default 1);\n"
    "default a headlight (from the eye)",
    [&o](const std::string& v) { o.Light = ParseLight(v, "--light"); });
  cli.AddOption("--phong", "", "Ia,a,d,s,h",
    "ambient light, ambient, diffuse, specular, shininess of both (default\n"
    "0.2,0.2,0.4,0.4,10: the paper's Fig. 15)",
    [&o](const std::string& v) { o.Phong = ParsePhong(v, "--phong", 128); });
  AddCameraOptions(cli, o.Camera);
  cli.AddOption("--size", "", "WxH", "size of each of the four panels (default 320x320)",
    [&o](const std::string& v) { o.Size = ParseSize(v, "--size", 64, 4096); });
}

void AddOutputOptions(CommandLine& cli, CompareOptions& o)
{
  cli.AddOption("--output", "-o", "FILE.png", "the labelled side-by-side picture",
    [&o](const std::string& v) { o.Output = v; });
  cli.AddOption("--json", "", "FILE", "the table as JSON (- for standard output)",
    [&o](const std::string& v) { o.Json = v; });
  cli.AddOption("--markdown", "", "FILE", "the table as Markdown (- for standard output)",
    [&o](const std::string& v) { o.Markdown = v; });
  cli.AddOption("--panels", "", "PREFIX",
    "also write the panels alone, unlabelled: PREFIX-surface.png, PREFIX-dvr.png,\n"
    "PREFIX-aip.png, PREFIX-mip.png",
    [&o](const std::string& v) { o.Panels = v; });
  cli.AddOption("--write-surface", "", "FILE.vtp", "also write the surface (VTK XML PolyData)",
    [&o](const std::string& v)
    {
      if (LowerCaseExtension(v) != "vtp")
      {
        throw UsageError("--write-surface: the file must end in .vtp, got '" + v + "'");
      }
      o.Surface = v;
    });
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
  AddStackInputOptions(cli, o.Input);
  AddChannelOption(cli, o);
  cli.AddSection("Surface fitting");
  AddSurfaceOptions(cli, o);
  cli.AddSection("Volume rendering");
  AddVolumeRenderingOptions(cli, o);
  cli.AddSection("Shared scene: light, Phong, camera (world coordinates in micrometres)");
  AddSceneOptions(cli, o);
  cli.AddSection("Output");
  AddOutputOptions(cli, o);
  cli.SetEpilog("Exit status: 0 on success, 1 when reading, rendering or writing fails, 2 for a\n"
                "usage error.\n"
                "Examples:\n"
                "  xvfb-run -a confocal-compare -o compare.png --markdown -\n"
                "  xvfb-run -a confocal-compare --phantom tobacco-100 --smooth 20 -o t.png\n"
                "  xvfb-run -a confocal-compare cells.tif --channel 1 --iso 40 -o cells.png");
  help = cli.Help();
  o.Input.Inputs = cli.Parse(argc, argv);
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
  CheckStackInputOptions(o.Input);
}

} // namespace confocal

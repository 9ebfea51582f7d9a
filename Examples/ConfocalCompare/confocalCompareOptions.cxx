#include "confocalCompareOptions.h"

#include "confocalCommandLine.h"

namespace confocal
{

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
    [&](const std::string& v) { o.PassBand = ParseInRange(v, "--pass-band", "B", 0, 2, true); });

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
    [&](const std::string& v) { o.Transparency = ParseInRange(v, "--transparency", "t", 0, 1); });
  cli.AddOption("--ambient", "", "I0", "light from behind, eq. 5-6 (normalised, default 0.2)",
    [&](const std::string& v) { o.Background = ParseInRange(v, "--ambient", "I0", 0, 1e6); });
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
    [&](const std::string& v) { o.ActivityRadius = ParseInRange(v, "--radius", "R", 0, 100); });

  cli.AddSection("Shared scene: light, Phong, camera (world coordinates in micrometres)");
  cli.AddOption("--light", "", "X,Y,Z[,I]",
    "the one directional light: direction towards it, intensity I (default 1);\n"
    "default a headlight (from the eye)",
    [&](const std::string& v) { o.Light = ParseLight(v, "--light"); });
  cli.AddOption("--phong", "", "Ia,a,d,s,h",
    "ambient light, ambient, diffuse, specular, shininess of both (default\n"
    "0.2,0.2,0.4,0.4,10: the paper's Fig. 15)",
    [&](const std::string& v) { o.Phong = ParsePhong(v, "--phong", 128); });
  AddCameraOptions(cli, o.Camera);
  cli.AddOption("--size", "", "WxH", "size of each of the four panels (default 320x320)",
    [&](const std::string& v) { o.Size = ParseSize(v, "--size", 64, 4096); });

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

// confocal-view: a small interactive viewer for people without ParaView. A VTK window with the
// trackball camera and vtkConfocalVolumeMapper (the paper's ray caster); keys switch the mode,
// the traversal, the Hanning filter and shading, reset the view and save screenshots.
#include "confocalCommandLine.h"
#include "confocalProgramSupport.h"
#include "confocalStackInput.h"

#include "vtkConfocalThreads.h"
#include "vtkConfocalVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <array>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace
{
confocal::StackInputOptions EuplotesInput()
{
  confocal::StackInputOptions input;
  input.Phantom = "euplotes-2x27";
  return input;
}

struct ViewOptions
{
  confocal::StackInputOptions Input = EuplotesInput(); // files or the phantom
  std::array<int, 2> Size{ { 800, 800 } };
  int Mode = vtkConfocalVolumeMapper::BACK_TO_FRONT;
  int Hanning = 3;
  bool HanningOn = false;
  bool Shade = true;
  std::string Screenshot; ///< save one still frame there and exit (no interaction)
};

const std::vector<std::string> ModeNames = { "fip", "mip", "sip", "aip", "btf", "ftb" };
const char* const TraversalNames[] = { "Bresenham", "exact", "trilinear" };
const char* const FilterNames[] = { " (exact)", " (fast)",
  " (auto: fast, or exact where cheaper)" };

const char* const Keys = "Keys (in the window):\n"
                         "  m  next mode (FIP, MIP, SIP, AIP, BtF, FtB)\n"
                         "  t  next traversal (Bresenham, exact, trilinear)\n"
                         "  h  Hanning filter on/off (n as --hanning)\n"
                         "  f  Hanning filter auto/fast/exact\n"
                         "  s  Phong shading on/off\n"
                         "  +  brighter   -  darker (exposure)\n"
                         "  r  reset the view\n"
                         "  p  save a screenshot (confocal-view-001.png, ...)\n"
                         "  q  quit\n"
                         "Mouse: left turns, middle pans, right or wheel zooms.\n";

ViewOptions Parse(int argc, char* argv[])
{
  ViewOptions o;
  confocal::CommandLine cl("confocal-view", "[INPUT ...] [options]",
    "Shows a confocal stack (a multi-page TIFF, ImageJ hyperstack, OME-TIFF, or a series of\n"
    "single-page files) or, without INPUT, the built-in phantom, volume-rendered with the\n"
    "paper's method in a window that turns with the mouse.");
  confocal::AddStackInputOptions(cl, o.Input);
  cl.AddOption("--size", "", "WxH", "window size in pixels (default 800x800)",
    [&o](const std::string& v) { o.Size = confocal::ParseSize(v, "--size", 16, 8192); });
  cl.AddOption("--mode", "", "MODE", "fip|mip|sip|aip|btf|ftb at start (default btf)",
    [&o](const std::string& v) { o.Mode = confocal::ParseChoice(v, ModeNames, "--mode"); });
  cl.AddOption("--hanning", "", "N", "the Hanning filter's n when on (default 3; 'h' toggles it)",
    [&o](const std::string& v)
    {
      o.Hanning = confocal::ParseInteger(v, "--hanning");
      if (o.Hanning < 1 || o.Hanning > 8)
      {
        throw confocal::UsageError("--hanning: n must be in [1, 8]");
      }
      o.HanningOn = true;
    });
  cl.AddFlag("--no-shade", "", "start without Phong shading", [&o]() { o.Shade = false; });
  cl.AddOption("--screenshot", "", "OUT.png",
    "render one still frame to OUT.png and exit, without interaction",
    [&o](const std::string& v) { o.Screenshot = v; });
  cl.AddFlag("--help", "-h", "print this help",
    [&cl]()
    {
      std::cout << cl.Help(); // (the keys are its epilog)
      std::exit(0);
    });
  cl.SetEpilog(Keys);
  o.Input.Inputs = cl.Parse(argc, argv);
  confocal::CheckStackInputOptions(o.Input);
  return o;
}

/// The viewer's state and its keys.
struct Viewer
{
  vtkRenderWindow* Window = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkConfocalVolumeMapper* Mapper = nullptr;
  vtkVolumeProperty* Property = nullptr;
  int Hanning = 3;
  int Screenshots = 0;

  void Describe() const
  {
    std::cout << "mode " << this->Mapper->GetModeAsString() << ", "
              << TraversalNames[this->Mapper->GetTraversal()] << ", Hanning "
              << (this->Mapper->GetNeighbourhoodSize() > 0
                     ? "n = " + std::to_string(this->Mapper->GetNeighbourhoodSize()) +
                       FilterNames[this->Mapper->GetFilterMethod()]
                     : std::string("off"))
              << ", shading " << (this->Property->GetShade() ? "on" : "off") << ", exposure "
              << this->Mapper->GetEffectiveExposure() << std::endl;
  }

  void Save(const std::string& name) const
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(name.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    std::cout << "saved " << name << std::endl;
  }

  /// True when the key changed something to show.
  bool Key(const std::string& key)
  {
    vtkConfocalVolumeMapper* m = this->Mapper;
    if (key == "m")
    {
      m->SetMode((m->GetMode() + 1) % 6);
    }
    else if (key == "t")
    {
      m->SetTraversal((m->GetTraversal() + 1) % 3);
    }
    else if (key == "h")
    {
      m->SetNeighbourhoodSize(m->GetNeighbourhoodSize() > 0 ? 0 : this->Hanning);
    }
    else if (key == "f")
    {
      m->SetFilterMethod((m->GetFilterMethod() + 2) % 3); // auto, fast, exact, auto, ...
    }
    else if (key == "s")
    {
      this->Property->SetShade(!this->Property->GetShade());
    }
    else if (key == "plus" || key == "equal" || key == "KP_Add")
    {
      m->SetExposure(m->GetEffectiveExposure() * 1.25);
    }
    else if (key == "minus" || key == "KP_Subtract")
    {
      m->SetExposure(m->GetEffectiveExposure() / 1.25);
    }
    else if (key == "r")
    {
      this->Renderer->ResetCamera();
    }
    else if (key == "p")
    {
      char name[64];
      std::snprintf(name, sizeof name, "confocal-view-%03d.png", ++this->Screenshots);
      this->Save(name);
      return false;
    }
    else
    {
      return false;
    }
    this->Describe();
    return true;
  }
};

/// The trackball camera with the viewer's keys instead of the style's own (whose 'p' picks,
/// 'f' flies, 's' and 'w' change the actors' representation); 'q' and 'e' still quit.
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* Target = nullptr;

  void OnKeyPress() override
  {
    const char* sym = this->Interactor->GetKeySym();
    if (sym && this->Target->Key(sym))
    {
      this->Interactor->Render();
    }
  }
  void OnChar() override
  {
    const char key = this->Interactor->GetKeyCode();
    if (key == 'q' || key == 'e')
    {
      this->Superclass::OnChar();
    }
  }
};
vtkStandardNewMacro(ViewerStyle);
} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const ViewOptions o = Parse(argc, argv);
    vtkConfocalThreads::UseParallelBackend();
    vtkNew<confocal::ErrorCollector> errors;
    errors->SetWarningPrefix("confocal-view: warning: ");
    vtkSmartPointer<vtkAlgorithm> source = confocal::MakeStackSource(o.Input);
    errors->Watch(source);
    source->Update();
    errors->Check(confocal::StackInputName(o.Input));
    vtkImageData* volume = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));

    vtkNew<vtkConfocalVolumeMapper> mapper;
    mapper->SetInputData(volume);
    mapper->SetMode(o.Mode);
    mapper->SetNeighbourhoodSize(o.HanningOn ? o.Hanning : 0);
    vtkNew<vtkVolumeProperty> property;
    property->SetShade(o.Shade);
    property->SetAmbient(0.2);
    property->SetDiffuse(0.7);
    property->SetSpecular(0.3);
    property->SetSpecularPower(20.0);
    property->SetIndependentComponents(1);
    vtkNew<vtkVolume> actor;
    actor->SetMapper(mapper);
    actor->SetProperty(property);
    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(actor);
    renderer->SetBackground(0.0, 0.0, 0.0);
    renderer->ResetCamera();
    vtkNew<vtkRenderWindow> window;
    window->SetSize(o.Size[0], o.Size[1]);
    window->SetWindowName("confocal-view");
    window->AddRenderer(renderer);

    Viewer viewer;
    viewer.Window = window;
    viewer.Renderer = renderer;
    viewer.Mapper = mapper;
    viewer.Property = property;
    viewer.Hanning = o.Hanning;
    if (!o.Screenshot.empty())
    {
      window->SetOffScreenRendering(1);
      window->Render();
      viewer.Save(o.Screenshot);
      return 0;
    }

    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<ViewerStyle> style;
    style->Target = &viewer;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(window);
    std::cout << Keys;
    viewer.Describe();
    interactor->Initialize();
    window->Render();
    interactor->Start();
    return 0;
  }
  catch (const confocal::UsageError& e)
  {
    std::cerr << "confocal-view: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "confocal-view: " << e.what() << "\n";
    return 1;
  }
}

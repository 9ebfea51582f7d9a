#include "vtkConfocalVolumeRepresentation.h"

#include "vtkConfocalVolumeMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkConfocalVolumeRepresentation);

vtkConfocalVolumeRepresentation::vtkConfocalVolumeRepresentation()
{
  this->VolumeMapper.TakeReference(vtkConfocalVolumeMapper::New());
}

vtkConfocalVolumeRepresentation::~vtkConfocalVolumeRepresentation() = default;

vtkConfocalVolumeMapper* vtkConfocalVolumeRepresentation::GetConfocalMapper()
{
  return vtkConfocalVolumeMapper::SafeDownCast(this->VolumeMapper);
}

// Each setter passes the value on and marks the representation modified, so that the view
// renders again.
#define confocalForward(Property, Type)                                                            \
  void vtkConfocalVolumeRepresentation::SetConfocal##Property(Type value)                          \
  {                                                                                                \
    this->GetConfocalMapper()->Set##Property(value);                                               \
    this->Modified();                                                                              \
  }
confocalForward(Mode, int);
confocalForward(Traversal, int);
confocalForward(SampleDistance, double);
confocalForward(OpacityModel, int);
confocalForward(Threshold, double);
confocalForward(Transparency, double);
confocalForward(BackgroundIntensity, double);
confocalForward(Exposure, double);
confocalForward(NeighbourhoodSize, int);
confocalForward(ActivityRadius, double);
confocalForward(FilterMethod, int);
confocalForward(MaximumImageSampleDistance, double);
#undef confocalForward

void vtkConfocalVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConfocalMapper:\n";
  this->GetConfocalMapper()->PrintSelf(os, indent.GetNextIndent());
}

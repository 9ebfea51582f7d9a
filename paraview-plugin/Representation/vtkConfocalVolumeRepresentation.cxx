#include "vtkConfocalVolumeRepresentation.h"

#include "vtkConfocalVolumeMapper.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"

vtkStandardNewMacro(vtkConfocalVolumeRepresentation);

vtkConfocalVolumeRepresentation::vtkConfocalVolumeRepresentation()
{
  this->VolumeMapper.TakeReference(vtkConfocalVolumeMapper::New());
}

vtkConfocalVolumeRepresentation::~vtkConfocalVolumeRepresentation() = default;

void vtkConfocalVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const bool chosen = name && name[0];
  this->GetConfocalMapper()->SetUseColorTransferFunction(chosen);
  if (!chosen)
  {
    // (The superclass hid the volume: volume mappers of other kinds need an array.)
    this->VolumeMapper->SetScalarModeToUsePointData();
    this->Actor->SetVisibility(this->GetVisibility());
  }
}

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

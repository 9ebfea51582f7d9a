#include "vtkConfocalPictureRepresentation.h"

#include "vtkConfocalPseudocolorFilter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

vtkStandardNewMacro(vtkConfocalPictureRepresentation);

vtkConfocalPictureRepresentation::vtkConfocalPictureRepresentation()
{
  this->Superclass::SetMapScalars(0);
  this->Superclass::SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, PictureArrayName);
}

vtkConfocalPictureRepresentation::~vtkConfocalPictureRepresentation() = default;

void vtkConfocalPictureRepresentation::SetInputArrayToProcess(
  int idx, int port, int connection, int fieldAssociation, const char*)
{
  this->Superclass::SetInputArrayToProcess(idx, port, connection,
    idx == 0 ? vtkDataObject::FIELD_ASSOCIATION_POINTS : fieldAssociation, PictureArrayName);
}

void vtkConfocalPictureRepresentation::SetMapScalars(int)
{
  this->Superclass::SetMapScalars(0);
}

int vtkConfocalPictureRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  // The slice to draw is ready: add its picture (the channels of the active scalars, windowed
  // and coloured) beside the other arrays.
  vtkImageData* slice = this->SliceData;
  if (slice->GetNumberOfPoints() > 0 && slice->GetPointData()->GetScalars())
  {
    vtkNew<vtkImageData> channels;
    channels->ShallowCopy(slice);
    vtkNew<vtkConfocalPseudocolorFilter> pseudocolor;
    pseudocolor->SetInputData(channels);
    pseudocolor->Update();
    vtkDataArray* rgb = pseudocolor->GetOutput()->GetPointData()->GetScalars();
    if (rgb && rgb->GetNumberOfTuples() == slice->GetNumberOfPoints())
    {
      vtkSmartPointer<vtkDataArray> picture = vtk::TakeSmartPointer(rgb->NewInstance());
      picture->DeepCopy(rgb);
      picture->SetName(PictureArrayName);
      slice->GetPointData()->AddArray(picture);
    }
  }
  return result;
}

void vtkConfocalPictureRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PictureArrayName: " << PictureArrayName << "\n";
}

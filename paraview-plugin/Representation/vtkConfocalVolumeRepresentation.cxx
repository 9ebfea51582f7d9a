#include "vtkConfocalVolumeRepresentation.h"

#include "vtkCommunicator.h"
#include "vtkConfocalVolumeMapper.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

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

int vtkConfocalVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    const int ghosts = this->RequiredGhostLevels();
    for (int k = 0; k < inputVector[0]->GetNumberOfInformationObjects(); ++k)
    {
      inputVector[0]->GetInformationObject(k)->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts);
    }
  }
  return 1;
}

int vtkConfocalVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  vtkConfocalVolumeMapper* mapper = this->GetConfocalMapper();
  const int none[6] = { 0, -1, 0, -1, 0, -1 };
  mapper->SetWholeExtent(none);
  mapper->RemoveWholeValueRanges();
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    // Every rank (this runs on all of them): the channels' ranges over the whole volume, for
    // the mapper's automatic value range (one -low, high MAX reduction).
    constexpr int N = vtkConfocalVolumeMapper::MaximumNumberOfChannels;
    double mine[2 * N], all[2 * N];
    std::fill(mine, mine + 2 * N, -1e300);
    vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
    vtkInformation* chosen = this->GetInputArrayInformation(0);
    if (input && chosen && chosen->Has(vtkDataObject::FIELD_NAME()))
    {
      scalars = input->GetPointData()->GetArray(chosen->Get(vtkDataObject::FIELD_NAME()));
    }
    const int channels = scalars ? std::min(N, scalars->GetNumberOfComponents()) : 0;
    for (int c = 0; c < channels && scalars->GetNumberOfTuples() > 0; ++c)
    {
      double range[2];
      scalars->GetFiniteRange(range, c);
      if (range[0] <= range[1])
      {
        mine[2 * c] = -range[0];
        mine[2 * c + 1] = range[1];
      }
    }
    controller->AllReduce(mine, all, 2 * N, vtkCommunicator::MAX_OP);
    for (int c = 0; c < N; ++c)
    {
      if (-all[2 * c] <= all[2 * c + 1])
      {
        mapper->SetWholeValueRange(c, -all[2 * c], all[2 * c + 1]);
      }
    }
  }
  if (!input || std::equal(this->WholeExtent, this->WholeExtent + 6, input->GetExtent()))
  {
    return result; // the whole volume (or no data here)
  }
  // A piece: with its ghost voxels, and the box of its own voxels for the ordered compositing.
  vtkNew<vtkImageData> piece;
  piece->ShallowCopy(input);
  this->Cache = piece.GetPointer();
  this->VolumeMapper->SetInputData(piece);
  mapper->SetWholeExtent(this->WholeExtent);
  // The cells of the voxels this rank owns (the box it draws) within the whole volume's points'
  // box, which the view's bounds are with one rank: the ranks' boxes abut, their union is the
  // 1-rank bounds (Reset Camera frames the volume alike for any number of ranks).
  double whole[6];
  for (int corner = 0; corner < 8; ++corner)
  {
    double xyz[3];
    input->TransformIndexToPhysicalPoint(this->WholeExtent[(corner & 1) ? 1 : 0],
      this->WholeExtent[(corner & 2) ? 3 : 2], this->WholeExtent[(corner & 4) ? 5 : 4], xyz);
    for (int a = 0; a < 3; ++a)
    {
      whole[2 * a] = corner ? std::min(whole[2 * a], xyz[a]) : xyz[a];
      whole[2 * a + 1] = corner ? std::max(whole[2 * a + 1], xyz[a]) : xyz[a];
    }
  }
  if (!mapper->GetPieceBounds(this->DataBounds))
  {
    vtkMath::UninitializeBounds(this->DataBounds);
    return result;
  }
  for (int a = 0; a < 3; ++a)
  {
    this->DataBounds[2 * a] = std::max(this->DataBounds[2 * a], whole[2 * a]);
    this->DataBounds[2 * a + 1] = std::min(this->DataBounds[2 * a + 1], whole[2 * a + 1]);
  }
  return result;
}

vtkConfocalVolumeMapper* vtkConfocalVolumeRepresentation::GetConfocalMapper()
{
  return vtkConfocalVolumeMapper::SafeDownCast(this->VolumeMapper);
}

int vtkConfocalVolumeRepresentation::RequiredGhostLevels()
{
  return this->GetConfocalMapper()->GetRequiredGhostLevels(this->Property->GetShade(0) != 0);
}

void vtkConfocalVolumeRepresentation::SettingChanged(int ghostLevelsBefore)
{
  if (this->RequiredGhostLevels() != ghostLevelsBefore)
  {
    this->MarkModified();
  }
  else
  {
    this->Modified();
  }
}

void vtkConfocalVolumeRepresentation::SetShade(bool shade)
{
  const int ghosts = this->RequiredGhostLevels();
  this->Superclass::SetShade(shade);
  this->SettingChanged(ghosts);
}

// Each setter passes the value on (see SettingChanged).
#define confocalForward(Property, Type)                                                            \
  void vtkConfocalVolumeRepresentation::SetConfocal##Property(Type value)                          \
  {                                                                                                \
    const int ghosts = this->RequiredGhostLevels();                                                \
    this->GetConfocalMapper()->Set##Property(value);                                               \
    this->SettingChanged(ghosts);                                                                  \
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
confocalForward(FilterUnits, int);
confocalForward(FilterInterpolation, int);
confocalForward(MaximumImageSampleDistance, double);
confocalForward(FilteredVolumeMemoryLimit, double);
#undef confocalForward

void vtkConfocalVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConfocalMapper:\n";
  this->GetConfocalMapper()->PrintSelf(os, indent.GetNextIndent());
}

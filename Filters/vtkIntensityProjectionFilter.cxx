#include "vtkIntensityProjectionFilter.h"

#include "confocalIntensityProjection.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <limits>

vtkStandardNewMacro(vtkIntensityProjectionFilter);

namespace
{
// Runs the kernel for one scalar type, mode and accumulator over all output rows, in parallel.
template <confocal::filters::ProjectionMode Mode, typename T, typename A>
void Project(const T* in, const confocal::filters::ProjectionLayout& layout, double threshold,
  bool fromHighEnd, void* out)
{
  auto* output = static_cast<confocal::filters::ProjectionOutput<T, Mode>*>(out);
  vtkSMPTools::For(0, static_cast<vtkIdType>(layout.OutputHeight()),
    [&](vtkIdType v0, vtkIdType v1)
    {
      confocal::filters::ProjectRows<Mode, T, A>(in, layout, threshold, fromHighEnd, output,
        static_cast<std::size_t>(v0), static_cast<std::size_t>(v1));
    });
}

// Sums take the narrowest integer accumulator they cannot overflow (see SumFitsIn).
template <confocal::filters::ProjectionMode Mode, typename T>
void ProjectSum(const T* in, const confocal::filters::ProjectionLayout& layout, void* out)
{
  using Narrow16 = std::conditional_t<std::is_signed<T>::value, std::int16_t, std::uint16_t>;
  using Narrow32 = std::conditional_t<std::is_signed<T>::value, std::int32_t, std::uint32_t>;
  if (confocal::filters::SumFitsIn<T, Narrow16>(layout.SlabLength()))
  {
    Project<Mode, T, Narrow16>(in, layout, 0.0, false, out);
  }
  else if (confocal::filters::SumFitsIn<T, Narrow32>(layout.SlabLength()))
  {
    Project<Mode, T, Narrow32>(in, layout, 0.0, false, out);
  }
  else
  {
    Project<Mode, T, confocal::filters::ProjectionSum<T>>(in, layout, 0.0, false, out);
  }
}

template <typename T>
void ProjectAny(int mode, const T* in, const confocal::filters::ProjectionLayout& layout,
  double threshold, bool fromHighEnd, void* out)
{
  using confocal::filters::ProjectionMode;
  switch (mode)
  {
    case vtkIntensityProjectionFilter::FIRST:
      Project<ProjectionMode::First, T, T>(in, layout, threshold, fromHighEnd, out);
      break;
    case vtkIntensityProjectionFilter::MAXIMUM:
      Project<ProjectionMode::Maximum, T, T>(in, layout, threshold, fromHighEnd, out);
      break;
    case vtkIntensityProjectionFilter::SUM:
      ProjectSum<ProjectionMode::Sum>(in, layout, out);
      break;
    default:
      ProjectSum<ProjectionMode::Average>(in, layout, out);
      break;
  }
}

int OutputScalarType(int mode, int inputType)
{
  return mode == vtkIntensityProjectionFilter::FIRST ||
      mode == vtkIntensityProjectionFilter::MAXIMUM
    ? inputType
    : VTK_DOUBLE;
}
} // namespace

vtkIntensityProjectionFilter::vtkIntensityProjectionFilter()
{
  this->SlabRange[0] = VTK_INT_MIN;
  this->SlabRange[1] = VTK_INT_MAX;
  // The array to project: the active point scalars unless SetInputArrayToProcess chooses.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

const char* vtkIntensityProjectionFilter::GetModeAsString(int mode)
{
  switch (mode)
  {
    case FIRST:
      return "FIP";
    case MAXIMUM:
      return "MIP";
    case SUM:
      return "SIP";
    case AVERAGE:
      return "AIP";
    default:
      return "unknown";
  }
}

bool vtkIntensityProjectionFilter::ClipSlab(const int wholeExtent[6], int slab[2]) const
{
  slab[0] = std::max(this->SlabRange[0], wholeExtent[2 * this->Axis]);
  slab[1] = std::min(this->SlabRange[1], wholeExtent[2 * this->Axis + 1]);
  return slab[0] <= slab[1];
}

int vtkIntensityProjectionFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    vtkErrorMacro("the input has no extent (did the algorithm before this one fail?)");
    return 0;
  }
  int extent[6];
  double origin[3];
  double spacing[3];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);

  int slab[2];
  if (!this->ClipSlab(extent, slab))
  {
    vtkErrorMacro("slab range [" << this->SlabRange[0] << ", " << this->SlabRange[1]
                                 << "] lies outside the input's extent along axis " << this->Axis);
    return 0;
  }
  origin[this->Axis] += spacing[this->Axis] * 0.5 * (slab[0] + slab[1]);
  extent[2 * this->Axis] = 0;
  extent[2 * this->Axis + 1] = 0;
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);

  int inputType = VTK_DOUBLE;
  int components = 1;
  if (vtkInformation* scalarInfo = this->GetInputArrayFieldInformation(0, inputVector))
  {
    inputType = scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    if (scalarInfo->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      components = scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, OutputScalarType(this->Mode, inputType), components);
  return 1;
}

int vtkIntensityProjectionFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  int wholeExtent[6];
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  int slab[2];
  if (!this->ClipSlab(wholeExtent, slab))
  {
    return 0;
  }
  extent[2 * this->Axis] = slab[0];
  extent[2 * this->Axis + 1] = slab[1];
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

int vtkIntensityProjectionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);

  vtkDataArray* scalars = input ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (!scalars)
  {
    vtkErrorMacro("the input has no point array to project (the active point scalars, or the "
                  "array chosen with SetInputArrayToProcess)");
    return 0;
  }
  if (!scalars->HasStandardMemoryLayout())
  {
    vtkErrorMacro(
      "the input scalars " << scalars->GetClassName() << " are not stored as contiguous tuples");
    return 0;
  }

  int wholeExtent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  int slab[2];
  int inExtent[6];
  input->GetExtent(inExtent);
  if (!this->ClipSlab(wholeExtent, slab) || slab[0] < inExtent[2 * this->Axis] ||
    slab[1] > inExtent[2 * this->Axis + 1])
  {
    vtkErrorMacro("the input does not hold the slab [" << slab[0] << ", " << slab[1] << "]");
    return 0;
  }

  confocal::filters::ProjectionLayout layout;
  for (int a = 0; a < 3; ++a)
  {
    layout.Dimensions[a] = static_cast<std::size_t>(inExtent[2 * a + 1] - inExtent[2 * a] + 1);
  }
  layout.Components = static_cast<std::size_t>(scalars->GetNumberOfComponents());
  layout.Axis = this->Axis;
  layout.SlabBegin = static_cast<std::size_t>(slab[0] - inExtent[2 * this->Axis]);
  layout.SlabEnd = static_cast<std::size_t>(slab[1] - inExtent[2 * this->Axis]);

  int outExtent[6];
  std::copy(inExtent, inExtent + 6, outExtent);
  outExtent[2 * this->Axis] = 0;
  outExtent[2 * this->Axis + 1] = 0;
  output->SetExtent(outExtent);
  output->AllocateScalars(
    OutputScalarType(this->Mode, scalars->GetDataType()), scalars->GetNumberOfComponents());
  vtkDataArray* outScalars = output->GetPointData()->GetScalars();
  outScalars->SetName(vtkConfocalStackMetadata::IntensityArrayName);

  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(ProjectAny(this->Mode, static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      layout, this->Threshold, this->FromHighEnd, outScalars->GetVoidPointer(0)));
    default:
      vtkErrorMacro("unsupported scalar type " << scalars->GetDataTypeAsString());
      output->Initialize();
      return 0;
  }

  // Pass the stack metadata on, and name the channels like the input's.
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
  {
    if (const char* name = scalars->GetComponentName(c))
    {
      outScalars->SetComponentName(c, name);
    }
  }
  return 1;
}

void vtkIntensityProjectionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "Axis: " << this->Axis << "\n";
  os << indent << "SlabRange: " << this->SlabRange[0] << " " << this->SlabRange[1] << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "FromHighEnd: " << (this->FromHighEnd ? "On" : "Off") << "\n";
}

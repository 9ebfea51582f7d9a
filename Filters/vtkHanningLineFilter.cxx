#include "vtkHanningLineFilter.h"

#include "confocalHanningFilter.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkHanningLineFilter);

static_assert(static_cast<int>(confocal::filters::HanningUnits::Physical) ==
      vtkHanningLineFilter::PHYSICAL_UNITS &&
    static_cast<int>(confocal::filters::HanningUnits::Voxel) == vtkHanningLineFilter::VOXEL_UNITS,
  "Units");

namespace
{
/// One thread's workspace, configured on first use.
struct ThreadFilter
{
  confocal::filters::HanningBrickFilter Filter;
  bool Configured = false;
};

/// Filters every brick of a typed volume into a float array of the same layout.
template <typename T>
struct BrickWorker
{
  confocal::filters::HanningSource<T> Source;
  int Channels = 1;
  confocal::filters::HanningValueMap Map;
  const confocal::filters::HanningKernel* Kernel = nullptr;
  int N = 0;
  int Bricks[3] = { 1, 1, 1 };
  float Low = 0.0f, High = 0.0f;
  float* Out = nullptr;
  vtkSMPThreadLocal<ThreadFilter> Filters;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    ThreadFilter& local = this->Filters.Local();
    confocal::filters::HanningBrickFilter& filter = local.Filter;
    if (!local.Configured)
    {
      filter.Configure(this->Source.Dims, this->N);
      local.Configured = true;
    }
    float sums[confocal::filters::HanningBrickVoxels],
      values[confocal::filters::HanningBrickVoxels];
    const int* dims = this->Source.Dims;
    for (vtkIdType brick = begin; brick < end; ++brick)
    {
      const int bx = static_cast<int>(brick % this->Bricks[0]);
      const int by = static_cast<int>((brick / this->Bricks[0]) % this->Bricks[1]);
      const int bz =
        static_cast<int>(brick / (static_cast<vtkIdType>(this->Bricks[0]) * this->Bricks[1]));
      const int origin[3] = { bx * confocal::filters::HanningBrick,
        by * confocal::filters::HanningBrick, bz * confocal::filters::HanningBrick };
      const int b0[3] = { 0, 0, 0 };
      int b1[3];
      for (int a = 0; a < 3; ++a)
      {
        b1[a] = std::min(confocal::filters::HanningBrick, dims[a] - origin[a]);
      }
      filter.WeightSums(*this->Kernel, origin, b0, b1, sums);
      for (int c = 0; c < this->Channels; ++c)
      {
        filter.Values(this->Source, c, this->Map, *this->Kernel, origin, b0, b1, sums, this->Low,
          this->High, values);
        for (int z = 0; z < b1[2]; ++z)
        {
          for (int y = 0; y < b1[1]; ++y)
          {
            const float* v =
              values + (z * confocal::filters::HanningBrick + y) * confocal::filters::HanningBrick;
            float* o = this->Out +
              ((static_cast<std::ptrdiff_t>(origin[2] + z) * dims[1] + origin[1] + y) * dims[0] +
                origin[0]) *
                this->Channels +
              c;
            for (int x = 0; x < b1[0]; ++x)
            {
              o[x * this->Channels] = v[x];
            }
          }
        }
      }
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkHanningLineFilter::vtkHanningLineFilter()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int vtkHanningLineFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int components = 1;
  if (vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
        inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    if (scalarInfo->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      components = scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, components);
  return 1;
}

int vtkHanningLineFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // A voxel's neighbourhood reaches n voxels out: simplest and exact, the whole volume.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

int vtkHanningLineFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  auto fail = [this, output](const char* message)
  {
    vtkErrorMacro("Cannot filter: " << message);
    output->Initialize();
    return 0;
  };
  vtkDataArray* scalars = input ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (!input || input->GetNumberOfPoints() < 1 || !scalars)
  {
    return fail("the input has no voxels or no point scalars");
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints() ||
    !scalars->HasStandardMemoryLayout())
  {
    return fail("the scalars are not one contiguous tuple per point");
  }
  const double* p = this->Direction;
  const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (!std::isfinite(length) || !(length > 0.0))
  {
    return fail("the direction is zero or not finite");
  }
  const double* spacing = input->GetSpacing();
  double unit = std::numeric_limits<double>::infinity();
  double m[3][3];
  const double* direction = input->GetDirectionMatrix()->GetData();
  for (int r = 0; r < 3; ++r)
  {
    if (!std::isfinite(spacing[r]) || spacing[r] == 0.0)
    {
      return fail("the spacing is zero or not finite");
    }
    unit = std::min(unit, std::abs(spacing[r]));
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = direction[3 * r + c] * spacing[c];
    }
  }

  double inverse[3][3];
  vtkMatrix3x3::Invert(&m[0][0], &inverse[0][0]);
  const auto units = static_cast<confocal::filters::HanningUnits>(this->Units);
  const confocal::filters::HanningMetric metric =
    confocal::filters::HanningMetric::Make(units, m, inverse);
  const double radius =
    this->ActivityRadius * (units == confocal::filters::HanningUnits::Voxel ? 1.0 : unit);

  const int n = this->NeighbourhoodSize;
  std::vector<double> window(static_cast<std::size_t>((2 * n + 1) * (2 * n + 1) * (2 * n + 1)));
  confocal::filters::HanningWindow(n, radius, metric, p, window.data());
  confocal::filters::HanningKernel kernel;
  kernel.Build(n, window.data());

  const int channels = scalars->GetNumberOfComponents();
  output->SetExtent(input->GetExtent());
  output->SetDirectionMatrix(input->GetDirectionMatrix()); // not every VTK passes it on
  vtkNew<vtkFloatArray> out;
  out->SetName(
    scalars->GetName() ? scalars->GetName() : vtkConfocalStackMetadata::IntensityArrayName);
  out->SetNumberOfComponents(channels);
  out->SetNumberOfTuples(input->GetNumberOfPoints());
  const bool normalise = this->ValueRange[1] > this->ValueRange[0];
  const float infinity = std::numeric_limits<float>::infinity();

  int dims[3];
  input->GetDimensions(dims);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro({
      BrickWorker<VTK_TT> worker;
      worker.Source.Data = static_cast<const VTK_TT*>(scalars->GetVoidPointer(0));
      std::copy(dims, dims + 3, worker.Source.Dims);
      worker.Source.Inc[0] = channels;
      worker.Source.Inc[1] = static_cast<std::ptrdiff_t>(channels) * dims[0];
      worker.Source.Inc[2] = worker.Source.Inc[1] * dims[1];
      worker.Channels = channels;
      worker.Map = normalise
        ? confocal::filters::HanningValueMap::FromRange(this->ValueRange[0], this->ValueRange[1])
        : confocal::filters::HanningValueMap();
      worker.Low = normalise ? 0.0f : -infinity;
      worker.High = normalise ? 1.0f : infinity;
      worker.Kernel = &kernel;
      worker.N = n;
      vtkIdType bricks = 1;
      for (int a = 0; a < 3; ++a)
      {
        worker.Bricks[a] =
          (dims[a] + confocal::filters::HanningBrick - 1) / confocal::filters::HanningBrick;
        bricks *= worker.Bricks[a];
      }
      worker.Out = out->GetPointer(0);
      vtkSMPTools::For(0, bricks, worker);
    });
    default:
      return fail("the scalar type is not supported");
  }

  vtkConfocalStackMetadata metadata = vtkConfocalStackMetadata::ReadFrom(input, channels);
  metadata.SignificantBits = 0;
  for (int c = 0; c < channels; ++c)
  {
    if (const char* name = scalars->GetComponentName(c))
    {
      metadata.ChannelNames[static_cast<std::size_t>(c)] = name;
    }
  }
  output->GetPointData()->SetScalars(out);
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  metadata.WriteTo(output, out);
  return 1;
}

const char* vtkHanningLineFilter::GetUnitsAsString() const
{
  return this->Units == VOXEL_UNITS ? "Voxel" : "Physical";
}

void vtkHanningLineFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: (" << this->Direction[0] << ", " << this->Direction[1] << ", "
     << this->Direction[2] << ")\n";
  os << indent << "NeighbourhoodSize: " << this->NeighbourhoodSize << "\n";
  os << indent << "ActivityRadius: " << this->ActivityRadius
     << (this->Units == VOXEL_UNITS ? " voxels\n" : " units of the smallest spacing\n");
  os << indent << "Units: " << this->GetUnitsAsString() << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << ", " << this->ValueRange[1]
     << (this->ValueRange[1] > this->ValueRange[0] ? "\n" : " (input units)\n");
}

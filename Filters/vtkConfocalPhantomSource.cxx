#include "vtkConfocalPhantomSource.h"

#include "confocalPhantomModel.h"
#include "vtkConfocalPieces.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkConfocalPhantomSource);

struct vtkConfocalPhantomSource::vtkInternals
{
  std::unique_ptr<confocal::filters::PhantomModel> Model;
  vtkMTimeType ModelTime = 0;
};

// The VTK enums are the kernel's, value for value (Scene and CellArrangement are cast).
using PhantomKernelParameters = confocal::filters::PhantomParameters;
static_assert(vtkConfocalPhantomSource::CELLS == static_cast<int>(PhantomKernelParameters::Cells) &&
    vtkConfocalPhantomSource::SPHERE == static_cast<int>(PhantomKernelParameters::Sphere) &&
    vtkConfocalPhantomSource::CUBE == static_cast<int>(PhantomKernelParameters::Cube),
  "vtkConfocalPhantomSource::SceneKind and PhantomParameters::SceneKind differ");
static_assert(
  vtkConfocalPhantomSource::RANDOM == static_cast<int>(PhantomKernelParameters::Random) &&
    vtkConfocalPhantomSource::PAIR == static_cast<int>(PhantomKernelParameters::Pair),
  "vtkConfocalPhantomSource::ArrangementKind and PhantomParameters::ArrangementKind differ");

namespace
{
int ToVTKType(confocal::filters::PhantomParameters::SampleKind kind)
{
  switch (kind)
  {
    case confocal::filters::PhantomParameters::UInt16:
      return VTK_UNSIGNED_SHORT;
    case confocal::filters::PhantomParameters::Float32:
      return VTK_FLOAT;
    default:
      return VTK_UNSIGNED_CHAR;
  }
}

confocal::filters::PhantomParameters::SampleKind FromVTKType(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_SHORT:
      return confocal::filters::PhantomParameters::UInt16;
    case VTK_FLOAT:
      return confocal::filters::PhantomParameters::Float32;
    default:
      return confocal::filters::PhantomParameters::UInt8;
  }
}

// Block by block of rows; AbortExecute (set by any thread: a GUI, a signal watcher) is seen
// before each fine row of a block (a few ms), so that an abort is quick.
template <typename T>
void Generate(const confocal::filters::PhantomModel& model, const int extent[6], T* out,
  vtkAlgorithm* algorithm)
{
  const int rowsPerBlock = model.SuggestedRowsPerBlock();
  const int rows = extent[3] - extent[2] + 1;
  const vtkIdType blocks = (rows + rowsPerBlock - 1) / rowsPerBlock;
  vtkSMPThreadLocal<confocal::filters::PhantomModel::Workspace> workspaces;
  vtkSMPTools::For(0, blocks, 1,
    [&](vtkIdType first, vtkIdType last)
    {
      confocal::filters::PhantomModel::Workspace& ws = workspaces.Local();
      const auto aborted = [algorithm]() { return algorithm->GetAbortExecute() != 0; };
      for (vtkIdType block = first; block < last; ++block)
      {
        const int firstRow = extent[2] + static_cast<int>(block) * rowsPerBlock;
        const int lastRow = std::min(extent[3], firstRow + rowsPerBlock - 1);
        if (!model.GenerateRows(extent, firstRow, lastRow, out, ws, aborted))
        {
          return;
        }
      }
    });
}
} // namespace

//------------------------------------------------------------------------------------------------
vtkConfocalPhantomSource::vtkConfocalPhantomSource()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
  this->SetPreset("paramecium-18"); // sets every parameter
}

vtkConfocalPhantomSource::~vtkConfocalPhantomSource()
{
  delete[] this->Preset;
  delete this->Internals;
}

//------------------------------------------------------------------------------------------------
int vtkConfocalPhantomSource::GetNumberOfPresets()
{
  return static_cast<int>(confocal::filters::PhantomPresetNames().size());
}

const char* vtkConfocalPhantomSource::GetPresetName(int index)
{
  const std::vector<std::string>& names = confocal::filters::PhantomPresetNames();
  return index >= 0 && index < static_cast<int>(names.size())
    ? names[static_cast<size_t>(index)].c_str()
    : nullptr;
}

void vtkConfocalPhantomSource::SetPreset(const char* name)
{
  confocal::filters::PhantomParameters parameters;
  if (!name || !confocal::filters::ApplyPhantomPreset(name, parameters))
  {
    std::string known;
    for (const std::string& preset : confocal::filters::PhantomPresetNames())
    {
      known += (known.empty() ? "" : ", ") + preset;
    }
    vtkErrorMacro("Unknown phantom preset \"" << (name ? name : "(null)") << "\"; presets are "
                                              << known << ".");
    return;
  }
  this->SetParameters(parameters);
  delete[] this->Preset;
  this->Preset = new char[std::strlen(name) + 1];
  std::strcpy(this->Preset, name);
  this->Modified();
}

//------------------------------------------------------------------------------------------------
void vtkConfocalPhantomSource::SetOutputScalarType(int type)
{
  if (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT && type != VTK_FLOAT)
  {
    vtkErrorMacro("Output scalar type " << type << " is not supported: use VTK_UNSIGNED_CHAR ("
                                        << VTK_UNSIGNED_CHAR << "), VTK_UNSIGNED_SHORT ("
                                        << VTK_UNSIGNED_SHORT << ") or VTK_FLOAT (" << VTK_FLOAT
                                        << ").");
    return;
  }
  if (this->OutputScalarType != type)
  {
    this->OutputScalarType = type;
    this->Modified();
  }
}

void vtkConfocalPhantomSource::SetOutputScalarTypeToUnsignedChar()
{
  this->SetOutputScalarType(VTK_UNSIGNED_CHAR);
}

void vtkConfocalPhantomSource::SetOutputScalarTypeToUnsignedShort()
{
  this->SetOutputScalarType(VTK_UNSIGNED_SHORT);
}

void vtkConfocalPhantomSource::SetOutputScalarTypeToFloat()
{
  this->SetOutputScalarType(VTK_FLOAT);
}

//------------------------------------------------------------------------------------------------
confocal::filters::PhantomParameters vtkConfocalPhantomSource::GetParameters() const
{
  confocal::filters::PhantomParameters p;
  for (int a = 0; a < 3; ++a)
  {
    const size_t i = static_cast<size_t>(a);
    p.Dimensions[i] = this->Dimensions[a];
    p.Spacing[i] = this->Spacing[a];
    p.Origin[i] = this->Origin[a];
    p.CellSemiAxesMinimum[i] = this->CellSemiAxesMinimum[a];
    p.CellSemiAxesMaximum[i] = this->CellSemiAxesMaximum[a];
    p.Subsamples[i] = this->Subsamples[a];
  }
  p.NumberOfChannels = this->NumberOfChannels;
  p.SampleType = FromVTKType(this->OutputScalarType);
  p.Scene = static_cast<confocal::filters::PhantomParameters::SceneKind>(this->Scene);
  p.NumberOfCells = this->NumberOfCells;
  p.Arrangement =
    static_cast<confocal::filters::PhantomParameters::ArrangementKind>(this->CellArrangement);
  p.MaximumTilt = this->MaximumTilt;
  p.MaximumOverlap = this->MaximumOverlap;
  p.MembraneThickness = this->MembraneThickness;
  p.VacuolesPerCell = this->VacuolesPerCell;
  p.FilamentsPerCell = this->FilamentsPerCell;
  p.FilamentRadius = this->FilamentRadius;
  p.PsfSigmaXY = this->PsfSigmaXY;
  p.PsfSigmaZ = this->PsfSigmaZ;
  p.Background = this->Background;
  p.Signal = this->Signal;
  p.SNR = this->SNR;
  p.ReadNoise = this->ReadNoise;
  p.Noise = this->Noise != 0;
  p.Seed = static_cast<std::uint64_t>(this->Seed);
  p.NoiseRealization = static_cast<std::uint64_t>(this->NoiseRealization);
  return p;
}

void vtkConfocalPhantomSource::SetParameters(const confocal::filters::PhantomParameters& p)
{
  for (int a = 0; a < 3; ++a)
  {
    const size_t i = static_cast<size_t>(a);
    this->Dimensions[a] = p.Dimensions[i];
    this->Spacing[a] = p.Spacing[i];
    this->Origin[a] = p.Origin[i];
    this->CellSemiAxesMinimum[a] = p.CellSemiAxesMinimum[i];
    this->CellSemiAxesMaximum[a] = p.CellSemiAxesMaximum[i];
    this->Subsamples[a] = p.Subsamples[i];
  }
  this->NumberOfChannels = p.NumberOfChannels;
  this->OutputScalarType = ToVTKType(p.SampleType);
  this->Scene = p.Scene;
  this->NumberOfCells = p.NumberOfCells;
  this->CellArrangement = p.Arrangement;
  this->MaximumTilt = p.MaximumTilt;
  this->MaximumOverlap = p.MaximumOverlap;
  this->MembraneThickness = p.MembraneThickness;
  this->VacuolesPerCell = p.VacuolesPerCell;
  this->FilamentsPerCell = p.FilamentsPerCell;
  this->FilamentRadius = p.FilamentRadius;
  this->PsfSigmaXY = p.PsfSigmaXY;
  this->PsfSigmaZ = p.PsfSigmaZ;
  this->Background = p.Background;
  this->Signal = p.Signal;
  this->SNR = p.SNR;
  this->ReadNoise = p.ReadNoise;
  this->Noise = p.Noise ? 1 : 0;
  this->Seed = static_cast<int>(std::min<std::uint64_t>(p.Seed, VTK_INT_MAX));
  this->NoiseRealization =
    static_cast<int>(std::min<std::uint64_t>(p.NoiseRealization, VTK_INT_MAX));
  this->Modified();
}

//------------------------------------------------------------------------------------------------
const confocal::filters::PhantomModel* vtkConfocalPhantomSource::GetModel()
{
  // The scene depends on the parameters only: rebuild it when this object was modified.
  if (!this->Internals->Model || this->Internals->ModelTime != this->GetMTime())
  {
    const confocal::filters::PhantomParameters parameters = this->GetParameters();
    const std::string error = confocal::filters::ValidatePhantomParameters(parameters);
    this->Internals->ModelTime = this->GetMTime();
    if (!error.empty())
    {
      vtkErrorMacro("Invalid phantom parameters: " << error << ".");
      this->Internals->Model.reset();
      return nullptr;
    }
    this->Internals->Model = std::make_unique<confocal::filters::PhantomModel>(parameters);
  }
  return this->Internals->Model.get();
}

int vtkConfocalPhantomSource::GetNumberOfGeneratedCells()
{
  const confocal::filters::PhantomModel* model = this->GetModel();
  return model ? static_cast<int>(model->GetCells().size()) : 0;
}

bool vtkConfocalPhantomSource::GetCellEllipsoid(
  int cell, double center[3], double semiAxes[3], double rotation[9])
{
  const confocal::filters::PhantomModel* model = this->GetModel();
  if (!model || cell < 0 || cell >= static_cast<int>(model->GetCells().size()))
  {
    return false;
  }
  const confocal::filters::Shape& body = model->GetCells()[static_cast<size_t>(cell)].Body;
  std::copy(body.GetCenter().begin(), body.GetCenter().end(), center);
  std::copy(body.GetHalfSize().begin(), body.GetHalfSize().end(), semiAxes);
  std::copy(body.GetRotation().begin(), body.GetRotation().end(), rotation);
  return true;
}

double vtkConfocalPhantomSource::EvaluateSignedDistance(double x, double y, double z)
{
  const confocal::filters::PhantomModel* model = this->GetModel();
  return model ? model->SignedDistance({ x, y, z }) : 0.0;
}

double vtkConfocalPhantomSource::EvaluateCleanIntensity(int channel, double x, double y, double z)
{
  const confocal::filters::PhantomModel* model = this->GetModel();
  if (!model || channel < 0 || channel >= this->NumberOfChannels)
  {
    return 0.0;
  }
  return model->CleanIntensity(channel, { x, y, z });
}

double vtkConfocalPhantomSource::GetNoiseGain()
{
  const confocal::filters::PhantomModel* model = this->GetModel();
  return model ? model->GetGain() : 0.0;
}

//------------------------------------------------------------------------------------------------
int vtkConfocalPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const std::string error = confocal::filters::ValidatePhantomParameters(this->GetParameters());
  if (!error.empty())
  {
    vtkErrorMacro("Invalid phantom parameters: " << error << ".");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int wholeExtent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  // Any sub-extent, and pieces as z slabs like the stack reader's (vtkConfocalPieces).
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, this->OutputScalarType, this->NumberOfChannels);
  return 1;
}

int vtkConfocalPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const confocal::filters::PhantomModel* model = this->GetModel();
  if (!output || !model)
  {
    return 0;
  }
  const vtkConfocalPieces::Extents piece = vtkConfocalPieces::Requested(outInfo);
  int extent[6];
  std::copy(piece.WithGhosts, piece.WithGhosts + 6, extent);
  output->SetExtent(extent);
  output->SetSpacing(this->Spacing);
  output->SetOrigin(this->Origin);

  const vtkIdType voxels = static_cast<vtkIdType>(std::max(0, extent[1] - extent[0] + 1)) *
    std::max(0, extent[3] - extent[2] + 1) * std::max(0, extent[5] - extent[4] + 1);
  vtkSmartPointer<vtkDataArray> scalars =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(this->OutputScalarType));
  scalars->SetName(vtkConfocalStackMetadata::IntensityArrayName);
  scalars->SetNumberOfComponents(this->NumberOfChannels);
  scalars->SetNumberOfTuples(voxels);
  if (scalars->GetNumberOfTuples() != voxels)
  {
    vtkErrorMacro("Cannot allocate " << voxels << " voxels of " << this->NumberOfChannels
                                     << " channel(s) for the phantom.");
    return 0;
  }
  output->GetPointData()->SetScalars(scalars);

  vtkConfocalStackMetadata metadata;
  metadata.ChannelNames = confocal::filters::PhantomModel::ChannelNames(this->NumberOfChannels);
  metadata.SpacingUnit = "um";
  metadata.SignificantBits = this->OutputScalarType == VTK_UNSIGNED_CHAR
    ? 8
    : (this->OutputScalarType == VTK_UNSIGNED_SHORT ? 16 : 0);
  metadata.WriteTo(output, scalars);

  if (voxels == 0)
  {
    return 1;
  }
  void* pointer = scalars->GetVoidPointer(0);
  switch (this->OutputScalarType)
  {
    case VTK_UNSIGNED_CHAR:
      Generate(*model, extent, static_cast<unsigned char*>(pointer), this);
      break;
    case VTK_UNSIGNED_SHORT:
      Generate(*model, extent, static_cast<unsigned short*>(pointer), this);
      break;
    default:
      Generate(*model, extent, static_cast<float*>(pointer), this);
      break;
  }
  if (this->GetAbortExecute())
  {
    output->Initialize(); // no half-generated volume downstream
    return 0;
  }
  vtkConfocalPieces::MarkGhosts(output, piece);
  return 1;
}

//------------------------------------------------------------------------------------------------
void vtkConfocalPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto vec = [&os](const char* name, const auto* v, const char* unit)
  { os << name << ": (" << v[0] << ", " << v[1] << ", " << v[2] << ")" << unit << "\n"; };
  os << indent << "Preset: " << (this->Preset ? this->Preset : "(none)") << "\n";
  os << indent;
  vec("Dimensions", this->Dimensions, "");
  os << indent;
  vec("Spacing", this->Spacing, " um");
  os << indent;
  vec("Origin", this->Origin, " um");
  os << indent << "NumberOfChannels: " << this->NumberOfChannels << "\n";
  os << indent << "OutputScalarType: " << vtkImageScalarTypeNameMacro(this->OutputScalarType)
     << "\n";
  os << indent
     << "Scene: " << (this->Scene == CELLS ? "cells" : (this->Scene == SPHERE ? "sphere" : "cube"))
     << "\n";
  os << indent << "NumberOfCells: " << this->NumberOfCells << "\n";
  os << indent << "CellArrangement: " << (this->CellArrangement == PAIR ? "pair" : "random")
     << "\n";
  os << indent;
  vec("CellSemiAxesMinimum", this->CellSemiAxesMinimum, " um");
  os << indent;
  vec("CellSemiAxesMaximum", this->CellSemiAxesMaximum, " um");
  os << indent << "MaximumTilt: " << this->MaximumTilt << " deg\n";
  os << indent << "MaximumOverlap: " << this->MaximumOverlap << "\n";
  os << indent << "MembraneThickness: " << this->MembraneThickness << " um\n";
  os << indent << "VacuolesPerCell: " << this->VacuolesPerCell << "\n";
  os << indent << "FilamentsPerCell: " << this->FilamentsPerCell << "\n";
  os << indent << "FilamentRadius: " << this->FilamentRadius << " um\n";
  os << indent << "PsfSigmaXY: " << this->PsfSigmaXY << " um\n";
  os << indent << "PsfSigmaZ: " << this->PsfSigmaZ << " um\n";
  os << indent;
  vec("Subsamples", this->Subsamples, "");
  os << indent << "Background: " << this->Background << " counts\n";
  os << indent << "Signal: " << this->Signal << " counts\n";
  os << indent << "SNR: " << this->SNR << "\n";
  os << indent << "ReadNoise: " << this->ReadNoise << " counts\n";
  os << indent << "Noise: " << (this->Noise ? "On" : "Off") << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "NoiseRealization: " << this->NoiseRealization << "\n";
}

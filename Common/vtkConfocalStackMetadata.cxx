#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>

void vtkConfocalStackMetadata::WriteTo(vtkDataObject* data, vtkDataArray* scalars) const
{
  vtkFieldData* fieldData = data->GetFieldData();

  vtkNew<vtkStringArray> names;
  names->SetName(ChannelNamesArrayName);
  for (const std::string& name : this->ChannelNames)
  {
    names->InsertNextValue(name);
  }
  fieldData->AddArray(names);

  vtkNew<vtkStringArray> unit;
  unit->SetName(SpacingUnitArrayName);
  unit->InsertNextValue(this->SpacingUnit);
  fieldData->AddArray(unit);

  vtkNew<vtkIntArray> bits;
  bits->SetName(SignificantBitsArrayName);
  bits->InsertNextValue(this->SignificantBits);
  fieldData->AddArray(bits);

  if (scalars)
  {
    const int n =
      std::min(scalars->GetNumberOfComponents(), static_cast<int>(this->ChannelNames.size()));
    for (int c = 0; c < n; ++c)
    {
      scalars->SetComponentName(c, this->ChannelNames[static_cast<size_t>(c)].c_str());
    }
  }
}

vtkConfocalStackMetadata vtkConfocalStackMetadata::ReadFrom(
  vtkDataObject* data, int numberOfChannels)
{
  vtkConfocalStackMetadata metadata;
  vtkFieldData* fieldData = data ? data->GetFieldData() : nullptr;
  auto* names = fieldData
    ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray(ChannelNamesArrayName))
    : nullptr;
  for (int c = 0; c < numberOfChannels; ++c)
  {
    if (names && c < names->GetNumberOfValues())
    {
      metadata.ChannelNames.push_back(names->GetValue(c));
    }
    else
    {
      metadata.ChannelNames.push_back("channel " + std::to_string(c));
    }
  }
  if (auto* unit = fieldData
      ? vtkStringArray::SafeDownCast(fieldData->GetAbstractArray(SpacingUnitArrayName))
      : nullptr)
  {
    if (unit->GetNumberOfValues() > 0)
    {
      metadata.SpacingUnit = unit->GetValue(0);
    }
  }
  if (auto* bits = fieldData
      ? vtkIntArray::SafeDownCast(fieldData->GetAbstractArray(SignificantBitsArrayName))
      : nullptr)
  {
    if (bits->GetNumberOfTuples() > 0)
    {
      metadata.SignificantBits = bits->GetValue(0);
    }
  }
  return metadata;
}

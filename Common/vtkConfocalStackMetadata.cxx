#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

std::vector<std::array<double, 3>> vtkConfocalStackMetadata::ChannelColorsFor(
  vtkDataObject* data, int numberOfComponents)
{
  vtkFieldData* fieldData = data ? data->GetFieldData() : nullptr;
  vtkAbstractArray* given =
    fieldData ? fieldData->GetAbstractArray(ChannelColorsArrayName) : nullptr;
  if (given && given->GetNumberOfTuples() == numberOfComponents)
  {
    return ReadFrom(data, numberOfComponents).ChannelColors;
  }
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  return std::vector<std::array<double, 3>>(
    static_cast<std::size_t>(std::max(0, numberOfComponents)), { none, none, none });
}

bool vtkConfocalStackMetadata::HasChannelColor(int c) const
{
  return c >= 0 && c < static_cast<int>(this->ChannelColors.size()) &&
    !std::isnan(this->ChannelColors[static_cast<std::size_t>(c)][0]);
}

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

  bool coloured = false;
  for (int c = 0; c < static_cast<int>(this->ChannelColors.size()); ++c)
  {
    coloured = coloured || this->HasChannelColor(c);
  }
  if (coloured)
  {
    vtkNew<vtkDoubleArray> colors;
    colors->SetName(ChannelColorsArrayName);
    colors->SetNumberOfComponents(3);
    for (const auto& rgb : this->ChannelColors)
    {
      colors->InsertNextTuple(rgb.data());
    }
    fieldData->AddArray(colors);
  }
  else
  {
    fieldData->RemoveArray(ChannelColorsArrayName);
  }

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
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  metadata.ChannelColors.assign(static_cast<std::size_t>(std::max(0, numberOfChannels)),
    std::array<double, 3>{ none, none, none });
  auto* colors = fieldData
    ? vtkDoubleArray::SafeDownCast(fieldData->GetAbstractArray(ChannelColorsArrayName))
    : nullptr;
  if (colors && colors->GetNumberOfComponents() == 3)
  {
    for (int c = 0; c < numberOfChannels && c < colors->GetNumberOfTuples(); ++c)
    {
      colors->GetTypedTuple(c, metadata.ChannelColors[static_cast<std::size_t>(c)].data());
    }
  }
  return metadata;
}

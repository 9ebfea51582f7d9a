#include "vtkConfocalPseudocolorFilter.h"

#include "confocalPseudocolor.h"
#include "vtkConfocalStackMetadata.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkConfocalPseudocolorFilter);

vtkConfocalPseudocolorFilter::vtkConfocalPseudocolorFilter()
{
  // The array to colour: the active point scalars unless SetInputArrayToProcess chooses.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkConfocalPseudocolorFilter::ChannelStyle& vtkConfocalPseudocolorFilter::Style(int channel)
{
  if (channel >= static_cast<int>(this->Styles.size()))
  {
    this->Styles.resize(static_cast<size_t>(channel) + 1);
  }
  return this->Styles[static_cast<size_t>(channel)];
}

void vtkConfocalPseudocolorFilter::SetChannelColor(int channel, double r, double g, double b)
{
  if (channel < 0)
  {
    vtkErrorMacro("channel " << channel << " does not exist");
    return;
  }
  ChannelStyle& style = this->Style(channel);
  style.HasColor = true;
  style.Color = { static_cast<float>(r), static_cast<float>(g), static_cast<float>(b) };
  this->Modified();
}

void vtkConfocalPseudocolorFilter::RemoveAllChannelColors()
{
  for (ChannelStyle& style : this->Styles)
  {
    style.HasColor = false;
  }
  this->Modified();
}

void vtkConfocalPseudocolorFilter::SetChannelVisibility(int channel, bool visible)
{
  if (channel < 0)
  {
    vtkErrorMacro("channel " << channel << " does not exist");
    return;
  }
  this->Style(channel).Visible = visible;
  this->Modified();
}

bool vtkConfocalPseudocolorFilter::GetChannelVisibility(int channel) const
{
  return channel >= static_cast<int>(this->Styles.size()) ||
    this->Styles[static_cast<size_t>(channel)].Visible;
}

void vtkConfocalPseudocolorFilter::SetChannelWindow(int channel, double low, double high)
{
  if (channel < 0)
  {
    vtkErrorMacro("channel " << channel << " does not exist");
    return;
  }
  ChannelStyle& style = this->Style(channel);
  style.HasWindow = true;
  style.Window = { low, high };
  this->Modified();
}

void vtkConfocalPseudocolorFilter::RemoveAllChannelWindows()
{
  for (ChannelStyle& style : this->Styles)
  {
    style.HasWindow = false;
  }
  this->Modified();
}

std::array<double, 2> vtkConfocalPseudocolorFilter::GetUsedWindow(int channel) const
{
  if (channel < 0 || channel >= static_cast<int>(this->UsedWindows.size()))
  {
    return { 0, 0 };
  }
  return this->UsedWindows[static_cast<size_t>(channel)];
}

int vtkConfocalPseudocolorFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 3);
  return 1;
}

int vtkConfocalPseudocolorFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataArray* scalars = input ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (!scalars)
  {
    vtkErrorMacro("the input has no point array to colour (the active point scalars, or the "
                  "array chosen with SetInputArrayToProcess)");
    return 0;
  }
  const int channels = scalars->GetNumberOfComponents();
  const vtkIdType points = scalars->GetNumberOfTuples();

  // Channel values as float, one contiguous run per channel (the picture is small: a 2D image).
  std::vector<std::vector<float>> values(static_cast<size_t>(channels));
  for (int c = 0; c < channels; ++c)
  {
    values[static_cast<size_t>(c)].resize(static_cast<size_t>(points));
    float* v = values[static_cast<size_t>(c)].data();
    vtkSMPTools::For(0, points,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          v[i] = static_cast<float>(scalars->GetComponent(i, c));
        }
      });
  }

  const std::vector<confocal::rendering::Rgb> defaults =
    confocal::rendering::DefaultChannelColors(channels);
  // The colours the stack's file gives its channels (field data "ChannelColors", written by the
  // reader: a palette's or LUT's brightest entry, LSM or OME colours; NaN for none), used only
  // when that array has one colour per component of the array coloured (else its channels are
  // not these components).
  const std::vector<std::array<double, 3>> stack =
    vtkConfocalStackMetadata::ChannelColorsFor(input, channels);
  std::vector<confocal::rendering::Rgb> colours(static_cast<size_t>(channels));
  std::vector<confocal::rendering::Window> windows(static_cast<size_t>(channels));
  this->UsedWindows.assign(static_cast<size_t>(channels), { 0, 0 });
  for (int c = 0; c < channels; ++c)
  {
    const size_t k = static_cast<size_t>(c);
    const ChannelStyle style =
      c < static_cast<int>(this->Styles.size()) ? this->Styles[k] : ChannelStyle();
    confocal::rendering::Rgb colour = defaults[k];
    if (style.HasColor)
    {
      colour = style.Color;
    }
    else if (!std::isnan(stack[k][0]))
    {
      const std::array<double, 3>& rgb = stack[k];
      colour = { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
        static_cast<float>(rgb[2]) };
    }
    colours[k] = style.Visible ? colour : confocal::rendering::Rgb{ 0, 0, 0 };
    if (this->AutoWindow)
    {
      windows[k] =
        confocal::rendering::PercentileWindow(values[k], this->LowPercentile, this->HighPercentile);
    }
    else if (style.HasWindow)
    {
      windows[k] = confocal::rendering::Window{ style.Window[0], style.Window[1] };
    }
    else
    {
      windows[k] = confocal::rendering::PercentileWindow(values[k], 0.0, 100.0);
    }
    this->UsedWindows[k] = { windows[k].Low, windows[k].High };
  }

  output->SetExtent(input->GetExtent());
  output->AllocateScalars(VTK_FLOAT, 3);
  vtkDataArray* rgbArray = output->GetPointData()->GetScalars();
  rgbArray->SetName("RGB");
  float* rgb = static_cast<float*>(rgbArray->GetVoidPointer(0));
  vtkSMPTools::For(0, points,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<float> windowed(static_cast<size_t>(channels));
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < channels; ++c)
        {
          const size_t k = static_cast<size_t>(c);
          windowed[k] = windows[k](static_cast<double>(values[k][static_cast<size_t>(i)]));
        }
        const confocal::rendering::Rgb mixed =
          confocal::rendering::MixChannels(windowed.data(), colours.data(), channels);
        for (int j = 0; j < 3; ++j)
        {
          rgb[3 * i + j] = std::min(mixed[static_cast<size_t>(j)], 1.0f);
        }
      }
    });
  return 1;
}

void vtkConfocalPseudocolorFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoWindow: " << (this->AutoWindow ? "On" : "Off") << "\n";
  os << indent << "LowPercentile: " << this->LowPercentile << "\n";
  os << indent << "HighPercentile: " << this->HighPercentile << "\n";
  for (size_t c = 0; c < this->Styles.size(); ++c)
  {
    const ChannelStyle& style = this->Styles[c];
    os << indent << "Channel " << c << ": visible " << style.Visible;
    if (style.HasColor)
    {
      os << ", colour " << style.Color[0] << " " << style.Color[1] << " " << style.Color[2];
    }
    if (style.HasWindow)
    {
      os << ", window " << style.Window[0] << " " << style.Window[1];
    }
    os << "\n";
  }
}

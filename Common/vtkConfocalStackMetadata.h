/**
 * @class vtkConfocalStackMetadata
 * @brief What a confocal stack carries besides its voxels, and where it lives in a vtkImageData.
 *
 * Every producer of stacks in ConfocalDVR (the TIFF reader, the phantom source) writes the same
 * layout, and every consumer reads it back with ReadFrom():
 * - the voxels are the point scalars, named IntensityArrayName ("Intensity"), one component per
 *   channel (channels are never slices);
 * - each component is named after its channel (vtkDataArray component names) and the field data
 *   holds the same names as a vtkStringArray "ChannelNames";
 * - the image spacing is in micrometres when the file is calibrated; the field data string
 *   "SpacingUnit" says which ("um", or "pixel" for an uncalibrated stack);
 * - "SignificantBits" (field data, one integer) is the number of bits that carry data, e.g. 12
 *   for 12-bit camera data stored in 16-bit samples; 0 when unknown;
 * - "ChannelColors" (field data, 3 components, one tuple per channel, RGB in [0, 1]) is the colour
 *   each channel was shown in where the file says (an ImageJ LUT, a palette, LSM ChannelColors,
 *   OME Channel Color); NaN where it does not. Written only when some channel has a colour.
 */
#ifndef vtkConfocalStackMetadata_h
#define vtkConfocalStackMetadata_h

#include "ConfocalDVRCommonModule.h" // for export macro

#include <array>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;

class CONFOCALDVRCOMMON_EXPORT vtkConfocalStackMetadata
{
public:
  /// Name of the point-data array that holds the intensities.
  static constexpr const char* IntensityArrayName = "Intensity";
  static constexpr const char* ChannelNamesArrayName = "ChannelNames";
  static constexpr const char* SpacingUnitArrayName = "SpacingUnit";
  static constexpr const char* SignificantBitsArrayName = "SignificantBits";
  static constexpr const char* ChannelColorsArrayName = "ChannelColors";

  std::vector<std::string> ChannelNames;
  std::string SpacingUnit = "pixel";
  int SignificantBits = 0;
  /// One per channel (or empty: none has one); NaN in all three where a channel has none.
  std::vector<std::array<double, 3>> ChannelColors;

  /// Whether channel `c` has a colour.
  bool HasChannelColor(int c) const;

  /// Writes the channel names, unit, bit depth and colours (when some channel has one; else an
  /// earlier "ChannelColors" is removed) into the field data of `data`, and names the
  /// components of `scalars` (if given) after the channels.
  void WriteTo(vtkDataObject* data, vtkDataArray* scalars = nullptr) const;

  /// Reads what WriteTo() stored. Missing entries keep their defaults; channels without a stored
  /// name are called "channel 0", "channel 1", ...; ChannelColors has one entry per channel.
  static vtkConfocalStackMetadata ReadFrom(vtkDataObject* data, int numberOfChannels);

  /// The colours of an array of `numberOfComponents` channels drawn from `data` (one per
  /// component, NaN where none): ReadFrom's when "ChannelColors" has one tuple per component,
  /// else none (the array is not the stack's channels, e.g. one extracted component).
  static std::vector<std::array<double, 3>> ChannelColorsFor(
    vtkDataObject* data, int numberOfComponents);
};

#endif

/**
 * @class vtkConfocalPseudocolorFilter
 * @brief Channels to an RGB picture: each channel windowed, then mixed in its own colour.
 *
 * Confocal channels are shown in pseudocolour (the paper's Fig. 4 and 12: nucleus red, other
 * structures green). For every point, channel c's value is mapped through its window
 * [low_c, high_c] to [0, 1], multiplied by its colour, and the colours of the visible channels
 * are added; the sum is clamped to [0, 1]. The output has the input's geometry and one point
 * array "RGB" (float, 3 components, linear) as its scalars.
 *
 * Windows are automatic by default: per channel, from the LowPercentile-th to the
 * HighPercentile-th percentile of the channel's finite values (0.1 and 99.9 by default), so
 * that background and the brightest outliers do not set the contrast. SetChannelWindow fixes a
 * channel's window; SetAutoWindow(false) then uses the fixed windows (channels without one use
 * the data's min–max). A channel's colour is the one SetChannelColor gave it; else the colour
 * its file gives it, when the input's field data carries them (vtkConfocalStackMetadata's
 * "ChannelColors", one tuple per component of the array coloured, as vtkConfocalStackReader
 * writes it: a non-grey palette's or ImageJ LUT's brightest entry, an LSM or OME colour); else,
 * for a channel without one (NaN there, or no such array), its default of
 * confocal::rendering::DefaultChannelColors (grey for one channel, red/green for two,
 * red/green/blue for three), as confocal-render's --colors auto does.
 */
#ifndef vtkConfocalPseudocolorFilter_h
#define vtkConfocalPseudocolorFilter_h

#include "ConfocalDVRRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class CONFOCALDVRRENDERING_EXPORT vtkConfocalPseudocolorFilter : public vtkImageAlgorithm
{
public:
  static vtkConfocalPseudocolorFilter* New();
  vtkTypeMacro(vtkConfocalPseudocolorFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The colour (linear RGB in [0, 1]) of channel c; channels without one use the input's
  /// "ChannelColors", else the defaults.
  void SetChannelColor(int channel, double r, double g, double b);
  void RemoveAllChannelColors();
  ///@}

  ///@{
  /// Whether channel c is shown (default: all channels).
  void SetChannelVisibility(int channel, bool visible);
  bool GetChannelVisibility(int channel) const;
  ///@}

  ///@{
  /// A fixed window for channel c, in data units; used when AutoWindow is off.
  void SetChannelWindow(int channel, double low, double high);
  void RemoveAllChannelWindows();
  ///@}

  ///@{
  /// Automatic windows from percentiles of each channel (default on).
  vtkSetMacro(AutoWindow, vtkTypeBool);
  vtkGetMacro(AutoWindow, vtkTypeBool);
  vtkBooleanMacro(AutoWindow, vtkTypeBool);
  ///@}

  ///@{
  /// The percentiles (0–100) of the automatic window (defaults 0.1 and 99.9).
  vtkSetClampMacro(LowPercentile, double, 0.0, 100.0);
  vtkGetMacro(LowPercentile, double);
  vtkSetClampMacro(HighPercentile, double, 0.0, 100.0);
  vtkGetMacro(HighPercentile, double);
  ///@}

  /// The window used for channel c by the last execution (low, high).
  std::array<double, 2> GetUsedWindow(int channel) const;

protected:
  vtkConfocalPseudocolorFilter();
  ~vtkConfocalPseudocolorFilter() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool AutoWindow = true;
  double LowPercentile = 0.1;
  double HighPercentile = 99.9;

private:
  vtkConfocalPseudocolorFilter(const vtkConfocalPseudocolorFilter&) = delete;
  void operator=(const vtkConfocalPseudocolorFilter&) = delete;

  struct ChannelStyle
  {
    bool HasColor = false;
    std::array<float, 3> Color{ { 1, 1, 1 } };
    bool Visible = true;
    bool HasWindow = false;
    std::array<double, 2> Window{ { 0, 1 } };
  };
  ChannelStyle& Style(int channel);
  std::vector<ChannelStyle> Styles;
  std::vector<std::array<double, 2>> UsedWindows;
};

#endif

/**
 * @file confocalComparePicture.h
 * @brief The side-by-side picture of confocal-compare: panels pasted on a canvas in memory,
 * labels drawn with VTK's text rendering (FreeType through vtkTextRenderer, no OpenGL).
 */
#ifndef confocalComparePicture_h
#define confocalComparePicture_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;

namespace confocal
{

/// A float RGB picture in VTK's row order (row 0 at the bottom), values in [0, 1].
class Canvas
{
public:
  Canvas(int width, int height);

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

  /// Pastes a 2D image (its active scalars: 3 or 4 components, float in [0, 1] or unsigned char
  /// in [0, 255]; alpha ignored) with its lower-left pixel at (x, y); what falls outside is cut.
  void Paste(vtkImageData* image, int x, int y);
  /// Pastes `image` scaled to fit `width` x `height` (aspect ratio `aspect` = physical width /
  /// height of the image, pixels may be non-square), centred in that box at (x, y), by
  /// averaging (shrinking) or nearest pixels (enlarging).
  void PasteFitted(vtkImageData* image, double aspect, int x, int y, int width, int height);
  /// Draws `text` with its top-left corner at (x, top), white on a translucent black band.
  /// Returns the top of the next line below it.
  int DrawLabel(const std::string& text, int x, int top, int fontSize);
  /// Draws `text` in lines no wider than `maxWidth` pixels, broken after ", " (a part that is
  /// wider on its own gets a line of its own, cut at the edge), from (x, top) down. Returns the
  /// top of the next line below the last.
  int DrawWrappedLabel(const std::string& text, int x, int top, int fontSize, int maxWidth);

  /// The picture as a vtkImageData with a 3-component float array "RGB".
  vtkSmartPointer<vtkImageData> ToImage() const;

private:
  float* Pixel(int x, int y)
  {
    return &this->Pixels[(static_cast<std::size_t>(y) * this->Width + x) * 3];
  }

  int Width, Height;
  std::vector<float> Pixels;
};

} // namespace confocal

#endif

/**
 * @class vtkConfocalImageDisplay
 * @brief Draws a ray-cast image into an OpenGL render window: one textured quad over the part
 * of the viewport the image covers, premultiplied RGBA blended "over" what is drawn, depth
 * tested at a given depth and not written.
 *
 * Unlike VTK's vtkOpenGLRayCastImageDisplayHelper, whose texture coordinates stop half a texel
 * inside the image (the image is stretched by n / (n - 1)), the quad maps the centre of each
 * image pixel onto the centre of the viewport pixels it stands for, so that a full-resolution
 * image reaches the window unresampled (nearest texel) and a reduced one is interpolated
 * bilinearly between the rays actually cast.
 *
 * A private part of the RenderingVolume module (vtkConfocalVolumeMapper), not a vtkObject.
 */
#ifndef vtkConfocalImageDisplay_h
#define vtkConfocalImageDisplay_h

#include <memory> // for std::unique_ptr

class vtkRenderer;
class vtkWindow;

class vtkConfocalImageDisplay
{
public:
  vtkConfocalImageDisplay();
  ~vtkConfocalImageDisplay();
  vtkConfocalImageDisplay(const vtkConfocalImageDisplay&) = delete;
  vtkConfocalImageDisplay& operator=(const vtkConfocalImageDisplay&) = delete;

  /**
   * Draws `rgba` (size[0] x size[1] pixels, 4 bytes each, premultiplied, row 0 at the bottom),
   * whose pixels are the pixels [origin, origin + size) of a viewport of viewportSize pixels of
   * the same size (each may stand for several window pixels), at window depth `depth` in
   * (0, 1]. `interpolate` chooses bilinear magnification (else nearest).
   */
  void Draw(vtkRenderer* renderer, const int viewportSize[2], const int origin[2],
    const int size[2], float depth, bool interpolate, const unsigned char* rgba);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Resources;
  std::unique_ptr<Resources> GL;
};

#endif

/**
 * @class vtkConfocalPictureRepresentation
 * @brief "Confocal Picture": a 2D image drawn as the picture confocal-render writes, for the
 * output of the Confocal Volume Rendering filter (vtkConfocalRayCastFilter).
 *
 * ParaView's slice representation, except that what it draws is not the chosen array through
 * a colour map: the image's channels (its active point scalars, "Intensity") are windowed and
 * mixed in their colours by vtkConfocalPseudocolorFilter (automatic windows from the 0.1th to
 * the 99.9th percentile, as confocal-render's --window auto), and that "Picture" array is drawn
 * directly (no colour map, Map Scalars off). The filter's XML makes it the default
 * representation of its output in the render view.
 */
#ifndef vtkConfocalPictureRepresentation_h
#define vtkConfocalPictureRepresentation_h

#include "ConfocalDVRParaViewRepresentationModule.h" // for export macro
#include "vtkImageSliceRepresentation.h"

class CONFOCALDVRPARAVIEWREPRESENTATION_EXPORT vtkConfocalPictureRepresentation
  : public vtkImageSliceRepresentation
{
public:
  static vtkConfocalPictureRepresentation* New();
  vtkTypeMacro(vtkConfocalPictureRepresentation, vtkImageSliceRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The name of the drawn array (float RGB in [0, 1]).
  static constexpr const char* PictureArrayName = "Picture";

  /// The drawn array is always the picture, whatever array colouring chose.
  using Superclass::SetInputArrayToProcess;
  void SetInputArrayToProcess(
    int idx, int port, int connection, int fieldAssociation, const char* name) override;

  /// Always off: the picture's colours are drawn as they are.
  void SetMapScalars(int);

protected:
  vtkConfocalPictureRepresentation();
  ~vtkConfocalPictureRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkConfocalPictureRepresentation(const vtkConfocalPictureRepresentation&) = delete;
  void operator=(const vtkConfocalPictureRepresentation&) = delete;
};

#endif

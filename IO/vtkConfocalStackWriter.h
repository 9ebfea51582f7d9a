/**
 * @class vtkConfocalStackWriter
 * @brief Writes a confocal stack (vtkImageData in the layout of vtkConfocalStackMetadata) as an
 * ImageJ hyperstack TIFF that ImageJ and vtkConfocalStackReader open with the same voxel size
 * and channels.
 *
 * It writes the array to process (by default the active point scalars, "Intensity" in that
 * layout; another point array with SetInputArrayToProcess). The file has one grey page per
 * (channel, slice) in ImageJ's XYCZT order (channel fastest),
 * each of the input's scalar type (uint8, uint16 or float32; other types are an error),
 * uncompressed, little-endian. The first page's ImageDescription is ImageJ's:
 *
 *     ImageJ=1.53t
 *     images=<C*Z>
 *     channels=<C>
 *     slices=<Z>
 *     hyperstack=true
 *     mode=composite          (when C > 1)
 *     unit=micron             (a calibrated stack: SpacingUnit "um")
 *     spacing=<dz>            (in micrometres)
 *     loop=false
 *     min=0.0 / max=<2^b-1>   (uint16 with SignificantBits b between 9 and 15)
 *
 * and every page has XResolution = 1/dx, YResolution = 1/dy (pixels per micrometre) with
 * ResolutionUnit none, as ImageJ writes them. An uncalibrated stack (SpacingUnit "pixel")
 * gets no unit and no spacing line. Rows are written top row first, so that an image read by
 * vtkConfocalStackReader (which flips rows by default) comes back unchanged; FileLowerLeft on
 * writes row j = 0 first.
 *
 * The file is written under a temporary name in the same directory and renamed when complete:
 * a failed write leaves no partial file. Errors (no input, unsupported type, cannot open or
 * write the file) are reported with vtkErrorMacro and a nonzero GetErrorCode()
 * (vtkErrorCode::CannotOpenFileError, FileFormatError, OutOfDiskSpaceError, ...).
 * Channel names are not stored (OpenImageIO cannot write ImageJ's private IJMetadata tag).
 */
#ifndef vtkConfocalStackWriter_h
#define vtkConfocalStackWriter_h

#include "ConfocalDVRIOModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class CONFOCALDVRIO_EXPORT vtkConfocalStackWriter : public vtkImageAlgorithm
{
public:
  static vtkConfocalStackWriter* New();
  vtkTypeMacro(vtkConfocalStackWriter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The TIFF file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Off (default): the row j = ny - 1 is the file's first (top) row. On: j = 0 first.
  vtkSetMacro(FileLowerLeft, bool);
  vtkGetMacro(FileLowerLeft, bool);
  vtkBooleanMacro(FileLowerLeft, bool);
  ///@}

  /// Updates the whole input and writes it. Returns 1 on success, 0 on error (see GetErrorCode).
  virtual int Write();

protected:
  vtkConfocalStackWriter();
  ~vtkConfocalStackWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  bool FileLowerLeft = false;

private:
  vtkConfocalStackWriter(const vtkConfocalStackWriter&) = delete;
  void operator=(const vtkConfocalStackWriter&) = delete;
};

#endif

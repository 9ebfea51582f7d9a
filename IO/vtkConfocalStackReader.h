/**
 * @class vtkConfocalStackReader
 * @brief Reads a confocal z-stack (multi-page TIFF, ImageJ hyperstack, OME-TIFF or a series of
 * single-page TIFF files) into a vtkImageData with the layout of vtkConfocalStackMetadata.
 *
 * The output has one point-data array "Intensity" with one component per channel (channels
 * are never slices), the voxel size in micrometres as the image spacing (field data
 * "SpacingUnit" = "um"; an uncalibrated file gives spacing (1, 1, 1) and "pixel"), channel
 * names as component names and field data "ChannelNames", and "SignificantBits".
 *
 * What is read, in order of priority when several are set:
 * 1. FileNames (SetFileNames/AddFileName), when it holds at least one name. Several names are a
 *    file series, sorted in natural order (slice2 < slice10): every page of every file is a
 *    z-slice, calibration comes from the first file; numbered names must be consecutive.
 *    A single name is read like FileName.
 * 2. FileName: one file, whose OME-XML or ImageJ description places its pages as channels,
 *    slices and time points (without either, every page is a z-slice).
 * 3. FilePattern with FileRange: a printf-style pattern with one integer conversion,
 *    e.g. "/d/slice_%03d.tif" with range [0, 55]; every file must exist.
 *
 * Voxel size, in order of priority: OME PhysicalSizeX/Y/Z (with their units, default µm);
 * ImageJ `unit=` with 1/XResolution, 1/YResolution and `spacing=` (z); TIFF resolution tags in
 * inch or cm (z spacing then taken equal to x); else uncalibrated. OverrideSpacing replaces it
 * with DataSpacing (micrometres).
 *
 * Sample types: 8/16/32-bit unsigned and signed integers, 32/64-bit floats, 16-bit floats
 * (read as float32) and 10/12/14-bit packed unsigned data (read as uint16 with the original
 * values, SignificantBits set). Grey (min-is-black or min-is-white, values as stored) or RGB,
 * contiguous or planar, strips or tiles, any compression OpenImageIO's TIFF reader decodes
 * (none, LZW, Deflate, PackBits, ...), either byte order, classic TIFF or BigTIFF. Anything
 * else (1/2/4-bit, palette, CMYK, complex, 64-bit integers) is an error.
 *
 * Rows: VTK's image origin is the lower-left corner, TIFF's the upper-left; by default the rows
 * are flipped so that the picture is upright in VTK/ParaView as in ImageJ (vtkImageReader2's
 * FileLowerLeft off). FileLowerLeft on keeps the file's row order (row 0 of the file at j = 0).
 *
 * RequestInformation reads only TIFF directories and descriptions. RequestData reads only the
 * pages of the requested z range (UPDATE_EXTENT) straight into the output array. Every problem
 * (missing or truncated file, not a TIFF, pages that differ, a gap in a series, unsupported
 * samples, metadata that disagrees with the pages) is reported with vtkErrorMacro as one line
 * "<file>: <problem>", the request fails and the output is left empty.
 */
#ifndef vtkConfocalStackReader_h
#define vtkConfocalStackReader_h

#include "ConfocalDVRIOModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkStringArray;

class CONFOCALDVRIO_EXPORT vtkConfocalStackReader : public vtkImageAlgorithm
{
public:
  static vtkConfocalStackReader* New();
  vtkTypeMacro(vtkConfocalStackReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// One file: a multi-page TIFF, ImageJ hyperstack or OME-TIFF (or one single-page slice).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// A file series, sorted naturally when read. Takes precedence over FileName and FilePattern
  /// when it holds at least one name. SetFileNames copies the names; nullptr clears the list.
  virtual void SetFileNames(vtkStringArray* names);
  vtkStringArray* GetFileNames() { return this->FileNames; }
  void AddFileName(const char* name);
  void RemoveAllFileNames();
  ///@}

  ///@{
  /// A numbered series: printf-style pattern with one integer conversion ("%03d") expanded for
  /// every number of FileRange (inclusive, default [0, 0]). Used when no FileNames and no
  /// FileName are set.
  vtkSetStringMacro(FilePattern);
  vtkGetStringMacro(FilePattern);
  vtkSetVector2Macro(FileRange, int);
  vtkGetVector2Macro(FileRange, int);
  ///@}

  ///@{
  /// The channel to read (0-based), or -1 (default) for all channels as components.
  vtkSetClampMacro(Channel, int, -1, VTK_INT_MAX);
  vtkGetMacro(Channel, int);
  ///@}

  ///@{
  /// The time point (frame) to read, 0-based, default 0.
  vtkSetClampMacro(TimePoint, int, 0, VTK_INT_MAX);
  vtkGetMacro(TimePoint, int);
  ///@}

  ///@{
  /// User voxel size in micrometres, used instead of the file's when OverrideSpacing is on
  /// (default off, DataSpacing (1, 1, 1)).
  vtkSetVector3Macro(DataSpacing, double);
  vtkGetVector3Macro(DataSpacing, double);
  vtkSetMacro(OverrideSpacing, bool);
  vtkGetMacro(OverrideSpacing, bool);
  vtkBooleanMacro(OverrideSpacing, bool);
  ///@}

  ///@{
  /// Off (default): flip rows so that the image is upright in VTK. On: file row 0 at j = 0.
  vtkSetMacro(FileLowerLeft, bool);
  vtkGetMacro(FileLowerLeft, bool);
  vtkBooleanMacro(FileLowerLeft, bool);
  ///@}

  ///@{
  /// What the file holds; valid after UpdateInformation() succeeded (else 0 / empty).
  /// Channels and time points count all of the file's, whatever Channel and TimePoint select.
  int GetNumberOfChannels() const;
  const char* GetChannelName(int channel) const;
  vtkStringArray* GetChannelNames() { return this->ChannelNames; }
  int GetNumberOfSlices() const;
  int GetNumberOfTimePoints() const;
  const char* GetSpacingUnit() const;   ///< "um" or "pixel", after OverrideSpacing
  const char* GetSpacingSource() const; ///< "OME-XML", "ImageJ", "TIFF resolution tags", ...
  const char* GetStackKind() const;     ///< "OME-TIFF", "ImageJ hyperstack", "TIFF", ...
  int GetDataScalarType() const;        ///< VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT, ...
  int GetSignificantBits() const;
  void GetFileSpacing(double spacing[3]) const; ///< the file's voxel size, ignoring overrides
  vtkGetVector2Macro(ChannelRange, int);        ///< [-1, channels - 1], for ParaView
  vtkGetVector2Macro(TimePointRange, int);      ///< [0, time points - 1], for ParaView
  ///@}

  ///@{
  /// vtkImageReader2-like: 3 when `name` starts with a TIFF or BigTIFF header, else 0.
  int CanReadFile(const char* name);
  const char* GetFileExtensions() { return ".tif .tiff .ome.tif .ome.tiff"; }
  const char* GetDescriptiveName() { return "Confocal stack (TIFF, ImageJ, OME-TIFF)"; }
  ///@}

  /// Includes the modification time of the FileNames array.
  vtkMTimeType GetMTime() override;

protected:
  vtkConfocalStackReader();
  ~vtkConfocalStackReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  vtkStringArray* FileNames = nullptr;
  char* FilePattern = nullptr;
  int FileRange[2] = { 0, 0 };
  int Channel = -1;
  int TimePoint = 0;
  double DataSpacing[3] = { 1.0, 1.0, 1.0 };
  bool OverrideSpacing = false;
  bool FileLowerLeft = false;
  vtkStringArray* ChannelNames = nullptr;
  int ChannelRange[2] = { -1, -1 };
  int TimePointRange[2] = { 0, -1 };

private:
  vtkConfocalStackReader(const vtkConfocalStackReader&) = delete;
  void operator=(const vtkConfocalStackReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif

/**
 * @class vtkConfocalStackReader
 * @brief Reads a confocal z-stack (multi-page TIFF, ImageJ hyperstack, OME-TIFF, Zeiss LSM or a
 * series of single-page TIFF files) into a vtkImageData with the layout of
 * vtkConfocalStackMetadata.
 *
 * The output has one point-data array "Intensity" with one component per channel (channels
 * are never slices), the voxel size in micrometres as the image spacing (field data
 * "SpacingUnit" = "um"; an uncalibrated file gives spacing (1, 1, 1) and "pixel"), channel
 * names as component names and field data "ChannelNames", "ChannelColors" (where the file gives
 * them: OME Channel Color, ImageJ LUTs, LSM ChannelColors, a palette), "SignificantBits".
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
 * Voxel size, in order of priority: OME PhysicalSizeX/Y/Z (with their units, default µm); LSM
 * CZ_LSMINFO VoxelSizeX/Y/Z (metres); ImageJ `unit=` with 1/XResolution, 1/YResolution and
 * `spacing=` (z); TIFF resolution tags in inch or cm (z spacing then taken equal to x); else
 * uncalibrated. OverrideSpacing replaces it with DataSpacing (micrometres).
 *
 * Time: a stack of several time points announces TIME_STEPS and TIME_RANGE in
 * RequestInformation, in seconds when the file gives the interval (OME TimeIncrement, LSM
 * TimeIntervall, ImageJ finterval), else the frame numbers 0, 1, 2, ... A request for a time
 * (UPDATE_TIME_STEP, ParaView's time controls) reads the last time point that starts at or
 * before it; without one, TimePoint selects the frame. The output's DATA_TIME_STEP is its time.
 *
 * Sample types: 8/16/32-bit unsigned and signed integers, 32/64-bit floats, 16-bit floats
 * (read as float32) and 10/12/14-bit packed unsigned data (read as uint16 with the original
 * values, SignificantBits set). Grey (min-is-black or min-is-white, values as stored), RGB or
 * palette (8 or 16-bit: the stored indices are the values, a non-grey palette the channel's
 * colour), contiguous or planar, strips or tiles, any compression OpenImageIO's TIFF reader
 * decodes (none, LZW, Deflate, PackBits, ...), either byte order, classic TIFF or BigTIFF.
 * Reduced-resolution pages (thumbnails, as every second page of an LSM file) are skipped.
 * Anything else (1/2/4-bit, CMYK, complex, 64-bit integers) is an error.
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
 *
 * As a vtkImageReader2 it answers CanReadFile (3 only for a stack it reads whole, else 0),
 * GetFileExtensions and GetDescriptiveName, and it is registered with vtkImageReader2Factory
 * when its library is loaded (VTK's factory asks its own readers first: it gives this one for
 * .lsm by extension, vtkTIFFReader for .tif). Unlike vtkImageReader2, setting one of FileName,
 * FileNames and FilePattern does not clear the others (the priority above decides); FilePrefix,
 * DataExtent, DataScalarType and the raw-file settings of vtkImageReader2 are not used (the
 * file says them); DataOrigin is the output's origin.
 */
#ifndef vtkConfocalStackReader_h
#define vtkConfocalStackReader_h

#include "ConfocalDVRIOModule.h" // for export macro
#include "vtkImageReader2.h"

#include <memory> // for std::unique_ptr

class vtkStringArray;

class CONFOCALDVRIO_EXPORT vtkConfocalStackReader : public vtkImageReader2
{
public:
  static vtkConfocalStackReader* New();
  vtkTypeMacro(vtkConfocalStackReader, vtkImageReader2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// One file: a multi-page TIFF, ImageJ hyperstack, OME-TIFF or LSM (or one single-page slice).
  void SetFileName(VTK_FILEPATH const char* name) override;
  ///@}

  ///@{
  /// A file series, sorted naturally when read. Takes precedence over FileName and FilePattern
  /// when it holds at least one name. SetFileNames copies the names; nullptr clears the list.
  void SetFileNames(vtkStringArray* names) override;
  void AddFileName(const char* name);
  void RemoveAllFileNames();
  ///@}

  ///@{
  /// A numbered series: printf-style pattern with one integer conversion ("%03d") expanded for
  /// every number of FileRange (inclusive, default [0, 0]). Used when no FileNames and no
  /// FileName are set. (vtkImageReader2's default pattern "%s.%d" is cleared.)
  void SetFilePattern(VTK_FILEPATH const char* pattern) override;
  vtkSetVector2Macro(FileRange, int);
  vtkGetVector2Macro(FileRange, int);
  ///@}

  ///@{
  /// The channel to read (0-based), or -1 (default) for all channels as components.
  vtkSetClampMacro(Channel, int, -1, VTK_INT_MAX);
  vtkGetMacro(Channel, int);
  ///@}

  ///@{
  /// The time point (frame) to read, 0-based, default 0, when the request names no time.
  vtkSetClampMacro(TimePoint, int, 0, VTK_INT_MAX);
  vtkGetMacro(TimePoint, int);
  ///@}

  ///@{
  /// Use DataSpacing (vtkImageReader2's, micrometres, default (1, 1, 1)) instead of the file's
  /// voxel size (default off).
  vtkSetMacro(OverrideSpacing, bool);
  vtkGetMacro(OverrideSpacing, bool);
  vtkBooleanMacro(OverrideSpacing, bool);
  ///@}

  // FileLowerLeft (vtkImageReader2's): off (default) flips rows so that the image is upright
  // in VTK; on keeps the file's row 0 at j = 0.

  ///@{
  /// What the file holds; valid after UpdateInformation() succeeded (else 0 / empty).
  /// Channels and time points count all of the file's, whatever Channel and TimePoint select.
  /// GetDataScalarType() (vtkImageReader2's) is VTK_UNSIGNED_CHAR, ... or VTK_VOID.
  int GetNumberOfChannels() const;
  const char* GetChannelName(int channel) const;
  vtkStringArray* GetChannelNames() { return this->ChannelNames; }
  /// The channel's colour (RGB in [0, 1]) where the file gives one: false otherwise.
  bool GetChannelColor(int channel, double rgb[3]) const;
  int GetNumberOfSlices() const;
  int GetNumberOfTimePoints() const;
  /// Seconds between time points, 0 when the file does not say (time steps are then numbers).
  double GetTimeInterval() const;
  const char* GetSpacingUnit() const;   ///< "um" or "pixel", after OverrideSpacing
  const char* GetSpacingSource() const; ///< "OME-XML", "LSM", "ImageJ", "TIFF resolution tags"
  const char* GetStackKind() const;     ///< "OME-TIFF", "LSM", "ImageJ hyperstack", "TIFF", ...
  int GetSignificantBits() const;
  void GetFileSpacing(double spacing[3]) const; ///< the file's voxel size, ignoring overrides
  vtkGetVector2Macro(ChannelRange, int);        ///< [-1, channels - 1], for ParaView
  vtkGetVector2Macro(TimePointRange, int);      ///< [0, time points - 1], for ParaView
  ///@}

  /// After a read: for each channel read, "min .. max" of its finite values (9 significant
  /// digits) or "no finite values" (a float channel of NaN and infinities).
  vtkStringArray* GetChannelValueRanges() { return this->ChannelValueRanges; }

  ///@{
  /// vtkImageReader2: 3 when `name` is a stack this reader reads whole (its headers and
  /// metadata make a stack; the pixels are not decoded), else 0.
  int CanReadFile(VTK_FILEPATH const char* name) override;
  const char* GetFileExtensions() override { return ".tif .tiff .ome.tif .ome.tiff .lsm"; }
  const char* GetDescriptiveName() override
  {
    return "Confocal stack (TIFF, ImageJ, OME-TIFF, Zeiss LSM)";
  }
  ///@}

  /// Includes the modification time of the FileNames array.
  vtkMTimeType GetMTime() override;

  /// The pages (one channel of one slice) the last update decoded: under N MPI ranks each rank
  /// reads only the pages of its z slab and ghost slices (vtkConfocalPieces).
  vtkGetMacro(PagesRead, vtkIdType);

protected:
  vtkConfocalStackReader();
  ~vtkConfocalStackReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int FileRange[2] = { 0, 0 };
  int Channel = -1;
  int TimePoint = 0;
  bool OverrideSpacing = false;
  vtkStringArray* ChannelNames = nullptr;
  vtkStringArray* ChannelValueRanges = nullptr;
  int ChannelRange[2] = { -1, -1 };
  int TimePointRange[2] = { 0, -1 };
  vtkIdType PagesRead = 0;

private:
  vtkConfocalStackReader(const vtkConfocalStackReader&) = delete;
  void operator=(const vtkConfocalStackReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif

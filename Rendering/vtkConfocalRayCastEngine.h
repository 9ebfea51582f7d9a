/**
 * @class vtkConfocalRayCastEngine
 * @brief The one ray-casting core under the two VTK adapters: vtkConfocalRayCastFilter (an image
 * of a vtkImageData for a camera of its own) and vtkConfocalVolumeMapper (a volume in a render
 * window).
 *
 * It turns a checked vtkImageData into the kernels' view of it (confocalVolumeGeometry.h,
 * confocalVolumeSampler.h), keeps what outlives one image (the min-max block grid of the input,
 * the Hanning fast path's filtered volume), and renders image tiles with the kernel
 * (confocalRayCaster.h) on vtkSMPTools threads. A pixel depends on nothing but its ray, so the
 * image is the same for any number of threads. Rendering can be interrupted: workers poll
 * RenderControl::PollAbort before every row of a tile, and RenderControl::BandDone runs on the
 * calling thread after every band of 16 rows (progress, and a second chance to abort, e.g.
 * vtkRenderWindow::CheckAbortStatus, which must not be called from a worker).
 *
 * Not a vtkObject and not installed: a private part of the Rendering module, with its helpers
 * for what both adapters must decide alike (value ranges, transfer tables, the Hanning path).
 */
#ifndef vtkConfocalRayCastEngine_h
#define vtkConfocalRayCastEngine_h

#include "confocalFilterChoice.h"   // for FilterWork
#include "confocalRayCamera.h"      // for RayCamera
#include "confocalRenderSettings.h" // for RenderSettings, RenderTarget
#include "confocalVolumeGeometry.h" // for VolumeGeometry
#include "confocalVolumeSampler.h"  // for ValueScale

#include "vtkType.h" // for vtkIdType

#include <cstddef>    // for std::size_t
#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string

class vtkColorTransferFunction;
class vtkDataArray;
class vtkImageData;
class vtkPiecewiseFunction;

class vtkConfocalRayCastEngine
{
public:
  vtkConfocalRayCastEngine();
  ~vtkConfocalRayCastEngine();
  vtkConfocalRayCastEngine(const vtkConfocalRayCastEngine&) = delete;
  vtkConfocalRayCastEngine& operator=(const vtkConfocalRayCastEngine&) = delete;

  /// A volume to render: an image and the scalars chosen by the adapter (its input array).
  struct Volume
  {
    vtkImageData* Image = nullptr;
    vtkDataArray* Scalars = nullptr;
    confocal::rendering::VolumeGeometry Geometry;
    int Channels = 0;
  };

  /**
   * Checks that `scalars` of `image` can be rendered (1 to MaxChannels components, one contiguous
   * tuple per point, a numeric type, a usable geometry) and fills `volume`. Returns an empty
   * string, or a sentence saying what is wrong.
   */
  static std::string DescribeVolume(vtkImageData* image, vtkDataArray* scalars, Volume& volume);

  /**
   * Makes `volume` (described) a piece of a larger one: its rays traverse the points of
   * `ownExtent` only (the image's other points are ghost voxels, read for neighbourhoods), in a
   * whole volume of `wholeExtent` (both in the image's extent coordinates). Returns an empty
   * string, or what is wrong (an own extent outside the image or the whole).
   */
  static std::string SetPiece(Volume& volume, const int ownExtent[6], const int wholeExtent[6]);

  /**
   * The ghost voxels a piece needs around its own for `settings`: a trilinear sample, or a voxel
   * sample of the filter read at the ray's point (HanningSettings::Interpolate), reads a cell's
   * corners (1), the Hanning filter n voxels around each (n), shading a central difference (1),
   * these add up.
   */
  static int GhostLevels(const confocal::rendering::RenderSettings& settings);

  /// The world geometry of an image's point extent (see confocalVolumeGeometry.h); an empty
  /// string or what is wrong with it.
  static std::string ImageGeometry(vtkImageData* image, confocal::rendering::VolumeGeometry& g);

  /// The automatic value range of a channel from its finite data range `range` (low > high when
  /// it has no finite values), in place: the range itself; [0, c] for a constant c > 0; [0, 1]
  /// for a channel without finite values.
  static void AutomaticRange(double range[2]);

  /// The automatic value ranges of the volume's channels (ranges[2 c], ranges[2 c + 1]), found
  /// in one pass over its voxels (vtkConfocalChannelRanges) and kept until they change.
  void AutomaticRanges(const Volume& volume, double* ranges);

  /**
   * The colour of each of `channels` channels of `image`: `colours[c]` where `set[c]` (the
   * caller's SetChannelColor), else the stack's colour of the channel (field data
   * "ChannelColors": an ImageJ LUT, a palette, LSM or OME colour; when it has one per channel,
   * vtkConfocalStackMetadata::ChannelColorsFor), else confocal::rendering::DefaultChannelColors.
   */
  static void ChooseChannelColors(vtkImageData* image, int channels, const bool set[],
    const confocal::rendering::Rgb colours[], confocal::rendering::Rgb chosen[]);

  /**
   * Fills a channel's transfer table from VTK's functions tabulated over the raw values
   * [low, high] (the channel's value range, which the table's [0, 1] stands for). The opacity
   * function gives the opacity of a length `unitDistance` (world units; vtkVolumeProperty's
   * ScalarOpacityUnitDistance), the table's is per unit length: 1 - (1 - alpha)^(1 / unit).
   * A null opacity function gives the ramp alpha = v; a null colour function no colour table.
   */
  static void FillTransferTable(confocal::rendering::TransferTable& table,
    vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color, double low, double high,
    double unitDistance = 1.0);

  /// How a rendering is watched and stopped (see the class comment). Both may be empty.
  struct RenderControl
  {
    std::function<bool()> PollAbort;      ///< any thread, before every row: true stops
    std::function<bool(double)> BandDone; ///< calling thread, fraction done: true stops
  };

  /**
   * Renders `target` (Width x Height pixels of `camera`) of `volume` with `settings` and the
   * channels' value scales. `fastTolerance` (radians) is the Hanning fast path's angular
   * tolerance in central projection. Returns false when aborted (the target is then incomplete).
   * The objects must stay valid during the call. Voxels of 8- and 16-bit integer, float and
   * double type are read in place; other types from a copy as double, kept with the caches
   * until the array changes.
   */
  bool Render(const Volume& volume, const confocal::rendering::RayCamera& camera,
    const confocal::rendering::RenderSettings& settings,
    const confocal::rendering::ValueScale scales[], double fastTolerance,
    const confocal::rendering::RenderTarget& target, const RenderControl& control);

  /**
   * A preview while the camera moves: when on, the Hanning fast path keeps the filtered volume
   * of an earlier rendering whatever the new view direction (or eye), instead of filtering the
   * volume again along it. Samples are then filtered across a direction up to the camera's turn
   * away from the ray's; the next rendering with it off filters along the view again. Off by
   * default.
   */
  void SetKeepFilterDirections(bool keep) { this->KeepFilterDirections = keep; }
  bool GetKeepFilterDirections() const { return this->KeepFilterDirections; }

  ///@{
  /**
   * The most bytes the Hanning fast path's bricks hold between two bands of image rows (0, the
   * default here: no limit). When a band leaves more, the bricks computed first are freed, down
   * to the limit less the most a band has added; a freed brick needed again is computed again,
   * with the same values (confocalFilteredVolume.h). The limit costs time, never a different
   * image. The number of bricks freed since the filtered volume was started counts it.
   */
  void SetFilteredVolumeMemoryLimit(std::size_t bytes) { this->FilteredMemoryLimit = bytes; }
  std::size_t GetFilteredVolumeMemoryLimit() const { return this->FilteredMemoryLimit; }
  std::size_t GetNumberOfFreedFilteredBricks() const;
  ///@}

  ///@{
  /// The Hanning fast path's filtered volume kept for the next rendering: its bytes, bricks and
  /// the largest bound of its value error (0 in parallel projection); Release frees it.
  std::size_t GetFilteredVolumeBytes() const;
  int GetNumberOfFilteredBricks() const;
  double GetFastErrorBound() const;
  void ReleaseFilteredVolume();
  ///@}

  /// Frees every cache (block grid, filtered volume, the copy of a volume of another type).
  void ReleaseCaches();

  ///@{
  /// The last rendering's Hanning path: true for the fast one (HanningSettings::Fast, or the
  /// automatic choice's), false for the exact one or no filter; and the work the automatic choice
  /// weighed (confocalFilterChoice.h; zero when it weighed none: not automatic, a filtered volume
  /// kept, a piece of a distributed volume).
  bool GetLastFilterWasFast() const;
  confocal::rendering::FilterWork GetLastFilterWork() const;
  ///@}

  ///@{
  /// How many times the block grid was built and the filtered volume started since the engine
  /// was made or ReleaseCaches(): what the caches save (a rendering that keeps them adds nothing).
  int GetNumberOfBlockGridBuilds() const;
  int GetNumberOfFilteredVolumeStarts() const;
  ///@}

private:
  struct Internals;
  std::unique_ptr<Internals> Caches;
  bool KeepFilterDirections = false;
  std::size_t FilteredMemoryLimit = 0;
};

#endif

/**
 * @file vtkConfocalRayCastEngineInternals.h
 * @brief What vtkConfocalRayCastEngine keeps between renderings (the block grid, the filtered
 * volume) and its rendering per scalar type, declared for the engine and for the translation
 * units that instantiate that rendering (vtkConfocalRayCastEngineRender.txx). Private to the
 * Rendering module.
 */
#ifndef vtkConfocalRayCastEngineInternals_h
#define vtkConfocalRayCastEngineInternals_h

#include "vtkConfocalRayCastEngine.h"

#include "confocalBlockGrid.h"
#include "confocalFilterChoice.h"
#include "confocalFilteredVolume.h"
#include "confocalSkipGrid.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"

#include <algorithm>
#include <array>
#include <vector>

namespace confocal::rendering::engine
{
namespace cr = confocal::rendering;
constexpr int MaxChannels = cr::MaxChannels;

/// What identifies the voxels a cache was built from.
struct VolumeKey
{
  const void* Data = nullptr;
  vtkMTimeType ImageTime = 0;
  vtkMTimeType ArrayTime = 0;
  int Type = -1;
  int Channels = 0;
  int Dims[3] = { 0, 0, 0 };

  static VolumeKey Of(const vtkConfocalRayCastEngine::Volume& volume)
  {
    VolumeKey key;
    key.Data = volume.Scalars->GetVoidPointer(0);
    key.ImageTime = volume.Image->GetMTime();
    key.ArrayTime = volume.Scalars->GetMTime();
    key.Type = volume.Scalars->GetDataType();
    key.Channels = volume.Channels;
    std::copy(volume.Geometry.Dims, volume.Geometry.Dims + 3, key.Dims);
    return key;
  }
  bool operator==(const VolumeKey& o) const
  {
    return this->Data == o.Data && this->ImageTime == o.ImageTime &&
      this->ArrayTime == o.ArrayTime && this->Type == o.Type && this->Channels == o.Channels &&
      std::equal(this->Dims, this->Dims + 3, o.Dims);
  }
};

/// The block grid of the last input, kept until the input (or the filter's apron) changes.
struct BlockGridCache
{
  cr::BlockGrid Grid;
  bool Valid = false;
  VolumeKey Key;
  std::array<int, 3> Apron = { 0, 0, 0 };
  int Builds = 0; ///< since the engine was made (a diagnostic: what the cache saves)
};

/// What the fast path's bricks depend on besides the voxels: the geometry, n, r, the value
/// scales, the directions (the view direction in parallel projection; the eye, the tolerance
/// and the traversal's reach in central projection).
struct FilteredVolumeKey
{
  VolumeKey Voxels;
  cr::VolumeGeometry Geometry;
  cr::FilterDirections Directions;
  cr::ValueScale Scales[MaxChannels];

  bool operator==(const FilteredVolumeKey& o) const
  {
    auto same = [](const confocal::Vec3& a, const confocal::Vec3& b) { return a == b; };
    const cr::FilterDirections &d = this->Directions, &e = o.Directions;
    bool equal = this->Voxels == o.Voxels && same(this->Geometry.Origin, o.Geometry.Origin) &&
      d.N == e.N && d.Radius == e.Radius && d.Units == e.Units && d.Parallel == e.Parallel &&
      (d.Parallel ? same(d.Direction, e.Direction)
                  : same(d.Eye, e.Eye) && d.Tolerance == e.Tolerance && d.Reach == e.Reach &&
            d.ExactDistance == e.ExactDistance);
    for (int a = 0; a < 3 && equal; ++a)
    {
      for (int b = 0; b < 3 && equal; ++b)
      {
        equal = this->Geometry.IndexToWorld[a][b] == o.Geometry.IndexToWorld[a][b];
      }
    }
    for (int c = 0; c < this->Voxels.Channels && equal; ++c)
    {
      equal = this->Scales[c].Low == o.Scales[c].Low && this->Scales[c].Scale == o.Scales[c].Scale;
    }
    return equal;
  }
};

/// The fast path's filtered volume, kept until its key changes; bricks a later rendering needs
/// are added, a channel it needs is a reason to start again.
struct FilteredVolumeCache
{
  bool Valid = false;
  FilteredVolumeKey Key;
  cr::FilteredVolume Store;
  int Starts = 0; ///< since the engine was made (a diagnostic: what the cache saves)
};

/// Voxels of a type the kernels are not compiled for, as double (vtkConfocalRayCastEngine.cxx).
struct ConvertedVolumeCache
{
  bool Valid = false;
  VolumeKey Key;
  std::vector<double> Values;
};

/// The channels' automatic value ranges of the last volume (AutomaticRanges).
struct ChannelRangeCache
{
  bool Valid = false;
  VolumeKey Key;
  double Ranges[2 * MaxChannels] = {};
};

/// Whether the cache's filtered volume serves this rendering as it is (the same key, every
/// contributing channel stored): the fast path then costs only its reads.
bool FilteredVolumeServes(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip,
  const FilteredVolumeCache& cache);

/// Makes the cache's filtered volume the one of this rendering (vtkConfocalRayCastEngine.cxx).
void UpdateFilteredVolume(const vtkConfocalRayCastEngine::Volume& volume,
  const cr::RayCamera& camera, const cr::RenderSettings& s, const cr::ValueScale* scales,
  double fastTolerance, bool keepDirections, const cr::SkipGrid* skip, FilteredVolumeCache& cache);
} // namespace confocal::rendering::engine

struct vtkConfocalRayCastEngine::Internals
{
  confocal::rendering::engine::BlockGridCache Grid;
  confocal::rendering::engine::FilteredVolumeCache Filtered;
  confocal::rendering::engine::ConvertedVolumeCache Converted;
  confocal::rendering::engine::ChannelRangeCache Ranges;
  /// The last rendering's skip grid, built again for every rendering (it depends on its
  /// settings) but keeping what its occupancy alone determines while that stays the same.
  confocal::rendering::SkipGrid Skip;
  /// The last rendering's filter path (Fast of its settings, or the automatic choice) and the
  /// work the choice weighed (zero when none was weighed).
  bool UsedFast = false;
  confocal::rendering::FilterWork LastWork;
  /// The most bytes the filtered volume's bricks keep between bands (0: no limit), the engine's
  /// setting for the rendering under way.
  std::size_t FilteredMemoryLimit = 0;

  /// Renders with voxels of type T; false when aborted.
  template <typename T>
  bool Render(const T* data, const Volume& volume, const confocal::rendering::RayCamera& camera,
    const confocal::rendering::RenderSettings& settings,
    const confocal::rendering::ValueScale* scales, double fastTolerance, bool keepDirections,
    const confocal::rendering::RenderTarget& target, const RenderControl& control);
};

#endif

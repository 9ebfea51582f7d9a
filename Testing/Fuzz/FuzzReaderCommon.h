// What the fuzz targets of vtkConfocalStackReader share: the bytes of one input as a file (in
// memory), and a read of that file that checks what the reader promises: either a clean error
// (one line naming the file, an empty output) or a valid image (as many voxels and components
// as its information said, the same voxels when a sub-box or one channel is read again).
// A broken promise aborts, so that libFuzzer (or the replayer) reports the input.
#ifndef FuzzReaderCommon_h
#define FuzzReaderCommon_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace confocalfuzz
{

/// Quiet, single-threaded VTK and OpenImageIO; a memory cap for the reader
/// (CONFOCAL_MEMORY_LIMIT=256M unless set), so that a huge declared size is refused as it would
/// be on a machine with 256 MiB free, below libFuzzer's -rss_limit_mb.
void Initialize();

/// The path of a memory file holding `data` (/proc/self/fd/N of a memfd, rewritten per call).
const std::string& WriteInput(const std::uint8_t* data, std::size_t size);

/// What ReadAndCheck saw (for the replayer's report).
struct Outcome
{
  bool Read = false;   ///< a valid image
  std::string Message; ///< the error, when not Read
  int Dimensions[3] = { 0, 0, 0 };
  int Channels = 0;
};

/// Reads `path` with vtkConfocalStackReader and checks the promises above; aborts if one is
/// broken.
Outcome ReadAndCheck(const std::string& path);

} // namespace confocalfuzz

#endif

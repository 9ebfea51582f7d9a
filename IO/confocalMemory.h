/**
 * @file confocalMemory.h
 * @brief Sizes that may not fit: overflow-checked products, and whether a large buffer fits in
 * the memory the process may still use, asked before it is allocated.
 *
 * A file or a command line can declare any size (65535 x 65535 pages of 2^32 x 2^32 pixels, an
 * output image of 32768 x 32768). Allocating first and failing later is not an option on Linux:
 * overcommitted memory succeeds and the process is killed when it touches the pages. So every
 * producer of a large buffer (the stack reader, the ray caster's output and filtered volume,
 * confocal-render's early checks) computes the size with checked products and asks
 * CheckMemory() first.
 *
 * The memory available is the smallest of: MemAvailable of /proc/meminfo; the room left under
 * the cgroup (v2) memory.max of the process; the room left under RLIMIT_AS; and the
 * CONFOCAL_MEMORY_LIMIT environment variable (bytes, or a number with the suffix K, M, G or T,
 * powers of 1024; e.g. CONFOCAL_MEMORY_LIMIT=2G), a cap for one buffer that users of a shared
 * machine, the fuzzer and the tests set. A source that cannot be read is left out.
 */
#ifndef confocalMemory_h
#define confocalMemory_h

#include <cstdint>
#include <initializer_list>
#include <string>

namespace confocal::io
{

/// `product` = the product of `factors`; false (product unset) when it exceeds 2^64 - 1.
bool CheckedProduct(std::initializer_list<std::uint64_t> factors, std::uint64_t& product);

/// The bytes a new buffer may take (see the file comment); UINT64_MAX when nothing limits it.
/// `limitedBy` (optional) receives what the figure comes from, e.g. "MemAvailable",
/// "CONFOCAL_MEMORY_LIMIT", "cgroup memory.max", "RLIMIT_AS".
std::uint64_t AvailableMemoryBytes(std::string* limitedBy = nullptr);

/// "" when `bytes` fit in AvailableMemoryBytes(); else, in words, e.g. "the output image needs
/// 16.0 GiB but only 9.2 GiB of memory is available (MemAvailable)", `what` naming the buffer.
std::string CheckMemory(std::uint64_t bytes, const std::string& what);

/// "512 B", "3.5 KiB", "410.2 MiB", "16.0 GiB" (powers of 1024, one decimal).
std::string FormatBytes(std::uint64_t bytes);

} // namespace confocal::io

#endif

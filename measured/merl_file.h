// Reads and writes the MERL .binary format byte for byte: a 12-byte header of three
// little-endian int32 dims (θh, θd, φd bins), then three planes (R, G, B) of little-endian
// float64, 8·dims product bytes each (shared/reference/brdf-data-and-values.md §1.1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "io/exit_status.h"
#include "measured/merl_brdf.h"

namespace shadecheck {

// A malformed or unreadable file. The message names the file, the byte offset and what was
// expected there.
class MerlFileError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The largest table the reader accepts: 16 times the standard 1,458,000 bins (560 MB of doubles).
// A header claiming more is rejected before anything is allocated.
inline constexpr std::uint64_t kMerlMaxBins = 16ull * 90 * 90 * 180;

// Any positive dims up to kMerlMaxBins bins are accepted (the standard ones are 90, 90, 180; the
// reference reader checks only the product). The file size must be exactly 12 + 24·bins; every
// value must be finite (−1 marks an invalid bin; NaN or ±inf is an error).
MerlBrdf readMerlFile(const std::filesystem::path& path);

// Through a temporary file and a rename (io/atomic_file.h): an interrupted write leaves the
// previous file whole. Throws FileWriteError naming the file and the system error.
void writeMerlFile(const std::filesystem::path& path, const MerlBrdf& table);

}  // namespace shadecheck

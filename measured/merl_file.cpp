#include "measured/merl_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <string_view>
#include <vector>

#include "io/atomic_file.h"
#include "io/read_file.h"

namespace shadecheck {
namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);

template <typename Word>
Word fromLittleEndian(const unsigned char* bytes) {
    unsigned char ordered[sizeof(Word)];
    for (std::size_t k = 0; k < sizeof(Word); ++k)
        ordered[k] = std::endian::native == std::endian::little ? bytes[k] : bytes[sizeof(Word) - 1 - k];
    Word w;
    std::memcpy(&w, ordered, sizeof(Word));
    return w;
}

template <typename Word>
void toLittleEndian(Word w, unsigned char* bytes) {
    unsigned char raw[sizeof(Word)];
    std::memcpy(raw, &w, sizeof(Word));
    for (std::size_t k = 0; k < sizeof(Word); ++k)
        bytes[k] = std::endian::native == std::endian::little ? raw[k] : raw[sizeof(Word) - 1 - k];
}

[[noreturn]] void fail(const std::filesystem::path& path, std::uint64_t offset, const std::string& what) {
    throw MerlFileError("MERL file " + path.string() + ": at byte offset " + std::to_string(offset) + ": " + what);
}

constexpr std::uint64_t kHeaderBytes = 12;
const char* const kDimNames[3] = {"theta_h", "theta_d", "phi_d"};
const char* const kChannelNames[3] = {"R", "G", "B"};

}  // namespace

MerlBrdf readMerlFile(const std::filesystem::path& path) {
    std::uint64_t fileSize = 0;
    try {
        fileSize = regularFileSize(path);  // a FIFO would block, a folder has no size
    } catch (const InputFileError& e) {
        throw MerlFileError(std::string("MERL file ") + e.what());
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MerlFileError("MERL file " + path.string() + ": cannot be opened");

    if (fileSize < kHeaderBytes) {
        fail(path, fileSize, "file ends after " + std::to_string(fileSize) +
                                 " bytes, expected a 12-byte header of three int32 dims");
    }
    unsigned char header[kHeaderBytes];
    in.read(reinterpret_cast<char*>(header), kHeaderBytes);
    if (!in) fail(path, 0, "short read of the 12-byte header");
    int dims[3];
    std::uint64_t bins = 1;
    for (int k = 0; k < 3; ++k) {
        dims[k] = fromLittleEndian<std::int32_t>(header + 4 * k);
        if (dims[k] <= 0) {
            fail(path, 4 * static_cast<std::uint64_t>(k),
                 std::string("dimension ") + kDimNames[k] + " = " + std::to_string(dims[k]) +
                     ", expected a positive int32 (standard: 90, 90, 180)");
        }
        bins *= static_cast<std::uint64_t>(dims[k]);  // ≤ (2^31)^3 < 2^93: checked after each step
        if (bins > kMerlMaxBins) {
            fail(path, 4 * static_cast<std::uint64_t>(k),
                 "dims " + std::to_string(dims[0]) + (k > 0 ? " x " + std::to_string(dims[1]) : "") +
                     (k > 1 ? " x " + std::to_string(dims[2]) : "") + " claim more than " +
                     std::to_string(kMerlMaxBins) + " bins (expected 90 x 90 x 180 = 1458000)");
        }
    }
    std::uint64_t expectedSize = kHeaderBytes + 3 * 8 * bins;
    if (fileSize != expectedSize) {
        std::string dimsText =
            std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]);
        if (fileSize < expectedSize) {
            fail(path, fileSize, "file ends after " + std::to_string(fileSize) + " bytes; dims " + dimsText +
                                     " need " + std::to_string(expectedSize) + " bytes (12 + 3 planes x 8 x " +
                                     std::to_string(bins) + ")");
        }
        fail(path, expectedSize, std::to_string(fileSize - expectedSize) + " trailing bytes after the " +
                                     std::to_string(expectedSize) + " bytes that dims " + dimsText + " need");
    }

    // Read straight into the doubles (one allocation, the table itself), then reorder bytes on a
    // big-endian host.
    std::vector<double> stored(static_cast<std::size_t>(3 * bins));
    in.read(reinterpret_cast<char*>(stored.data()), static_cast<std::streamsize>(8 * stored.size()));
    if (!in) fail(path, kHeaderBytes + static_cast<std::uint64_t>(in.gcount()), "short read of the float64 planes");
    for (std::size_t k = 0; k < stored.size(); ++k) {
        unsigned char raw[8];
        std::memcpy(raw, &stored[k], 8);
        double v = fromLittleEndian<double>(raw);
        if (!std::isfinite(v)) {
            std::size_t channel = k / bins, bin = k % bins;
            fail(path, kHeaderBytes + 8 * k,
                 std::string("value ") + (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")) + " in plane " +
                     kChannelNames[channel] + ", bin " + std::to_string(bin) +
                     ", expected a finite float64 (-1 marks an invalid bin)");
        }
        stored[k] = v;
    }
    return MerlBrdf({dims[0], dims[1], dims[2]}, std::move(stored));
}

void writeMerlFile(const std::filesystem::path& path, const MerlBrdf& table) {
    std::vector<unsigned char> bytes(kHeaderBytes + 8 * table.stored().size());
    const int dims[3] = {table.dims().thetaH, table.dims().thetaD, table.dims().phiD};
    for (int k = 0; k < 3; ++k) toLittleEndian<std::int32_t>(dims[k], bytes.data() + 4 * k);
    for (std::size_t k = 0; k < table.stored().size(); ++k)
        toLittleEndian<double>(table.stored()[k], bytes.data() + kHeaderBytes + 8 * k);
    // A failed write stays a FileWriteError (exit 3): MerlFileError is for bad input.
    writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace shadecheck

#include "render/image_io.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

#include "io/read_file.h"
#include "render/scene.h"

namespace shadecheck::render {

namespace {

// The name of a channel without its layer ("diffuse.R" is "R").
std::string channelBaseName(const std::string& name) {
    const auto dot = name.rfind('.');
    return dot == std::string::npos ? name : name.substr(dot + 1);
}

}  // namespace

Image readImage(const std::filesystem::path& file) {
    try {
        regularFileSize(file);  // a FIFO would block OpenImageIO, a folder reads as "could not open"
    } catch (const InputFileError& e) {
        throw std::runtime_error(e.what());
    }
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw std::runtime_error(file.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3)
        throw std::runtime_error(file.string() + ": " + std::to_string(spec.nchannels) +
                                 " channel(s); expected R, G, B (at least 3 channels)");
    // The first three channels are compared as R, G, B: anything else (X, Y, Z; a layer's A, B, G)
    // would be compared as colour without being colour.
    const char* const rgb[] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        const std::string name = c < static_cast<int>(spec.channelnames.size()) ? spec.channelnames[c] : "";
        if (!name.empty() && !OIIO::Strutil::iequals(channelBaseName(name), rgb[c]))
            throw std::runtime_error(file.string() + ": channel " + std::to_string(c) + " is '" + name +
                                     "'; expected R, G, B as the first three channels");
    }
    if (spec.width < 1 || spec.height < 1 || spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        throw std::runtime_error(file.string() + ": image size " + std::to_string(spec.width) + " x " +
                                 std::to_string(spec.height) + " is outside [1, " + std::to_string(kMaxImageSide) +
                                 "] per side");
    // Pixels are compared as linear radiance. An image that says it is sRGB-encoded (PNG, as the
    // scene tool writes it, and JPEG) is decoded; linear ones (EXR) are read as they are; any other
    // encoding is refused rather than compared as if it were linear.
    const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    const bool srgb = OIIO::Strutil::iequals(colorSpace, "sRGB");
    // Linear with sRGB's primaries (Rec. 709's are the same), under the names OpenImageIO uses.
    constexpr const char* kLinearNames[] = {"", "Linear", "scene_linear", "lin_srgb", "lin_rec709"};
    const bool linear = std::any_of(std::begin(kLinearNames), std::end(kLinearNames),
                                    [&](const char* n) { return OIIO::Strutil::iequals(colorSpace, n); });
    if (!srgb && !linear)
        throw std::runtime_error(file.string() + ": colour encoding '" + colorSpace +
                                 "'; expected linear (EXR) or sRGB (PNG)");
    Image image(spec.width, spec.height);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        throw std::runtime_error(file.string() + ": " + in->geterror());
    in->close();
    if (srgb) {
        for (float& value : image.pixels) value = srgbDecode(value);
        if (spec.format == OIIO::TypeDesc::UINT8) image.storage = PixelStorage::Srgb8;
    }
    return image;
}

namespace {

void write(const Image& image, const std::filesystem::path& file, OIIO::TypeDesc format,
           const void* data, OIIO::TypeDesc dataType) {
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw std::runtime_error(file.string() + ": cannot create image: " + OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, 3, format);
    if (file.extension() == ".exr") spec.attribute("compression", "zip");
    if (!out->open(file.string(), spec) || !out->write_image(dataType, data))
        throw std::runtime_error(file.string() + ": " + out->geterror());
    out->close();
}

}  // namespace

void writeExr(const Image& image, const std::filesystem::path& file, ExrPrecision precision) {
    write(image, file, precision == ExrPrecision::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT,
          image.pixels.data(), OIIO::TypeDesc::FLOAT);
}

void writePng(const Image& image, const std::filesystem::path& file) {
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t k = 0; k < bytes.size(); ++k)
        bytes[k] = static_cast<unsigned char>(std::floor(srgbEncode(image.pixels[k]) * 255.0f + 0.5f));
    write(image, file, OIIO::TypeDesc::UINT8, bytes.data(), OIIO::TypeDesc::UINT8);
}

}  // namespace shadecheck::render

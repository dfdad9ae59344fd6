#include "render/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/scene.h"

namespace shadecheck::render {

Image readImage(const std::filesystem::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw std::runtime_error(file.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) throw std::runtime_error(file.string() + ": expected at least 3 channels");
    if (spec.width < 1 || spec.height < 1 || spec.width > kMaxImageSide || spec.height > kMaxImageSide)
        throw std::runtime_error(file.string() + ": image size " + std::to_string(spec.width) + " x " +
                                 std::to_string(spec.height) + " is outside [1, " + std::to_string(kMaxImageSide) +
                                 "] per side");
    Image image(spec.width, spec.height);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        throw std::runtime_error(file.string() + ": " + in->geterror());
    in->close();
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

float srgbEncode(float linear) {
    float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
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

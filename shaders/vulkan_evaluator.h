// Evaluating a compiled BRDF compute shader (shaders/glsl_program.h) over batches of direction
// pairs with Vulkan: on lavapipe, the CPU implementation every machine has after
// scripts/install-deps, unless another device is named.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "shaders/glsl_program.h"

namespace shadecheck::shaders {

// Vulkan failed: no loader or device, or a call returned an error. The message names the call.
class VulkanError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A device that was asked for and is not there (--vulkan-device): bad usage.
class VulkanDeviceNotFound : public VulkanError, public BadInput {
public:
    using VulkanError::VulkanError;
};

// What the report says of the device: "llvmpipe (LLVM 15.0.6, 256 bits)", "llvmpipe", "Mesa 22.3.6".
struct VulkanDeviceInfo {
    std::string name;
    std::string driver;
    std::string driverInfo;
    std::uint32_t index = 0;
};

// One item of a dispatch: two vec4.
using ShaderItem = std::array<float, 8>;

// The default device: the first whose name starts with "llvmpipe" (lavapipe), else the first.
inline constexpr const char* kDefaultVulkanDevice = "";

// The device `wanted` names (see BrdfEvaluator), looked up without opening it: an instance, its
// physical devices and their properties, nothing more. Throws as BrdfEvaluator does.
VulkanDeviceInfo findVulkanDevice(const std::string& wanted);

// One compute pipeline on one device, with buffers that grow to the largest batch seen.
class BrdfEvaluator {
public:
    // `device`: a device index ("0"), a name or the start of one ("llvmpipe", "NVIDIA"), or empty
    // for the default. Throws VulkanDeviceNotFound listing the devices there are, VulkanError.
    BrdfEvaluator(const std::vector<std::uint32_t>& spirv, std::uint32_t parameterBytes, const std::string& device);
    ~BrdfEvaluator();
    BrdfEvaluator(const BrdfEvaluator&) = delete;
    BrdfEvaluator& operator=(const BrdfEvaluator&) = delete;

    const VulkanDeviceInfo& device() const;

    // One dispatch of `entry` (shaders/glsl_program.h) over the items, each two vec4 in and two
    // out; `parameters` is the uniform block's bytes. Throws VulkanError (a dispatch that does not
    // finish within `timeoutSeconds` included: a shader that loops forever).
    std::vector<ShaderItem> run(ShaderEntry entry, std::span<const ShaderItem> inputs,
                                std::span<const std::byte> parameters, double timeoutSeconds = 60.0);

private:
    struct Vulkan;
    std::unique_ptr<Vulkan> vk_;
};

}  // namespace shadecheck::shaders

#include "shaders/vulkan_evaluator.h"

#include <vulkan/vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>
#include <utility>

#include "shaders/glsl_program.h"

namespace shadecheck::shaders {
namespace {

void check(VkResult result, const char* call) {
    if (result != VK_SUCCESS) throw VulkanError(std::string(call) + " failed (VkResult " + std::to_string(result) + ")");
}

// An instance with no layers and no extensions: compute needs neither.
VkInstance createInstance() {
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "shadecheck";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    info.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    const VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw VulkanError("no Vulkan driver (install mesa-vulkan-drivers for lavapipe: scripts/install-deps)");
    check(result, "vkCreateInstance");
    return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    std::uint32_t count = 0;
    check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
    return devices;
}

VulkanDeviceInfo describe(VkPhysicalDevice device, std::uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{};
    driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    VkPhysicalDeviceProperties2 properties{};
    properties.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    properties.pNext = &driver;
    vkGetPhysicalDeviceProperties2(device, &properties);
    return {properties.properties.deviceName, driver.driverName, driver.driverInfo, index};
}

// The device `wanted` names (see BrdfEvaluator): its index in `devices`.
std::uint32_t chooseDevice(const std::vector<VulkanDeviceInfo>& devices, const std::string& wanted) {
    if (devices.empty()) throw VulkanError("the Vulkan loader reports no device (install mesa-vulkan-drivers for lavapipe)");
    if (wanted.empty()) {
        for (const auto& d : devices)
            if (d.name.starts_with("llvmpipe")) return d.index;
        return 0;
    }
    const bool digits = std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (digits && wanted.size() < 6 && std::stoul(wanted) < devices.size()) return static_cast<std::uint32_t>(std::stoul(wanted));
    for (const auto& d : devices)
        if (d.name.starts_with(wanted)) return d.index;
    std::string known;
    for (const auto& d : devices) known += (known.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
    throw VulkanDeviceNotFound("--vulkan-device '" + wanted + "': no such device (there are " + known + ")");
}

std::uint32_t computeQueueFamily(VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t k = 0; k < count; ++k)
        if (families[k].queueFlags & VK_QUEUE_COMPUTE_BIT) return k;
    throw VulkanError("the Vulkan device has no compute queue");
}

}  // namespace

// Every handle, destroyed in reverse order of creation.
struct BrdfEvaluator::Vulkan {
    struct Buffer {
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceMemory memory = VK_NULL_HANDLE;
        void* mapped = nullptr;
        VkDeviceSize size = 0;
    };

    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VulkanDeviceInfo info;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    std::uint32_t family = 0;
    VkShaderModule module = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    Buffer inputs, outputs, parameters;

    ~Vulkan() {
        if (device) {
            vkDeviceWaitIdle(device);
            for (Buffer* b : {&inputs, &outputs, &parameters}) release(*b);
            if (fence) vkDestroyFence(device, fence, nullptr);
            if (commandPool) vkDestroyCommandPool(device, commandPool, nullptr);
            if (pool) vkDestroyDescriptorPool(device, pool, nullptr);
            if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
            if (pipelineLayout) vkDestroyPipelineLayout(device, pipelineLayout, nullptr);
            if (setLayout) vkDestroyDescriptorSetLayout(device, setLayout, nullptr);
            if (module) vkDestroyShaderModule(device, module, nullptr);
            vkDestroyDevice(device, nullptr);
        }
        if (instance) vkDestroyInstance(instance, nullptr);
    }

    void release(Buffer& b) {
        if (b.mapped) vkUnmapMemory(device, b.memory);
        if (b.buffer) vkDestroyBuffer(device, b.buffer, nullptr);
        if (b.memory) vkFreeMemory(device, b.memory, nullptr);
        b = Buffer{};
    }

    // Host-visible, coherent memory: lavapipe's is the host's, and a GPU's is read once per batch.
    std::uint32_t hostMemoryType(std::uint32_t allowed) const {
        VkPhysicalDeviceMemoryProperties memory;
        vkGetPhysicalDeviceMemoryProperties(physical, &memory);
        const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        for (std::uint32_t k = 0; k < memory.memoryTypeCount; ++k)
            if ((allowed & (1u << k)) && (memory.memoryTypes[k].propertyFlags & wanted) == wanted) return k;
        throw VulkanError("the Vulkan device has no host-visible coherent memory");
    }

    // Makes `b` hold at least `size` bytes (its contents are not kept when it grows).
    bool reserve(Buffer& b, VkDeviceSize size, VkBufferUsageFlags usage) {
        if (b.size >= size) return false;
        release(b);
        VkBufferCreateInfo create{};
        create.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
        create.size = size;
        create.usage = usage;
        create.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        check(vkCreateBuffer(device, &create, nullptr, &b.buffer), "vkCreateBuffer");
        VkMemoryRequirements needs;
        vkGetBufferMemoryRequirements(device, b.buffer, &needs);
        VkMemoryAllocateInfo allocate{};
        allocate.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
        allocate.allocationSize = needs.size;
        allocate.memoryTypeIndex = hostMemoryType(needs.memoryTypeBits);
        check(vkAllocateMemory(device, &allocate, nullptr, &b.memory), "vkAllocateMemory");
        check(vkBindBufferMemory(device, b.buffer, b.memory, 0), "vkBindBufferMemory");
        check(vkMapMemory(device, b.memory, 0, size, 0, &b.mapped), "vkMapMemory");
        b.size = size;
        return true;
    }

    void bindBuffers() {
        VkDescriptorBufferInfo infos[3] = {{inputs.buffer, 0, VK_WHOLE_SIZE},
                                           {outputs.buffer, 0, VK_WHOLE_SIZE},
                                           {parameters.buffer, 0, VK_WHOLE_SIZE}};
        VkWriteDescriptorSet writes[3]{};
        for (std::uint32_t k = 0; k < 3; ++k) {
            writes[k].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            writes[k].dstSet = set;
            writes[k].dstBinding = k;
            writes[k].descriptorCount = 1;
            writes[k].descriptorType = k == 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[k].pBufferInfo = &infos[k];
        }
        vkUpdateDescriptorSets(device, 3, writes, 0, nullptr);
    }
};

namespace {

// The physical device `wanted` names on `instance`, with its description.
std::pair<VkPhysicalDevice, VulkanDeviceInfo> choosePhysicalDevice(VkInstance instance, const std::string& wanted) {
    const std::vector<VkPhysicalDevice> devices = physicalDevices(instance);
    std::vector<VulkanDeviceInfo> infos;
    for (std::uint32_t k = 0; k < devices.size(); ++k) infos.push_back(describe(devices[k], k));
    const std::uint32_t chosen = chooseDevice(infos, wanted);
    return {devices[chosen], infos[chosen]};
}

}  // namespace

VulkanDeviceInfo findVulkanDevice(const std::string& wanted) {
    const VkInstance instance = createInstance();
    try {
        VulkanDeviceInfo info = choosePhysicalDevice(instance, wanted).second;
        vkDestroyInstance(instance, nullptr);
        return info;
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
}

BrdfEvaluator::BrdfEvaluator(const std::vector<std::uint32_t>& spirv, std::uint32_t parameterBytes,
                             const std::string& wanted)
    : vk_(std::make_unique<Vulkan>()) {
    Vulkan& v = *vk_;
    v.instance = createInstance();
    std::tie(v.physical, v.info) = choosePhysicalDevice(v.instance, wanted);
    v.family = computeQueueFamily(v.physical);

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{};
    queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue.queueFamilyIndex = v.family;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{};
    deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queue;
    check(vkCreateDevice(v.physical, &deviceInfo, nullptr, &v.device), "vkCreateDevice");
    vkGetDeviceQueue(v.device, v.family, 0, &v.queue);

    VkShaderModuleCreateInfo moduleInfo{};
    moduleInfo.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    moduleInfo.codeSize = spirv.size() * sizeof(std::uint32_t);
    moduleInfo.pCode = spirv.data();
    check(vkCreateShaderModule(v.device, &moduleInfo, nullptr, &v.module), "vkCreateShaderModule");

    VkDescriptorSetLayoutBinding bindings[3]{};
    for (std::uint32_t k = 0; k < 3; ++k) {
        bindings[k].binding = k;
        bindings[k].descriptorType = k == 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[k].descriptorCount = 1;
        bindings[k].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo{};
    setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    setInfo.bindingCount = 3;
    setInfo.pBindings = bindings;
    check(vkCreateDescriptorSetLayout(v.device, &setInfo, nullptr, &v.setLayout), "vkCreateDescriptorSetLayout");

    VkPushConstantRange count{VK_SHADER_STAGE_COMPUTE_BIT, 0, 2 * sizeof(std::uint32_t)};
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &v.setLayout;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &count;
    check(vkCreatePipelineLayout(v.device, &layoutInfo, nullptr, &v.pipelineLayout), "vkCreatePipelineLayout");

    VkComputePipelineCreateInfo pipelineInfo{};
    pipelineInfo.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    pipelineInfo.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = v.module;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.layout = v.pipelineLayout;
    check(vkCreateComputePipelines(v.device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &v.pipeline),
          "vkCreateComputePipelines");

    VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    check(vkCreateDescriptorPool(v.device, &poolInfo, nullptr, &v.pool), "vkCreateDescriptorPool");
    VkDescriptorSetAllocateInfo allocate{};
    allocate.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    allocate.descriptorPool = v.pool;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &v.setLayout;
    check(vkAllocateDescriptorSets(v.device, &allocate, &v.set), "vkAllocateDescriptorSets");

    VkCommandPoolCreateInfo commandPoolInfo{};
    commandPoolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    commandPoolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    commandPoolInfo.queueFamilyIndex = v.family;
    check(vkCreateCommandPool(v.device, &commandPoolInfo, nullptr, &v.commandPool), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo commandInfo{};
    commandInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    commandInfo.commandPool = v.commandPool;
    commandInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    commandInfo.commandBufferCount = 1;
    check(vkAllocateCommandBuffers(v.device, &commandInfo, &v.commands), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    check(vkCreateFence(v.device, &fenceInfo, nullptr, &v.fence), "vkCreateFence");

    v.reserve(v.parameters, std::max<std::uint32_t>(parameterBytes, 16), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    v.reserve(v.inputs, sizeof(ShaderItem) * kWorkGroupSize, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    v.reserve(v.outputs, sizeof(ShaderItem) * kWorkGroupSize, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    v.bindBuffers();
}

BrdfEvaluator::~BrdfEvaluator() = default;

const VulkanDeviceInfo& BrdfEvaluator::device() const { return vk_->info; }

std::vector<ShaderItem> BrdfEvaluator::run(ShaderEntry entry, std::span<const ShaderItem> inputs,
                                           std::span<const std::byte> parameters, double timeoutSeconds) {
    Vulkan& v = *vk_;
    std::vector<ShaderItem> out(inputs.size());
    if (inputs.empty()) return out;
    const VkDeviceSize n = inputs.size();
    const bool grew = v.reserve(v.inputs, sizeof(ShaderItem) * n, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) |
                      v.reserve(v.outputs, sizeof(ShaderItem) * n, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (grew) v.bindBuffers();
    std::memcpy(v.inputs.mapped, inputs.data(), inputs.size_bytes());
    std::memset(v.parameters.mapped, 0, v.parameters.size);
    std::memcpy(v.parameters.mapped, parameters.data(), std::min<std::size_t>(parameters.size(), v.parameters.size));

    check(vkResetCommandBuffer(v.commands, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(v.commands, &begin), "vkBeginCommandBuffer");
    vkCmdBindPipeline(v.commands, VK_PIPELINE_BIND_POINT_COMPUTE, v.pipeline);
    vkCmdBindDescriptorSets(v.commands, VK_PIPELINE_BIND_POINT_COMPUTE, v.pipelineLayout, 0, 1, &v.set, 0, nullptr);
    const std::uint32_t batch[2] = {static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(entry)};
    vkCmdPushConstants(v.commands, v.pipelineLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof batch, batch);
    vkCmdDispatch(v.commands, (batch[0] + kWorkGroupSize - 1) / kWorkGroupSize, 1, 1);
    // The shader's writes made visible to the host's reads after the fence.
    VkMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(v.commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
    check(vkEndCommandBuffer(v.commands), "vkEndCommandBuffer");

    check(vkResetFences(v.device, 1, &v.fence), "vkResetFences");
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &v.commands;
    check(vkQueueSubmit(v.queue, 1, &submit, v.fence), "vkQueueSubmit");
    const auto timeout = static_cast<std::uint64_t>(std::max(0.0, timeoutSeconds) * 1e9);
    const VkResult waited = vkWaitForFences(v.device, 1, &v.fence, VK_TRUE, timeout);
    if (waited == VK_TIMEOUT)
        throw VulkanError("the shader did not finish a batch of " + std::to_string(n) + " items within " +
                          std::to_string(timeoutSeconds) + " s (a loop that never ends?)");
    check(waited, "vkWaitForFences");
    std::memcpy(out.data(), v.outputs.mapped, sizeof(ShaderItem) * out.size());
    return out;
}

}  // namespace shadecheck::shaders

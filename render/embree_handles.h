// RAII owners for Embree 3 handles (device, scene, geometry). The device's error callback is set
// immediately after creation and records the first error, which `check` turns into an exception.
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "models/isa.h"

namespace shadecheck::render {

template <typename Handle, void (*Release)(Handle)>
class EmbreeHandle {
public:
    EmbreeHandle() = default;
    explicit EmbreeHandle(Handle h) : handle_(h) {}
    EmbreeHandle(const EmbreeHandle&) = delete;
    EmbreeHandle& operator=(const EmbreeHandle&) = delete;
    EmbreeHandle(EmbreeHandle&& o) noexcept : handle_(std::exchange(o.handle_, nullptr)) {}
    EmbreeHandle& operator=(EmbreeHandle&& o) noexcept {
        if (this != &o) {
            reset();
            handle_ = std::exchange(o.handle_, nullptr);
        }
        return *this;
    }
    ~EmbreeHandle() { reset(); }

    Handle get() const { return handle_; }
    explicit operator bool() const { return handle_ != nullptr; }

private:
    void reset() {
        if (handle_) Release(handle_);
        handle_ = nullptr;
    }
    Handle handle_ = nullptr;
};

using SceneHandle = EmbreeHandle<RTCScene, rtcReleaseScene>;
using GeometryHandle = EmbreeHandle<RTCGeometry, rtcReleaseGeometry>;

// An Embree device whose kernels are held to one instruction set (models/isa.h).
class EmbreeDevice {
public:
    explicit EmbreeDevice(Isa isa) : errors_(std::make_unique<ErrorLog>()) {
        const std::string config = embreeDeviceConfig(isa);
        RTCDevice device = rtcNewDevice(config.c_str());
        if (!device)
            throw std::runtime_error("Embree: rtcNewDevice(\"" + config + "\") failed (error " +
                                     std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
        rtcSetDeviceErrorFunction(device, &EmbreeDevice::onError, errors_.get());
        device_ = DeviceHandle(device);
    }

    RTCDevice get() const { return device_.get(); }

    // The widest ray packet (16, 8 or 4) that the device's kernels trace natively; wider queries
    // go through Embree's ray-stream path, split into packets of this width.
    int nativePacketWidth() const {
        if (rtcGetDeviceProperty(get(), RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
        if (rtcGetDeviceProperty(get(), RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
        return 4;
    }

    // Throws if Embree reported an error since construction.
    void check(const std::string& what) const {
        std::lock_guard lock(errors_->mutex);
        if (!errors_->first.empty()) throw std::runtime_error("Embree error during " + what + ": " + errors_->first);
    }

private:
    struct ErrorLog {
        std::mutex mutex;
        std::string first;
    };
    static void onError(void* userPtr, RTCError code, const char* message) {
        auto* log = static_cast<ErrorLog*>(userPtr);
        std::lock_guard lock(log->mutex);
        if (log->first.empty()) log->first = "code " + std::to_string(int(code)) + ": " + (message ? message : "");
    }
    using DeviceHandle = EmbreeHandle<RTCDevice, rtcReleaseDevice>;
    std::unique_ptr<ErrorLog> errors_;
    DeviceHandle device_;
};

}  // namespace shadecheck::render

#include "render/path/device.h"

#include "core/error.h"
#include "core/log.h"

namespace iamatree::render {

Device::Device(const std::string& config) : m_config(config) {
    if (m_config.find("isa=") == std::string::npos) m_config = "max_isa=avx2," + m_config;
    m_device = rtcNewDevice(m_config.c_str());
    if (!m_device)
        throw_internal_error("cannot create Embree device (config \"" + m_config + "\"): error " +
                             std::to_string(rtcGetDeviceError(nullptr)));
    rtcSetDeviceErrorFunction(m_device, &Device::on_error, this);
    const RTCError err = rtcGetDeviceError(m_device);
    if (err != RTC_ERROR_NONE)
        throw_internal_error("Embree device config \"" + m_config + "\" rejected: error " +
                             std::to_string(err));
    debug("Embree device: " + m_config);
}

Device::~Device() {
    if (m_device) rtcReleaseDevice(m_device);
}

void Device::on_error(void* user, RTCError code, const char* message) {
    auto* self = static_cast<Device*>(user);
    if (self->m_last_error.exchange(code) == RTC_ERROR_NONE)
        self->m_last_message = message ? message : "";
}

void Device::check(const char* what) const {
    int code = m_last_error.exchange(RTC_ERROR_NONE);
    if (code == RTC_ERROR_NONE) code = rtcGetDeviceError(m_device);
    if (code != RTC_ERROR_NONE)
        throw_internal_error(std::string("Embree error ") + std::to_string(code) + " in " + what +
                             (m_last_message.empty() ? "" : ": " + m_last_message));
}

}  // namespace iamatree::render

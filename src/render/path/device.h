#pragma once
// The Embree device, with the instruction set pinned (tested with Embree 3.13.5 on Debian 12: hit
// bits differ between sse2/avx/avx2/avx512, and unknown config tokens are silently ignored, so we
// check errors).
#include <embree3/rtcore.h>

#include <atomic>
#include <string>

namespace iamatree::render {

class Device {
public:
    // config: "max_isa=avx2" plus optional extra tokens (comma-separated).
    explicit Device(const std::string& config = "max_isa=avx2");
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    RTCDevice handle() const { return m_device; }
    const std::string& config() const { return m_config; }
    // Throws an internal error if Embree reported an error since the last check.
    void check(const char* what) const;

private:
    static void on_error(void* user, RTCError code, const char* message);
    RTCDevice m_device = nullptr;
    std::string m_config;
    mutable std::atomic<int> m_last_error{RTC_ERROR_NONE};
    std::string m_last_message;
};

}  // namespace iamatree::render

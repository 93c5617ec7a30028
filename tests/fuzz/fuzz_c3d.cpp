// libFuzzer target for the C3D reader: any bytes either parse (and convert to a Motion) or
// raise iamatree::Error of kind Input. Crashes, leaks, hangs and other exceptions are bugs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "core/log.h"
#include "motion/c3d_motion.h"
#include "motion/c3d_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    iamatree::set_log_level(iamatree::LogLevel::Quiet);
    try {
        const auto file = iamatree::motion::parse_c3d(
            std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.c3d");
        iamatree::motion::LoadOptions options;
        (void)iamatree::motion::c3d_to_motion(file, options);
    } catch (const iamatree::Error& e) {
        if (e.kind() != iamatree::ErrorKind::Input) __builtin_trap();
    }
    return 0;
}

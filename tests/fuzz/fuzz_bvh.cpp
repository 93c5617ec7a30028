// libFuzzer target: any byte string through the BVH parser, and what parses through FK, point
// selection, roles, resampling and CoM. Only iamatree::Error (bad input) is an acceptable
// outcome; anything else (crash, sanitizer report, other exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "motion/bvh_motion.h"
#include "motion/bvh_reader.h"
#include "motion/center_of_mass.h"
#include "motion/resample.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace iamatree;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const motion::BvhFile bvh = motion::parse_bvh(text, "fuzz.bvh");
        // Keep the follow-up work bounded: long inputs still parse, but only small motions go on.
        if (static_cast<std::size_t>(bvh.frame_count) * bvh.joints.size() > 200000) return 0;
        const motion::Motion m = motion::bvh_to_motion(bvh, {});
        if (m.frame_count <= 400) {
            const motion::Motion r = motion::resample(m, 60.0);
            (void)r;
        }
        const auto com = motion::center_of_mass(m);
        (void)com;
    } catch (const Error&) {
        // Expected for malformed input.
    }
    return 0;
}

// bench/cache_stats CACHE [FRAME]: what a version-3 cache holds and what one frame costs to read
// (docs/PERFORMANCE.md "Scale"): frames, trees, leaf births, the sum of live leaves over all
// frames and the size the same animation had as a version-2 cache (every live leaf stored in
// every frame, 112 bytes each), then the bytes and time to open the cache and read FRAME.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "sim/cache.h"

int main(int argc, char** argv) {
    using namespace iamatree;
    if (argc < 2) {
        std::fprintf(stderr, "usage: cache_stats CACHE [FRAME]\n");
        return 2;
    }
    try {
        const auto t0 = std::chrono::steady_clock::now();
        const auto reader = sim::CacheReader::open(argv[1]);
        const std::uint64_t opened = reader->bytes_read();
        const int frame = argc > 2 ? std::stoi(argv[2]) : reader->frame_count() / 2;
        const auto t1 = std::chrono::steady_clock::now();
        const sim::FrameState one = reader->state(frame);
        const auto t2 = std::chrono::steady_clock::now();
        std::size_t leaves_of_frame = 0;
        for (const auto& t : one.trees) leaves_of_frame += t.leaves.size();
        const std::uint64_t frame_bytes = reader->bytes_read() - opened;
        // Every frame, for the sum of live leaves (what version 2 stored).
        std::uint64_t live_sum = 0;
        for (int f = 0; f < reader->frame_count(); ++f)
            for (const auto& t : reader->state(f).trees) live_sum += t.leaves.size();
        const std::uint64_t trees = reader->header().trees.size();
        const std::uint64_t frames = static_cast<std::uint64_t>(reader->frame_count());
        const std::uint64_t v2 = 8 + 4 + 16 + 4 + 16 + 8 + trees * 250 + frames * 8 +
                                 frames * (20 + trees * (sim::kCacheTreeStateBytes + 4)) +
                                 live_sum * 112 + 16;
        const double ms = [](auto a, auto b) {
            return std::chrono::duration<double, std::milli>(b - a).count();
        }(t0, t1);
        std::printf(
            "{\"file_bytes\": %llu, \"frames\": %llu, \"trees\": %llu, \"live_leaves_sum\": "
            "%llu, \"v2_bytes\": %llu, \"open_bytes\": %llu, \"open_ms\": %.2f, \"frame\": %d, "
            "\"frame_leaves\": %zu, \"frame_bytes\": %llu, \"frame_ms\": %.2f}\n",
            static_cast<unsigned long long>(std::filesystem::file_size(argv[1])),
            static_cast<unsigned long long>(frames), static_cast<unsigned long long>(trees),
            static_cast<unsigned long long>(live_sum), static_cast<unsigned long long>(v2),
            static_cast<unsigned long long>(opened), ms, frame, leaves_of_frame,
            static_cast<unsigned long long>(frame_bytes),
            std::chrono::duration<double, std::milli>(t2 - t1).count());
    } catch (const Error& e) {
        std::fprintf(stderr, "cache_stats: %s\n", e.what());
        return 2;
    }
    return 0;
}

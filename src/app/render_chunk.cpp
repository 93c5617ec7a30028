#include "app/render_chunk.h"

#include <cstdlib>

#include "core/error.h"

namespace iamatree::app {
namespace {

std::string env_or(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : fallback;
}

}  // namespace

int chunk_count(std::size_t frames, int chunk_size) {
    if (chunk_size < 1) throw_input_error("", 0, "--chunk-size must be at least 1");
    return static_cast<int>((frames + static_cast<std::size_t>(chunk_size) - 1) /
                            static_cast<std::size_t>(chunk_size));
}

int resolve_chunk_index(std::optional<int> index) {
    if (index) {
        if (*index < 0) throw_input_error("", 0, "--chunk-index must be 0 or more");
        return *index;
    }
    const char* env = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!env || !*env)
        throw_input_error("", 0,
                          "--chunk-size needs --chunk-index I or SLURM_ARRAY_TASK_ID (run as a "
                          "task of an sbatch --array)");
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (*end != '\0' || v < 0 || v > 100000000)
        throw_input_error(
            "", 0,
            std::string("SLURM_ARRAY_TASK_ID='") + env + "': expected a task index of 0 or more");
    return static_cast<int>(v);
}

std::vector<int> select_chunk(const std::vector<int>& frames, int chunk_size, int index) {
    const int count = chunk_count(frames.size(), chunk_size);
    if (index >= count)
        throw_input_error("", 0,
                          "chunk " + std::to_string(index) + " is past the end: " +
                              std::to_string(frames.size()) + " frame(s) in chunks of " +
                              std::to_string(chunk_size) + " make " + std::to_string(count) +
                              " chunk(s), indices 0-" + std::to_string(count - 1));
    const std::size_t begin = static_cast<std::size_t>(index) * chunk_size;
    const std::size_t end = std::min(frames.size(), begin + static_cast<std::size_t>(chunk_size));
    return {frames.begin() + static_cast<std::ptrdiff_t>(begin),
            frames.begin() + static_cast<std::ptrdiff_t>(end)};
}

std::string expand_slurm_tokens(const std::string& pattern, std::optional<int> chunk_index) {
    const std::string job = env_or("SLURM_JOB_ID", "local");
    const std::string array_job = env_or("SLURM_ARRAY_JOB_ID", job);
    const std::string task =
        env_or("SLURM_ARRAY_TASK_ID", std::to_string(chunk_index ? *chunk_index : 0));
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%' || i + 1 == pattern.size()) {
            out += pattern[i];
            continue;
        }
        switch (pattern[++i]) {
            case 'A':
                out += array_job;
                break;
            case 'a':
                out += task;
                break;
            case 'j':
                out += job;
                break;
            case '%':
                out += '%';
                break;
            default:
                out += '%', out += pattern[i];
        }
    }
    return out;
}

}  // namespace iamatree::app

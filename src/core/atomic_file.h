#pragma once
// Outputs are never half-written: write to a temporary name beside the target, then rename.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace iamatree {

// Calls write(tmp_path) where tmp_path is "<target>.tmp-<pid>" in the same directory (so the
// rename is atomic on one filesystem), then renames it over `target`. If write throws, the
// temporary is removed and the exception propagates; `target` is untouched. Creates missing
// parent directories.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp_path)>& write);

// Convenience: write bytes/text atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

// Reads a whole regular file (core/input_file.h: a FIFO, device, socket or directory is refused
// at once); throws an input error naming the file if it cannot be opened.
// Refuses files larger than max_bytes (default 2 GiB) before allocating.
std::string read_file(const std::filesystem::path& path,
                      std::size_t max_bytes = (std::size_t{2} << 30));

}  // namespace iamatree

#pragma once
// Outputs are never half-written or torn: each is written to a unique temporary name beside the
// target, checked, fsynced and renamed (docs/CLI.md "Output files").
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace iamatree {

// The temporary name of `target`: "<stem>.tmp-<host>-<pid>-<16 random hex><ext>" beside it, so
// two workers on shared storage (separate hosts or PID namespaces) never collide, and the
// extension stays last for format-guessing writers. `iamatree check` and --skip-existing never
// take such a name for a frame.
std::filesystem::path temporary_name(const std::filesystem::path& target);
bool is_temporary_name(const std::filesystem::path& path);

// Calls write(tmp) for a temporary beside `target`, then fsyncs it, runs `verify(tmp)` if given
// (throw to reject), renames it over `target` and fsyncs the directory. If anything fails or
// throws, the temporary is removed and `target` is untouched; errors name `target` and give the
// system's reason (e.g. "No space left on device"). SIGTERM/SIGINT meanwhile remove the
// temporary (core/interrupt.h). Creates missing parent directories. For writers that must
// write a file themselves (gnuplot, ffmpeg); bytes in memory go through write_file_atomically.
void write_atomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& tmp_path)>& write,
    const std::function<void(const std::filesystem::path& tmp_path)>& verify = {});

// Bytes to `target`: the temporary is created exclusively (O_EXCL), every write(2) is checked
// (a full disk is an input error, never a short file), fsynced, renamed, directory fsynced.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

// Throws an input error naming `path` unless a file could be created in its directory (created
// if missing): checked before long work, so a bad output path fails at once.
void check_writable_directory(const std::filesystem::path& path);

// Reads a whole regular file (core/input_file.h: a FIFO, device, socket or directory is refused
// at once); throws an input error naming the file if it cannot be opened.
// Refuses files larger than max_bytes (default 2 GiB) before allocating.
std::string read_file(const std::filesystem::path& path,
                      std::size_t max_bytes = (std::size_t{2} << 30));

}  // namespace iamatree

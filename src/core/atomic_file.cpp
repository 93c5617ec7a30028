#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/error.h"
#include "core/input_file.h"
#include "core/interrupt.h"

namespace iamatree {
namespace fs = std::filesystem;

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    fs::path tmp = target;
    // Keep the extension last so format-guessing writers (OIIO) still recognise the file type.
    tmp.replace_filename(target.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                         target.extension().string());
    // SIGTERM/SIGINT while writing removes the temporary (core/interrupt.h).
    const ScopedTemporary guard(tmp.string());
    try {
        write(tmp);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(ErrorKind::Input, SourceLoc{target.string()},
                    "cannot write output: " + ec.message());
    }
}

void write_file_atomically(const fs::path& target, std::string_view contents) {
    write_atomically(target, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(ErrorKind::Input, SourceLoc{target.string()},
                        std::string("cannot open for writing: ") + std::strerror(errno));
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.close();
        if (!out)
            throw Error(ErrorKind::Input, SourceLoc{target.string()}, "write failed (disk full?)");
    });
}

std::string read_file(const fs::path& path, std::size_t max_bytes) {
    return read_regular_file(path, max_bytes);
}

}  // namespace iamatree

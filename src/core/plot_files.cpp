#include "core/plot_files.h"

#include <algorithm>
#include <fstream>
#include <string>

namespace iamatree {
namespace {

std::string tail_of(const std::filesystem::path& file, std::size_t n) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) return {};
    const auto size = static_cast<std::size_t>(in.tellg());
    const std::size_t take = std::min(size, n);
    std::string s(take, '\0');
    in.seekg(static_cast<std::streamoff>(size - take));
    in.read(s.data(), static_cast<std::streamsize>(take));
    return s;
}

}  // namespace

bool png_complete(const std::filesystem::path& file) {
    static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
    return tail_of(file, 12) == iend;
}

bool pdf_complete(const std::filesystem::path& file) {
    return tail_of(file, 1024).find("%%EOF") != std::string::npos;
}

}  // namespace iamatree

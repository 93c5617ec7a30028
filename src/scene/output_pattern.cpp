#include "scene/output_pattern.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace iamatree::scene {
namespace {

std::string padded(int frame, int width) {
    std::string digits = std::to_string(frame < 0 ? -static_cast<long long>(frame) : frame);
    if (static_cast<int>(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
    return frame < 0 ? "-" + digits : digits;
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Length of a frame token at s[i] (0 if none); sets `width` (0 = unpadded).
std::size_t token_at(const std::string& s, std::size_t i, int& width) {
    width = 0;
    if (s[i] == '#') {
        std::size_t j = i;
        while (j < s.size() && s[j] == '#') ++j;
        width = static_cast<int>(j - i);
        return j - i;
    }
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == 'F') {
        std::size_t j = i + 2;
        if (j < s.size() && is_digit(s[j])) {
            width = s[j] - '0';
            ++j;
        }
        return j - i;
    }
    if (s[i] == '%') {
        std::size_t j = i + 1;
        if (j < s.size() && s[j] == 'd') return 2;
        if (j < s.size() && s[j] == '0') {
            ++j;
            std::size_t k = j;
            while (k < s.size() && is_digit(s[k])) ++k;
            if (k > j && k < s.size() && s[k] == 'd' && k - j <= 2) {
                width = std::atoi(s.substr(j, k - j).c_str());
                return k + 1 - i;
            }
        }
    }
    return 0;
}

}  // namespace

bool has_frame_token(const std::string& pattern) {
    int width;
    for (std::size_t i = 0; i < pattern.size(); ++i)
        if (token_at(pattern, i, width)) return true;
    return false;
}

std::string expand_output_pattern(const std::string& pattern, int frame) {
    std::string out;
    int width;
    for (std::size_t i = 0; i < pattern.size();) {
        if (std::size_t n = token_at(pattern, i, width)) {
            out += padded(frame, width);
            i += n;
        } else {
            out += pattern[i++];
        }
    }
    return out;
}

std::string with_frame_token(const std::string& pattern) {
    if (has_frame_token(pattern)) return pattern;
    const std::filesystem::path p(pattern);
    const std::string ext = p.extension().string();
    if (ext.empty()) return pattern + ".####";
    return pattern.substr(0, pattern.size() - ext.size()) + ".####" + ext;
}

std::string replace_extension(const std::string& path, const std::string& extension) {
    std::filesystem::path p(path);
    p.replace_extension(extension);
    return p.string();
}

}  // namespace iamatree::scene

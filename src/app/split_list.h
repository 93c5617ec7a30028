#pragma once
// "a,b,,c" -> {"a", "b", "", "c"}: the pieces of an option value between separators, for the
// comma lists of `compare` (--metric, --conditions) and a condition's @variants.
#include <string>
#include <vector>

namespace iamatree::app {

inline std::vector<std::string> split_list(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = text.find(separator, start);
        parts.push_back(
            text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

}  // namespace iamatree::app

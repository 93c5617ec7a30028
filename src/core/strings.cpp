#include "core/strings.h"

namespace iamatree {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = lower(c);
    return out;
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) s += separator;
        s += items[i];
    }
    return s;
}

}  // namespace iamatree

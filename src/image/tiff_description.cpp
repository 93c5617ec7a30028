#include "image/tiff_description.h"

#include <algorithm>
#include <sstream>

namespace iamatree::image {
namespace {
constexpr const char* kFirstLine = "iamatree";

std::string one_line(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}
}  // namespace

std::string attributes_description(const std::vector<std::pair<std::string, std::string>>& attrs) {
    std::string text = std::string(kFirstLine) + "\n";
    for (const auto& [name, value] : attrs) text += one_line(name) + "=" + one_line(value) + "\n";
    return text;
}

std::map<std::string, std::string> description_attributes(const std::string& description) {
    std::map<std::string, std::string> attrs;
    std::istringstream in(description);
    std::string line;
    if (!std::getline(in, line) || line != kFirstLine) return attrs;
    while (std::getline(in, line)) {
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos || eq == 0) continue;
        attrs[line.substr(0, eq)] = line.substr(eq + 1);
    }
    return attrs;
}

}  // namespace iamatree::image

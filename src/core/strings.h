#pragma once
// Small string helpers used across modules (one definition each).
#include <string>
#include <string_view>
#include <vector>

namespace iamatree {

// ASCII lower case ("C3D" -> "c3d"); other bytes unchanged (no locale).
constexpr char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
std::string lower(std::string_view s);

// Items joined with `separator`: join({"a", "b"}, ", ") == "a, b".
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

}  // namespace iamatree

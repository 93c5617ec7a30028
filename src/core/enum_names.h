#pragma once
// Closed vocabularies — the values a user may type for an option in a TOML file or on the
// command line — as an `enum class` with its name table beside it. The one table serves the
// TOML reader (TomlTable::choice<E>), the command line (app/cli_choice.h: the check and the
// --help text) and every error message, so the allowed values are written once.
//
//   enum class Fruit { Apple, Pear };
//   inline constexpr EnumName<Fruit> kFruitNames[] = {{Fruit::Apple, "apple"},
//                                                     {Fruit::Pear, "pear"},
//                                                     {Fruit::Pear, "poire", kAlias}};
//   constexpr std::span<const EnumName<Fruit>> enum_names(Fruit) { return kFruitNames; }
//
// `enum_names` is found by argument-dependent lookup, so it is declared in the enum's own
// namespace. The first entry for a value is its canonical name; aliases are accepted on input
// (listed after the canonical names in messages) and never written.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace iamatree {

inline constexpr bool kAlias = true;

template <class E>
struct EnumName {
    E value;
    std::string_view name;
    bool alias = false;
};

// The canonical name of `value` ("" if the table lacks it, a programming error).
template <class E>
constexpr std::string_view enum_name(E value) {
    for (const EnumName<E>& e : enum_names(E{}))
        if (e.value == value && !e.alias) return e.name;
    return {};
}

// The value named `name` (exact, case-sensitive, aliases included), or nothing.
template <class E>
constexpr std::optional<E> enum_from_name(std::string_view name) {
    for (const EnumName<E>& e : enum_names(E{}))
        if (e.name == name) return e.value;
    return std::nullopt;
}

// Accepted names: canonical ones in table order, then aliases when asked.
template <class E>
std::vector<std::string> enum_choices(bool with_aliases = false) {
    std::vector<std::string> out;
    for (const EnumName<E>& e : enum_names(E{}))
        if (!e.alias) out.emplace_back(e.name);
    if (with_aliases)
        for (const EnumName<E>& e : enum_names(E{}))
            if (e.alias) out.emplace_back(e.name);
    return out;
}

// "a, b, c" (the canonical names), for help texts and "expected one of: …" messages.
template <class E>
std::string enum_choices_text() {
    std::string s;
    for (const std::string& n : enum_choices<E>()) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// The value named `name`, else an input error "unknown WHAT 'x' (expected one of: …)".
template <class E>
E parse_enum(std::string_view name, const std::string& what) {
    if (auto v = enum_from_name<E>(name)) return *v;
    throw_input_error(SourceLoc{}, "unknown " + what + " '" + std::string(name) +
                                       "' (expected one of: " + enum_choices_text<E>() + ")");
}

}  // namespace iamatree

#pragma once
// Command-line options whose values are a closed vocabulary (core/enum_names.h): the check,
// the value list in --help and the error all come from the enum's one name table, the same one
// TOML files are read with (TomlTable::choice<E>).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

#include "core/enum_names.h"
#include "core/strings.h"

namespace iamatree::app {

namespace detail {
template <class E>
CLI::Option* choice_option(CLI::App& app, const std::string& flags, const std::string& help,
                           std::function<void(E)> store) {
    CLI::Option* o = app.add_option_function<std::string>(
        flags, [store](const std::string& v) { store(*enum_from_name<E>(v)); }, help);
    o->check(CLI::IsMember(enum_choices<E>(true)));
    o->type_name("{" + join(enum_choices<E>(), ",") + "}");
    return o;
}
}  // namespace detail

// `--flag VALUE` stored into `target`; --help shows the accepted names and the default.
template <class E>
CLI::Option* add_choice_option(CLI::App& app, const std::string& flags, E& target,
                               const std::string& help) {
    CLI::Option* o = detail::choice_option<E>(app, flags, help, [&target](E v) { target = v; });
    o->default_str(std::string(enum_name(target)));
    return o;
}

// The same for an option without a default (unset = the command decides).
template <class E>
CLI::Option* add_choice_option(CLI::App& app, const std::string& flags, std::optional<E>& target,
                               const std::string& help) {
    return detail::choice_option<E>(app, flags, help, [&target](E v) { target = v; });
}

}  // namespace iamatree::app

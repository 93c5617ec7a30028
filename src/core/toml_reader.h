#pragma once
// Strict reading of user-edited TOML files (scenes, materials, mappings, palettes, marker sets).
// Every key read is recorded; reject_unknown() turns any other key into an error with file:line,
// so typos never pass silently. Range and type errors carry file:line too.
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree {

class TomlTable {
public:
    // `section` is the dotted path shown in messages ("camera", "tree[2].branch[0]").
    TomlTable(const toml::table& table, std::string file, std::string section);

    const std::string& file() const { return m_file; }
    const std::string& section() const { return m_section; }
    bool has(const std::string& key) const;
    int line_of(const std::string& key) const;  // line of the key's value, or of the table
    int line() const;                           // line of the table itself

    // Numbers (integers accepted for doubles). Missing -> default; out of [lo, hi] -> error.
    double number(const std::string& key, double default_value, double lo = -1e300,
                  double hi = 1e300) const;
    double required_number(const std::string& key, double lo = -1e300, double hi = 1e300) const;
    std::int64_t integer(const std::string& key, std::int64_t default_value,
                         std::int64_t lo = INT64_MIN, std::int64_t hi = INT64_MAX) const;
    bool boolean(const std::string& key, bool default_value) const;
    std::string string(const std::string& key, const std::string& default_value) const;
    std::string required_string(const std::string& key) const;
    // One value of a closed vocabulary (core/enum_names.h); an unknown name is an error that
    // lists the accepted ones.
    template <class E>
    E choice(const std::string& key, E default_value) const {
        const std::string v = string(key, std::string(enum_name(default_value)));
        if (auto e = enum_from_name<E>(v)) return *e;
        fail(key, "unknown value '" + v + "' (expected one of: " + enum_choices_text<E>() + ")");
    }
    // [x, y, z] of numbers.
    Vec3 vec3(const std::string& key, const Vec3& default_value) const;
    Vec3 required_vec3(const std::string& key) const;
    std::vector<double> number_array(const std::string& key) const;  // missing -> empty
    std::vector<std::string> string_array(const std::string& key) const;

    std::optional<TomlTable> table(const std::string& key) const;
    TomlTable required_table(const std::string& key) const;
    std::vector<TomlTable> table_array(const std::string& key) const;  // [[key]]; missing -> empty

    // Errors at the first key that no accessor above has read.
    void reject_unknown() const;
    // Marks a key as known without reading it (handled elsewhere).
    void accept(const std::string& key) const { m_used.insert(key); }

    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    const toml::table& raw() const { return *m_table; }

private:
    const toml::node* node(const std::string& key) const;
    const toml::table* m_table;
    std::string m_file;
    std::string m_section;
    mutable std::set<std::string> m_used;
};

// A parsed TOML file; keeps the toml::table alive for the TomlTable views into it.
struct TomlDocument {
    std::string file;
    toml::table table;
    TomlTable root() const { return TomlTable(table, file, ""); }
};

// Parses a file; syntax errors become input errors with file:line.
TomlDocument parse_toml_file(const std::string& path);
TomlDocument parse_toml_string(const std::string& text, const std::string& name);

}  // namespace iamatree

#include "core/toml_reader.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/strings.h"

namespace iamatree {
namespace {
std::string fmt_num(double x) {
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
}
}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string file, std::string section)
    : m_table(&table), m_file(std::move(file)), m_section(std::move(section)) {}

bool TomlTable::has(const std::string& key) const { return m_table->contains(key); }

const toml::node* TomlTable::node(const std::string& key) const {
    m_used.insert(key);
    return m_table->get(key);
}

int TomlTable::line() const { return static_cast<int>(m_table->source().begin.line); }

int TomlTable::line_of(const std::string& key) const {
    const toml::node* n = m_table->get(key);
    if (n && n->source().begin.line > 0) return static_cast<int>(n->source().begin.line);
    return line();
}

void TomlTable::fail(const std::string& key, const std::string& message) const {
    std::string where = m_section.empty() ? key : m_section + "." + key;
    if (key.empty()) where = m_section.empty() ? "(top level)" : m_section;
    throw_input_error(m_file, key.empty() ? line() : line_of(key), "'" + where + "': " + message);
}

double TomlTable::number(const std::string& key, double default_value, double lo, double hi) const {
    const toml::node* n = node(key);
    if (!n) return default_value;
    double v;
    if (auto f = n->as_floating_point())
        v = f->get();
    else if (auto i = n->as_integer())
        v = static_cast<double>(i->get());
    else
        fail(key, "expected a number");
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    if (v < lo || v > hi)
        fail(key, "value " + fmt_num(v) + " out of range (expected " + fmt_num(lo) + " to " +
                      fmt_num(hi) + ")");
    return v;
}

double TomlTable::required_number(const std::string& key, double lo, double hi) const {
    if (!has(key)) fail(key, "missing (expected a number)");
    return number(key, 0.0, lo, hi);
}

std::int64_t TomlTable::integer(const std::string& key, std::int64_t default_value, std::int64_t lo,
                                std::int64_t hi) const {
    const toml::node* n = node(key);
    if (!n) return default_value;
    auto i = n->as_integer();
    if (!i) fail(key, "expected an integer");
    std::int64_t v = i->get();
    if (v < lo || v > hi)
        fail(key, "value " + std::to_string(v) + " out of range (expected " + std::to_string(lo) +
                      " to " + std::to_string(hi) + ")");
    return v;
}

bool TomlTable::boolean(const std::string& key, bool default_value) const {
    const toml::node* n = node(key);
    if (!n) return default_value;
    auto b = n->as_boolean();
    if (!b) fail(key, "expected true or false");
    return b->get();
}

std::string TomlTable::string(const std::string& key, const std::string& default_value) const {
    const toml::node* n = node(key);
    if (!n) return default_value;
    auto s = n->as_string();
    if (!s) fail(key, "expected a string");
    return s->get();
}

std::string TomlTable::required_string(const std::string& key) const {
    if (!has(key)) fail(key, "missing (expected a string)");
    return string(key, "");
}

std::vector<double> TomlTable::number_array(const std::string& key) const {
    const toml::node* n = node(key);
    std::vector<double> out;
    if (!n) return out;
    auto a = n->as_array();
    if (!a) fail(key, "expected an array of numbers");
    for (const auto& e : *a) {
        if (auto f = e.as_floating_point())
            out.push_back(f->get());
        else if (auto i = e.as_integer())
            out.push_back(static_cast<double>(i->get()));
        else
            fail(key, "expected an array of numbers");
        if (!std::isfinite(out.back())) fail(key, "expected finite numbers");
    }
    return out;
}

std::vector<std::string> TomlTable::string_array(const std::string& key) const {
    const toml::node* n = node(key);
    std::vector<std::string> out;
    if (!n) return out;
    auto a = n->as_array();
    if (!a) fail(key, "expected an array of strings");
    for (const auto& e : *a) {
        auto s = e.as_string();
        if (!s) fail(key, "expected an array of strings");
        out.push_back(s->get());
    }
    return out;
}

Vec3 TomlTable::vec3(const std::string& key, const Vec3& default_value) const {
    if (!has(key)) {
        m_used.insert(key);
        return default_value;
    }
    std::vector<double> v = number_array(key);
    if (v.size() != 3) fail(key, "expected [x, y, z] (3 numbers), got " + std::to_string(v.size()));
    return Vec3(v[0], v[1], v[2]);
}

Vec3 TomlTable::required_vec3(const std::string& key) const {
    if (!has(key)) fail(key, "missing (expected [x, y, z])");
    return vec3(key, Vec3(0.0));
}

std::optional<TomlTable> TomlTable::table(const std::string& key) const {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    auto t = n->as_table();
    if (!t) fail(key, "expected a table");
    return TomlTable(*t, m_file, m_section.empty() ? key : m_section + "." + key);
}

TomlTable TomlTable::required_table(const std::string& key) const {
    auto t = table(key);
    if (!t) fail(key, "missing section (expected a table [" + key + "])");
    return *t;
}

std::vector<TomlTable> TomlTable::table_array(const std::string& key) const {
    const toml::node* n = node(key);
    std::vector<TomlTable> out;
    if (!n) return out;
    std::string base = m_section.empty() ? key : m_section + "." + key;
    if (auto t = n->as_table()) {  // a single [key] table is accepted as one element
        out.emplace_back(*t, m_file, base);
        return out;
    }
    auto a = n->as_array();
    if (!a) fail(key, "expected an array of tables [[" + key + "]]");
    for (size_t i = 0; i < a->size(); ++i) {
        auto t = (*a)[i].as_table();
        if (!t) fail(key, "expected an array of tables [[" + key + "]]");
        out.emplace_back(*t, m_file, base + "[" + std::to_string(i) + "]");
    }
    return out;
}

void TomlTable::reject_unknown() const {
    std::vector<std::string> known(m_used.begin(), m_used.end());
    for (const auto& [k, v] : *m_table) {
        std::string key(k.str());
        if (!m_used.count(key)) {
            std::string where = m_section.empty() ? key : m_section + "." + key;
            int line = v.source().begin.line > 0 ? static_cast<int>(v.source().begin.line)
                                                 : static_cast<int>(k.source().begin.line);
            throw_input_error(m_file, line,
                              "unknown key '" + where + "' (expected one of: " + join(known) + ")");
        }
    }
}

TomlDocument parse_toml_string(const std::string& text, const std::string& name) {
    TomlDocument doc;
    doc.file = name;
    try {
        doc.table = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw_input_error(name, static_cast<int>(e.source().begin.line),
                          "TOML syntax error: " + std::string(e.description()));
    }
    return doc;
}

TomlDocument parse_toml_file(const std::string& path) {
    return parse_toml_string(read_file(path, 64u << 20), path);
}

}  // namespace iamatree

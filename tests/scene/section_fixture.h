#pragma once
// One scene section ([[tree]], [[performer]]) parsed from TOML text in a fresh directory that
// holds a placeholder m.bvh, so a section's own validation can be tested without a real motion.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/toml_reader.h"
#include "support/test_support.h"

namespace iamatree::scene::test_support {

template <class Spec>
struct SectionFixture {
    using Parser = Spec (*)(const TomlTable&, const std::string&);
    SectionFixture(std::string key, Parser parser) : m_key(std::move(key)), m_parser(parser) {
        std::ofstream(dir / "m.bvh") << "HIERARCHY\n";
    }
    // The first [[key]] table of `text`.
    Spec parse(const std::string& text) {
        doc = parse_toml_string(text, (dir / "s.toml").string());
        const auto tables = doc.root().table_array(m_key);
        if (tables.empty()) throw std::runtime_error("no [[" + m_key + "]] table");
        return m_parser(tables[0], dir.string());
    }
    // The error message parse() throws, or "".
    std::string error(const std::string& text) {
        try {
            parse(text);
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }
    std::filesystem::path dir = test::temp_dir();
    TomlDocument doc;

private:
    std::string m_key;
    Parser m_parser;
};

}  // namespace iamatree::scene::test_support

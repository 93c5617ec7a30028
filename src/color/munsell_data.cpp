#include "color/munsell_data.h"

#include <charconv>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace iamatree::color {
namespace embedded {
// Generated from materials/munsell/ by src/color/CMakeLists.txt (null-terminated chunk lists).
extern const char* const kRenotationLchabCsv[];
extern const char* const kRenotationAuxCsv[];
}  // namespace embedded

namespace {

std::string join_chunks(const char* const* chunks) {
    std::string s;
    for (; *chunks != nullptr; ++chunks) s += *chunks;
    return s;
}

// Splits one CSV line into fields (the data files have no quoting).
std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(
            line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

template <typename T>
T parse_field(std::string_view s, const char* file, int line) {
    T v{};
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size())
        throw_internal_error(std::string("embedded ") + file + " line " + std::to_string(line) +
                             ": bad number '" + std::string(s) + "'");
    return v;
}

// Calls row(fields, line_number) for every data line (skips comments and the header).
template <typename Fn>
void for_each_row(const std::string& text, const char* file, std::size_t columns, Fn row) {
    std::size_t pos = 0;
    int line_no = 0;
    bool header_seen = false;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (line.empty() || line.front() == '#') continue;
        if (!header_seen) {  // first non-comment line is the column header
            header_seen = true;
            continue;
        }
        auto fields = split_fields(line);
        if (fields.size() != columns)
            throw_internal_error(std::string("embedded ") + file + " line " +
                                 std::to_string(line_no) + ": expected " + std::to_string(columns) +
                                 " fields");
        row(fields, line_no);
    }
}

void check_index(int i, int n, const char* file, int line) {
    if (i < 0 || i >= n)
        throw_internal_error(std::string("embedded ") + file + " line " + std::to_string(line) +
                             ": index out of range");
}

std::unique_ptr<RenotationTables> load_tables() {
    auto t = std::make_unique<RenotationTables>();
    constexpr int H = RenotationTables::kHues, V = RenotationTables::kValues,
                  D = RenotationTables::kDarkValues, C = RenotationTables::kHalfChromas;
    int count_main = 0, count_dark = 0, count_aux = 0;

    const char* lf = "renotation_lchab.csv";
    for_each_row(join_chunks(embedded::kRenotationLchabCsv), lf, 6,
                 [&](const std::vector<std::string_view>& f, int line) {
                     const int hue = parse_field<int>(f[1], lf, line);
                     const int v = parse_field<int>(f[2], lf, line);
                     const int c = parse_field<int>(f[3], lf, line);
                     const LchEntry e{parse_field<double>(f[4], lf, line),
                                      parse_field<double>(f[5], lf, line)};
                     check_index(hue, H, lf, line);
                     check_index(c, C, lf, line);
                     if (f[0] == "main") {
                         check_index(v, V, lf, line);
                         t->main[hue][v][c] = e;
                         ++count_main;
                     } else if (f[0] == "dark") {
                         check_index(v, D, lf, line);
                         t->dark[hue][v][c] = e;
                         ++count_dark;
                     } else {
                         throw_internal_error(std::string("embedded ") + lf + ": unknown table");
                     }
                 });

    const char* af = "renotation_aux.csv";
    for_each_row(join_chunks(embedded::kRenotationAuxCsv), af, 4,
                 [&](const std::vector<std::string_view>& f, int line) {
                     const int hue = parse_field<int>(f[1], af, line);
                     const int v = parse_field<int>(f[2], af, line);
                     const double x = parse_field<double>(f[3], af, line);
                     ++count_aux;
                     if (f[0] == "lstar") {
                         check_index(v, V, af, line);
                         t->lstar[v] = x;
                     } else if (f[0] == "lstar_dark") {
                         check_index(v, D, af, line);
                         t->lstar_dark[v] = x;
                     } else if (f[0] == "max_chroma") {
                         check_index(hue, H, af, line);
                         check_index(v, V, af, line);
                         t->max_chroma[hue][v] = static_cast<int>(x);
                     } else if (f[0] == "max_chroma_dark") {
                         check_index(hue, H, af, line);
                         check_index(v, D, af, line);
                         t->max_chroma_dark[hue][v] = static_cast<int>(x);
                     } else {
                         throw_internal_error(std::string("embedded ") + af + ": unknown table");
                     }
                 });

    if (count_main != H * V * C || count_dark != H * D * C || count_aux != V + D + H * V + H * D)
        throw_internal_error(
            "embedded Munsell renotation tables are incomplete (regenerate with "
            "tools/munsell/generate.sh)");
    return t;
}

}  // namespace

const RenotationTables& renotation_tables() {
    static const std::unique_ptr<RenotationTables> tables = load_tables();
    return *tables;
}

}  // namespace iamatree::color

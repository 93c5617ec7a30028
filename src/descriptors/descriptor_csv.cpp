#include "descriptors/descriptor_csv.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "descriptors/analysis.h"

namespace iamatree::descriptors {
namespace {
void append_number(std::string& out, double v) {
    if (std::isnan(v)) {
        out += "nan";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}
}  // namespace

std::string csv_header(bool normalised) {
    std::string h = "frame,time_s";
    for (const std::string& n : descriptor_names()) h += "," + n;
    if (normalised)
        for (const std::string& n : descriptor_names()) h += ",n_" + n;
    return h;
}

void write_descriptor_csv(const DescriptorTable& t, const Calibration* c, const std::string& path) {
    std::vector<const std::vector<double>*> cols;
    for (const std::string& n : descriptor_names()) cols.push_back(&t.column(n));
    std::string out = csv_header(c != nullptr) + "\n";
    out.reserve(static_cast<std::size_t>(t.frame_count()) * (c ? 360 : 200));
    for (int k = 0; k < t.frame_count(); ++k) {
        const std::size_t s = static_cast<std::size_t>(k);
        out += std::to_string(k);
        out += ',';
        append_number(out, t.time_s[s]);
        for (const auto* col : cols) {
            out += ',';
            append_number(out, (*col)[s]);
        }
        if (c)
            for (std::size_t q = 0; q < cols.size(); ++q) {
                out += ',';
                const double x = (*cols[q])[s];
                append_number(out, std::isnan(x) ? x : c->normalise(descriptor_names()[q], x));
            }
        out += '\n';
    }
    write_file_atomically(path, out);
}

DescriptorTable read_descriptor_csv(const std::string& path, double rate_hz) {
    const std::string text = read_file(path);
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line.rfind(csv_header(false), 0) != 0)
        throw_input_error(path, 1,
                          "not a descriptor CSV (expected the header '" + csv_header(false) + "')");
    DescriptorTable t;
    t.rate_hz = rate_hz;
    // A CSV does not record its options; its columns are taken as analysed with the defaults
    // (the summary JSON beside it has the options actually used).
    AnalysisOptions defaults;
    defaults.rate_hz = rate_hz;
    t.window_frames = column_windows(defaults);
    const auto& names = descriptor_names();
    for (const auto& n : names) t.columns[n];
    int lineno = 1;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.empty()) continue;
        std::vector<double> v;
        std::size_t pos = 0;
        while (pos <= line.size()) {
            const std::size_t end = std::min(line.find(',', pos), line.size());
            const std::string cell = line.substr(pos, end - pos);
            double x = 0.0;
            if (cell == "nan")
                x = std::nan("");
            else {
                const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), x);
                if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
                    throw_input_error(path, lineno, "bad number '" + cell + "'");
            }
            v.push_back(x);
            pos = end + 1;
        }
        if (v.size() < names.size() + 2) throw_input_error(path, lineno, "too few columns");
        t.time_s.push_back(v[1]);
        for (std::size_t q = 0; q < names.size(); ++q) t.columns[names[q]].push_back(v[q + 2]);
    }
    return t;
}

}  // namespace iamatree::descriptors

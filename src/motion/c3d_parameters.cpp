#include "motion/c3d_parameters.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>

#include "core/error.h"

namespace iamatree::motion {
namespace {

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string trim_right(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0' || s.back() == '\t')) s.pop_back();
    return s;
}

// DEC VAX F-float: bytes (b0 b1 b2 b3) hold 16-bit words with the sign, 8-bit exponent (bias
// 128) and the high fraction in the first word; value = (-1)^s * 0.1f * 2^(e-128) with a hidden
// leading 1 after the binary point. Exponent 0 is zero (or a reserved operand): return 0.
float dec_to_float(const unsigned char* p) {
    const std::uint32_t hi =
        static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8);
    const std::uint32_t lo =
        static_cast<std::uint32_t>(p[2]) | (static_cast<std::uint32_t>(p[3]) << 8);
    const std::uint32_t bits = (hi << 16) | lo;
    const int exponent = static_cast<int>((bits >> 23) & 0xFF);
    if (exponent == 0) return 0.0f;
    const std::uint32_t fraction = bits & 0x7FFFFF;
    // mantissa in [0.5, 1): 0.5 + fraction / 2^24
    const double mantissa = 0.5 + static_cast<double>(fraction) / 16777216.0;
    const double v = std::ldexp(mantissa, exponent - 128);
    return static_cast<float>((bits & 0x80000000u) ? -v : v);
}

}  // namespace

void fail_at(const std::string& file, std::size_t offset, const std::string& message) {
    throw_input_error(SourceLoc{file, 0, static_cast<std::int64_t>(offset)}, message);
}

std::string_view processor_name(C3dProcessor p) {
    switch (p) {
        case C3dProcessor::Intel:
            return "intel";
        case C3dProcessor::Dec:
            return "dec";
        case C3dProcessor::Mips:
            return "mips";
    }
    return "intel";
}

std::int16_t C3dDecoder::int16(const unsigned char* p) const {
    // Intel and DEC store integers little-endian, MIPS big-endian.
    const std::uint16_t v = processor == C3dProcessor::Mips
                                ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                                : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    return static_cast<std::int16_t>(v);
}

float C3dDecoder::float32(const unsigned char* p) const {
    std::uint32_t bits = 0;
    switch (processor) {
        case C3dProcessor::Intel:
            bits = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                   (static_cast<std::uint32_t>(p[2]) << 16) |
                   (static_cast<std::uint32_t>(p[3]) << 24);
            break;
        case C3dProcessor::Mips:
            bits = (static_cast<std::uint32_t>(p[0]) << 24) |
                   (static_cast<std::uint32_t>(p[1]) << 16) |
                   (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
            break;
        case C3dProcessor::Dec:
            return dec_to_float(p);
    }
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

std::size_t C3dParameter::count() const {
    if (type == -1) {
        if (dims.empty()) return chars.empty() ? 0 : 1;
        if (dims[0] == 0) return 0;  // zero-length strings: nothing stored, whatever the count
        std::size_t n = 1;
        for (std::size_t i = 1; i < dims.size(); ++i) n *= static_cast<std::size_t>(dims[i]);
        return n;
    }
    return numbers.size();
}

double C3dParameter::number(std::size_t i, bool as_unsigned) const {
    if (i >= numbers.size()) return std::nan("");
    if (as_unsigned && type == 2) return static_cast<double>(static_cast<std::uint16_t>(raw[i]));
    if (as_unsigned && type == 1) return static_cast<double>(static_cast<std::uint8_t>(raw[i]));
    return numbers[i];
}

std::vector<std::string> C3dParameter::strings() const {
    std::vector<std::string> out;
    if (type != -1) return out;
    if (dims.empty()) {
        if (!chars.empty()) out.push_back(trim_right(chars));
        return out;
    }
    const std::size_t len = static_cast<std::size_t>(dims[0]);
    const std::size_t n = count();
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::string s =
            (len == 0 || i * len >= chars.size()) ? std::string() : chars.substr(i * len, len);
        // Leading blanks are kept out too: some writers pad on the left.
        std::size_t b = 0;
        while (b < s.size() && s[b] == ' ') ++b;
        out.push_back(trim_right(s.substr(b)));
    }
    return out;
}

std::string C3dParameter::string() const {
    auto s = strings();
    return s.empty() ? std::string() : s.front();
}

const C3dParameter* C3dParameterSection::find(std::string_view group, std::string_view name) const {
    for (const auto& p : parameters)
        if (p.group == group && p.name == name) return &p;
    return nullptr;
}

bool C3dParameterSection::has_group(std::string_view group) const {
    for (const auto& g : groups)
        if (g.name == group) return true;
    return false;
}

C3dParameterSection parse_c3d_parameters(std::string_view bytes, std::size_t start,
                                         const std::string& file) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t size = bytes.size();
    auto fail = [&file](std::size_t offset, const std::string& msg) { fail_at(file, offset, msg); };
    if (start + 4 > size)
        fail(start, "parameter section header: truncated (expected 4 bytes, file has " +
                        std::to_string(size) + " bytes)");

    C3dParameterSection section;
    section.declared_blocks = data[start + 2];
    const int proc = data[start + 3];
    if (proc < 84 || proc > 86)
        fail(start + 3, "parameter section processor type: " + std::to_string(proc) +
                            " (expected 84 Intel, 85 DEC or 86 MIPS)");
    section.processor = static_cast<C3dProcessor>(proc);
    const C3dDecoder dec{section.processor};

    std::map<int, std::string> group_names;
    std::vector<int> param_group_ids;
    std::size_t pos = start + 4;
    // Each record moves strictly forward, so the loop ends within size/5 iterations.
    while (pos + 2 <= size) {
        const std::size_t record = pos;
        const int name_len_signed = static_cast<std::int8_t>(data[pos]);
        const int id = static_cast<std::int8_t>(data[pos + 1]);
        if (name_len_signed == 0 || id == 0) break;  // end marker used by several writers
        const bool locked = name_len_signed < 0;
        const std::size_t name_len = static_cast<std::size_t>(std::abs(name_len_signed));
        pos += 2;
        if (pos + name_len + 2 > size)
            fail(record, "parameter record name: truncated (name length " +
                             std::to_string(name_len) + ", file has " + std::to_string(size) +
                             " bytes)");
        std::string name = upper(trim_right(std::string(bytes.substr(pos, name_len))));
        pos += name_len;
        const std::size_t offset_field = pos;
        const int next_offset = dec.uint16(data + pos);
        pos += 2;
        // The record's own end, used only to bound its fields.
        const std::size_t next =
            next_offset == 0 ? size : offset_field + static_cast<std::size_t>(next_offset);
        if (next_offset != 0 && next > size)
            fail(offset_field,
                 "parameter '" + name + "' next-record offset " + std::to_string(next_offset) +
                     " points past the end of the file (" + std::to_string(size) + " bytes)");
        if (id < 0) {
            C3dGroup g;
            g.id = -id;
            g.name = name;
            g.locked = locked;
            if (pos < size) {
                const std::size_t dl = data[pos];
                if (pos + 1 + dl <= size)
                    g.description = trim_right(std::string(bytes.substr(pos + 1, dl)));
            }
            group_names[g.id] = g.name;
            section.groups.push_back(std::move(g));
        } else {
            C3dParameter p;
            p.name = name;
            p.locked = locked;
            p.offset = static_cast<std::int64_t>(record);
            if (pos + 2 > size) fail(pos, "parameter '" + name + "' type/dimensions: truncated");
            p.type = static_cast<std::int8_t>(data[pos]);
            if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
                fail(pos, "parameter '" + name + "' type " + std::to_string(p.type) +
                              " (expected -1 char, 1 byte, 2 int16 or 4 float)");
            const int ndims = data[pos + 1];
            pos += 2;
            if (ndims > 7)
                fail(pos - 1, "parameter '" + name + "' has " + std::to_string(ndims) +
                                  " dimensions (expected at most 7)");
            if (pos + static_cast<std::size_t>(ndims) > size)
                fail(pos, "parameter '" + name + "' dimensions: truncated");
            std::uint64_t elements = 1;  // <= 255^7 fits in 64 bits
            for (int d = 0; d < ndims; ++d) {
                p.dims.push_back(data[pos + d]);
                elements *= data[pos + d];
            }
            pos += static_cast<std::size_t>(ndims);
            const std::uint64_t nbytes = elements * static_cast<std::uint64_t>(std::abs(p.type));
            if (nbytes > size - pos)
                fail(pos, "parameter '" + name + "' data: " + std::to_string(nbytes) +
                              " bytes declared but only " + std::to_string(size - pos) + " remain");
            const auto n = static_cast<std::size_t>(elements);
            if (p.type == -1) {
                p.chars.assign(bytes.substr(pos, n));
            } else {
                p.numbers.resize(n);
                p.raw.resize(n);
                for (std::size_t i = 0; i < n; ++i) {
                    const unsigned char* q =
                        data + pos + i * static_cast<std::size_t>(std::abs(p.type));
                    if (p.type == 1) {
                        p.raw[i] = static_cast<std::int8_t>(q[0]);
                        p.numbers[i] = p.raw[i];
                    } else if (p.type == 2) {
                        p.raw[i] = dec.int16(q);
                        p.numbers[i] = p.raw[i];
                    } else {
                        p.numbers[i] = dec.float32(q);
                        p.raw[i] = 0;
                    }
                }
            }
            pos += static_cast<std::size_t>(nbytes);
            if (pos < size) {
                const std::size_t dl = data[pos];
                if (pos + 1 + dl <= size)
                    p.description = trim_right(std::string(bytes.substr(pos + 1, dl)));
            }
            param_group_ids.push_back(id);
            section.parameters.push_back(std::move(p));
        }
        if (next_offset == 0) break;
        if (next <= record)
            fail(offset_field, "parameter '" + name + "' next-record offset does not move forward");
        pos = next;
    }
    // Groups may be declared after their parameters: resolve names at the end.
    for (std::size_t i = 0; i < section.parameters.size(); ++i) {
        auto it = group_names.find(param_group_ids[i]);
        section.parameters[i].group =
            it != group_names.end() ? it->second : "GROUP" + std::to_string(param_group_ids[i]);
    }
    return section;
}

}  // namespace iamatree::motion

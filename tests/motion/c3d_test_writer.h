#pragma once
// A tiny C3D writer for tests (ezc3d-style: build files in code, then corrupt bytes). Writes
// every processor format (Intel, DEC, MIPS) and both storages (int16 x scale, float).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "motion/c3d_parameters.h"

namespace iamatree::test {

struct C3dExtraParameter {
    std::string group;  // must be POINT, ANALOG or TRIAL
    std::string name;
    int type = 2;  // -1, 1, 2, 4
    std::vector<int> dims;
    std::vector<double> numbers;  // numeric types
    std::string chars;            // type -1
};

struct C3dSpec {
    motion::C3dProcessor processor = motion::C3dProcessor::Intel;
    bool float_storage = false;
    double scale = 0.1;  // |POINT:SCALE|
    double rate = 100.0;
    int first_frame = 1;
    int frames = 20;
    std::vector<std::string> labels = {"A", "B", "C"};  // stored labels
    int used = -1;                                      // POINT:USED; -1 = labels.size()
    std::string units = "mm";
    int analog_channels = 0;
    int analog_spf = 0;
    int header_last_frame = -1;       // -1 = first_frame + frames - 1 (clamped to 65535)
    bool write_point_frames = false;  // POINT:FRAMES (int16, or float if frames > 65535)
    std::vector<C3dExtraParameter> extra;
    // Sample value (file units) of point p at frame f; invalid(f, p) writes residual -1.
    std::function<std::array<double, 3>(int f, int p)> value = [](int f, int p) {
        return std::array<double, 3>{100.0 + 10.0 * p + 0.5 * f,
                                     200.0 - 3.0 * p + 50.0 * std::sin(0.1 * f),
                                     800.0 + p + 0.25 * f};
    };
    std::function<bool(int f, int p)> invalid = [](int, int) { return false; };
};

class C3dBytes {
public:
    explicit C3dBytes(motion::C3dProcessor p) : m_p(p) {}
    void u8(int v) { m_b.push_back(static_cast<char>(v & 0xFF)); }
    void i16(int v) {
        const auto u = static_cast<std::uint16_t>(v);
        if (m_p == motion::C3dProcessor::Mips) {
            u8(u >> 8);
            u8(u);
        } else {
            u8(u);
            u8(u >> 8);
        }
    }
    void f32(double v) {
        const auto fv = static_cast<float>(v);
        if (m_p == motion::C3dProcessor::Dec) {
            // Inverse of the DEC F-float decoding: v = m 2^(e-128), m in [0.5, 1).
            std::uint32_t bits = 0;
            if (fv != 0.0f) {
                int e = 0;
                const double m = std::frexp(std::fabs(static_cast<double>(fv)), &e);
                const auto frac =
                    static_cast<std::uint32_t>(std::llround((m - 0.5) * 16777216.0)) & 0x7FFFFF;
                bits = (fv < 0 ? 0x80000000u : 0u) | (static_cast<std::uint32_t>(e + 128) << 23) |
                       frac;
            }
            const std::uint16_t hi = bits >> 16, lo = bits & 0xFFFF;
            u8(hi);
            u8(hi >> 8);
            u8(lo);
            u8(lo >> 8);
            return;
        }
        std::uint32_t bits;
        std::memcpy(&bits, &fv, 4);
        if (m_p == motion::C3dProcessor::Mips) {
            u8(bits >> 24);
            u8(bits >> 16);
            u8(bits >> 8);
            u8(bits);
        } else {
            u8(bits);
            u8(bits >> 8);
            u8(bits >> 16);
            u8(bits >> 24);
        }
    }
    void text(const std::string& s) { m_b += s; }
    void pad_to_block() {
        while (m_b.size() % 512) m_b.push_back('\0');
    }
    std::string& bytes() { return m_b; }
    std::size_t size() const { return m_b.size(); }

private:
    motion::C3dProcessor m_p;
    std::string m_b;
};

inline std::string write_c3d(const C3dSpec& s) {
    using motion::C3dProcessor;
    const int used = s.used >= 0 ? s.used : static_cast<int>(s.labels.size());
    const int analog_values = s.analog_channels * s.analog_spf;

    // Parameter records.
    C3dBytes params(s.processor);
    params.u8(1);
    params.u8(0x50);
    params.u8(0);  // block count, patched below
    params.u8(static_cast<int>(s.processor));
    auto group = [&](int id, const std::string& name) {
        params.u8(static_cast<int>(name.size()));
        params.u8(-id);
        params.text(name);
        params.i16(3);  // offset field (2) + desc length byte (1)
        params.u8(0);
    };
    std::vector<std::size_t> offset_fields;
    auto param = [&](int gid, const C3dExtraParameter& p) {
        params.u8(static_cast<int>(p.name.size()));
        params.u8(gid);
        params.text(p.name);
        std::size_t data_size = 1;
        for (int d : p.dims) data_size *= static_cast<std::size_t>(d);
        data_size *= static_cast<std::size_t>(std::abs(p.type));
        params.i16(static_cast<int>(2 + 2 + p.dims.size() + data_size + 1));
        params.u8(p.type);
        params.u8(static_cast<int>(p.dims.size()));
        for (int d : p.dims) params.u8(d);
        if (p.type == -1) {
            std::string c = p.chars;
            c.resize(data_size, ' ');
            params.text(c);
        } else {
            for (std::size_t i = 0; i < data_size / std::abs(p.type); ++i) {
                const double v = i < p.numbers.size() ? p.numbers[i] : 0.0;
                if (p.type == 1)
                    params.u8(static_cast<int>(v));
                else if (p.type == 2)
                    params.i16(static_cast<int>(v));
                else
                    params.f32(v);
            }
        }
        params.u8(0);
    };
    auto num = [](std::string g, std::string n, int type, double v) {
        return C3dExtraParameter{g, n, type, {}, {v}, {}};
    };
    auto str = [](std::string g, std::string n, const std::string& v) {
        return C3dExtraParameter{g, n, -1, {static_cast<int>(v.size())}, {}, v};
    };
    std::vector<C3dExtraParameter> all;
    // Data start is computed from the parameter size; write a placeholder first.
    std::size_t label_len = 4;
    for (const auto& l : s.labels) label_len = std::max(label_len, l.size());
    std::string label_chars;
    for (const auto& l : s.labels) {
        std::string x = l;
        x.resize(label_len, ' ');
        label_chars += x;
    }
    all.push_back(num("POINT", "USED", 2, used));
    all.push_back(num("POINT", "SCALE", 4, s.float_storage ? -s.scale : s.scale));
    all.push_back(num("POINT", "RATE", 4, s.rate));
    all.push_back(num("POINT", "DATA_START", 2, 0));  // patched below
    all.push_back(
        C3dExtraParameter{"POINT",
                          "LABELS",
                          -1,
                          {static_cast<int>(label_len), static_cast<int>(s.labels.size())},
                          {},
                          label_chars});
    all.push_back(str("POINT", "UNITS", s.units));
    all.push_back(str("POINT", "X_SCREEN", "+X"));
    all.push_back(str("POINT", "Y_SCREEN", "+Z"));
    if (s.write_point_frames)
        all.push_back(s.frames > 65535 ? num("POINT", "FRAMES", 4, s.frames)
                                       : num("POINT", "FRAMES", 2, s.frames));
    all.push_back(num("ANALOG", "USED", 2, s.analog_channels));
    all.push_back(num("ANALOG", "RATE", 4, s.rate * s.analog_spf));
    for (const auto& e : s.extra) all.push_back(e);

    auto build = [&](int data_block) {
        group(1, "POINT");
        group(2, "ANALOG");
        group(3, "TRIAL");
        for (auto p : all) {
            if (p.group == "POINT" && p.name == "DATA_START")
                p.numbers = {static_cast<double>(data_block)};
            param(p.group == "POINT" ? 1 : p.group == "ANALOG" ? 2 : 3, p);
        }
        // Terminating record: offset 0 ends the section.
        params.u8(0);
        params.u8(0);
        params.pad_to_block();
    };
    C3dBytes head = params;  // 4-byte section header only
    build(0);
    const int param_blocks = static_cast<int>(params.size() / 512);
    const int data_block = 2 + param_blocks;
    params = head;
    build(data_block);
    params.bytes()[2] = static_cast<char>(param_blocks);

    // Header.
    C3dBytes h(s.processor);
    h.u8(2);
    h.u8(0x50);
    h.i16(used);
    h.i16(analog_values);
    h.i16(s.first_frame);
    const int last = s.header_last_frame >= 0 ? s.header_last_frame
                                              : std::min(s.first_frame + s.frames - 1, 65535);
    h.i16(last);
    h.i16(10);  // max interpolation gap
    h.f32(s.float_storage ? -s.scale : s.scale);
    h.i16(data_block);
    h.i16(s.analog_spf);
    h.f32(s.rate);
    h.pad_to_block();

    // Data.
    C3dBytes d(s.processor);
    for (int f = 0; f < s.frames; ++f) {
        for (int p = 0; p < used; ++p) {
            const auto v = s.value(f, p);
            const bool bad = s.invalid(f, p);
            if (s.float_storage) {
                for (double c : v) d.f32(bad ? 0.0 : c);
                d.f32(bad ? -1.0 : 2.0);  // residual word: residual 2, no cameras
            } else {
                for (double c : v) d.i16(bad ? 0 : static_cast<int>(std::lround(c / s.scale)));
                d.i16(bad ? -1 : 2);
            }
        }
        for (int a = 0; a < analog_values; ++a) {
            if (s.float_storage)
                d.f32(a * 0.5);
            else
                d.i16(a);
        }
    }
    d.pad_to_block();
    return h.bytes() + params.bytes() + d.bytes();
}

}  // namespace iamatree::test

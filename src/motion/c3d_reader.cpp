#include "motion/c3d_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "motion/c3d_header_check.h"

namespace iamatree::motion {
namespace {

constexpr std::size_t kBlock = 512;
constexpr std::int64_t kMaxFrames = 100'000'000;  // beyond any capture; guards 0-byte frames

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// Offset of a parameter's record, or of a header field when the parameter is absent.
std::size_t where(const C3dParameter* p, std::size_t header_byte) {
    return p ? static_cast<std::size_t>(p->offset) : header_byte;
}

// Decodes every frame's points; analog samples are skipped. Templated so the inner loop has
// no per-sample branching on processor or storage (memory-bandwidth bound).
template <C3dProcessor P, bool Float>
void decode_points(const unsigned char* data, C3dFile& f) {
    const C3dDecoder dec{P};
    const std::size_t points = static_cast<std::size_t>(f.point_count);
    const auto scale = static_cast<float>(f.point_scale);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    constexpr std::size_t word = Float ? 4 : 2;
    for (int fr = 0; fr < f.frame_count; ++fr) {
        const unsigned char* p =
            data + f.data_start + static_cast<std::int64_t>(fr) * f.frame_bytes;
        float* out = f.xyz.data() + static_cast<std::size_t>(fr) * points * 3;
        float* w4 = f.fourth.data() + static_cast<std::size_t>(fr) * points;
        for (std::size_t i = 0; i < points; ++i, p += 4 * word) {
            float x, y, z, r;
            if constexpr (Float) {
                x = dec.float32(p);
                y = dec.float32(p + 4);
                z = dec.float32(p + 8);
                r = dec.float32(p + 12);
            } else {
                x = dec.int16(p) * scale;
                y = dec.int16(p + 2) * scale;
                z = dec.int16(p + 4) * scale;
                r = dec.int16(p + 6);
            }
            w4[i] = r;
            // Residual word < 0 marks an invalid point (c3d.org); exact (0,0,0) is the other
            // common missing-marker encoding (BTK, Vicon) and never a real measurement.
            const bool invalid = r < 0.0f || std::isnan(r) || (x == 0.0f && y == 0.0f && z == 0.0f);
            out[3 * i + 0] = invalid ? nan : x;
            out[3 * i + 1] = invalid ? nan : y;
            out[3 * i + 2] = invalid ? nan : z;
        }
    }
}

template <C3dProcessor P>
void decode_points(const unsigned char* data, C3dFile& f) {
    if (f.float_storage)
        decode_points<P, true>(data, f);
    else
        decode_points<P, false>(data, f);
}

// Labels end up in JSON and messages: keep printable ASCII, replace anything else with '_'.
std::string printable(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) c = '_';
    return s;
}

std::vector<std::string> unique_labels(std::vector<std::string> labels,
                                       std::vector<std::string>& notes) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        std::string& l = labels[i];
        if (l.empty()) {
            l = "point" + std::to_string(i + 1);
            notes.push_back("point " + std::to_string(i + 1) + " has no label; named '" + l + "'");
        }
        if (seen.count(l)) {
            std::string base = l;
            int k = 2;
            while (seen.count(base + "_" + std::to_string(k))) ++k;
            l = base + "_" + std::to_string(k);
            notes.push_back("duplicate label '" + base + "' at point " + std::to_string(i + 1) +
                            " renamed '" + l + "'");
        }
        seen.insert(l);
    }
    return labels;
}

}  // namespace

C3dFile parse_c3d(std::string_view bytes, std::string name) {
    C3dFile f;
    f.name = std::move(name);
    const std::string& file = f.name;
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t size = bytes.size();

    if (size < kBlock)
        fail_at(file, 0,
                "header: truncated (" + std::to_string(size) +
                    " bytes; a C3D file has at least a 512-byte header)");
    if (data[1] != 0x50)
        fail_at(file, 1,
                "header key byte is " + std::to_string(data[1]) +
                    " (expected 80 = 0x50: not a C3D file)");
    const std::size_t param_block = data[0];
    if (param_block == 0 || (param_block - 1) * kBlock + 4 > size)
        fail_at(file, 0,
                "header parameter-section pointer: block " + std::to_string(param_block) +
                    " is outside the file (" + std::to_string(size) + " bytes, " +
                    std::to_string((size + kBlock - 1) / kBlock) + " blocks)");
    std::size_t param_start = (param_block - 1) * kBlock;
    // Files with a wrong parameter pointer exist (c3d.org notes): if the pointed block has no
    // valid processor byte but block 2 (the usual place) has, read block 2.
    auto proc_ok = [&](std::size_t at) {
        return at + 4 <= size && data[at + 3] >= 84 && data[at + 3] <= 86;
    };
    if (!proc_ok(param_start) && param_start != kBlock && proc_ok(kBlock)) param_start = kBlock;
    f.parameters = parse_c3d_parameters(bytes, param_start, file);
    const C3dParameterSection& ps = f.parameters;
    f.processor = ps.processor;
    const C3dDecoder dec{f.processor};

    // Header words (1-based word n at byte 2(n-1)).
    const int h_points = dec.uint16(data + 2);
    const int h_analog_values = dec.uint16(data + 4);
    const int h_first = dec.uint16(data + 6);
    const int h_last = dec.uint16(data + 8);
    const float h_scale = dec.float32(data + 12);
    const int h_data_block = dec.uint16(data + 16);
    const int h_analog_spf = dec.uint16(data + 18);
    const float h_rate = dec.float32(data + 20);
    f.header_conflicts = c3d_header_conflicts({h_points, h_first, h_last, h_scale, h_rate}, ps);
    f.notes.insert(f.notes.end(), f.header_conflicts.begin(), f.header_conflicts.end());

    // --- Rate: POINT:RATE, else the header's.
    const C3dParameter* p_rate = ps.find("POINT", "RATE");
    double rate = p_rate && p_rate->count() > 0 ? p_rate->number(0) : std::nan("");
    if (!(std::isfinite(rate) && rate > 0.0)) {
        if (std::isfinite(h_rate) && h_rate > 0.0f) {
            if (p_rate)
                f.notes.push_back("POINT:RATE is " + fmt(rate) + "; using the header rate " +
                                  fmt(h_rate));
            rate = h_rate;
        } else {
            fail_at(file, where(p_rate, 20),
                    std::string(p_rate ? "POINT:RATE" : "header frame rate") + " is " +
                        fmt(p_rate ? rate : h_rate) + " (expected a positive frame rate in Hz)");
        }
    }
    if (rate > 1e6)
        fail_at(file, where(p_rate, 20),
                "POINT:RATE " + fmt(rate) + " Hz is absurd (expected <= 1e6)");
    f.rate_hz = rate;

    // --- Scale and storage: negative scale = float storage.
    const C3dParameter* p_scale = ps.find("POINT", "SCALE");
    double scale = p_scale && p_scale->count() > 0 ? p_scale->number(0) : h_scale;
    if (!std::isfinite(scale))
        fail_at(file, where(p_scale, 12),
                std::string(p_scale ? "POINT:SCALE" : "header scale") + " is " + fmt(scale) +
                    " (expected a finite number; negative = float storage)");
    f.float_storage = scale < 0.0;
    f.point_scale = std::fabs(scale);

    // --- Points per frame.
    const C3dParameter* p_used = ps.find("POINT", "USED");
    const int used =
        p_used && p_used->count() > 0 ? static_cast<int>(p_used->number(0, true)) : h_points;
    if (!f.float_storage && f.point_scale == 0.0 && std::max(used, h_points) > 0)
        fail_at(file, where(p_scale, 12),
                "POINT:SCALE is 0 (expected a non-zero scale for integer points)");

    // --- Analog layout.
    const C3dParameter* p_ause = ps.find("ANALOG", "USED");
    const C3dParameter* p_arate = ps.find("ANALOG", "RATE");
    int channels = p_ause && p_ause->count() > 0
                       ? static_cast<int>(p_ause->number(0, true))
                       : (h_analog_spf > 0 ? h_analog_values / h_analog_spf : 0);
    double arate = p_arate && p_arate->count() > 0 ? p_arate->number(0) : rate * h_analog_spf;
    int spf = 0;
    if (channels > 0) {
        if (!(std::isfinite(arate) && arate > 0.0)) {
            if (h_analog_spf > 0) {
                f.notes.push_back("ANALOG:RATE is " + fmt(arate) +
                                  "; using the header's samples per frame");
                arate = rate * h_analog_spf;
            } else {
                fail_at(file, where(p_arate, 18),
                        "ANALOG:RATE is " + fmt(arate) + " with " + std::to_string(channels) +
                            " analog channels (expected a positive rate in Hz)");
            }
        }
        const double ratio = arate / rate;
        if (ratio > 65535.0)
            fail_at(file, where(p_arate, 18),
                    "ANALOG:RATE " + fmt(arate) + " Hz is absurd for POINT:RATE " + fmt(rate));
        spf = static_cast<int>(std::lround(ratio));
        if (spf < 1) spf = 1;
        if (std::fabs(ratio - spf) > 1e-3)
            f.notes.push_back("ANALOG:RATE " + fmt(arate) + " is not a multiple of POINT:RATE " +
                              fmt(rate));
    }
    f.analog_channels = channels;
    f.analog_rate_hz = channels > 0 ? arate : 0.0;
    f.analog_samples_per_frame = spf;

    // --- Data start.
    const C3dParameter* p_start = ps.find("POINT", "DATA_START");
    const int param_start_block =
        p_start && p_start->count() > 0 ? static_cast<int>(p_start->number(0, true)) : 0;
    auto start_ok = [&](int block) {
        return block >= 2 && static_cast<std::size_t>(block - 1) * kBlock <= size;
    };
    int data_block = h_data_block;
    if (!start_ok(data_block)) {
        if (start_ok(param_start_block)) {
            f.notes.push_back("header data-start block " + std::to_string(h_data_block) +
                              " is invalid; using POINT:DATA_START " +
                              std::to_string(param_start_block));
            data_block = param_start_block;
        } else {
            fail_at(file, 16,
                    "header data-start block " + std::to_string(h_data_block) +
                        " is outside the file (" + std::to_string(size) + " bytes)");
        }
    } else if (param_start_block != 0 && param_start_block != h_data_block) {
        f.notes.push_back("POINT:DATA_START " + std::to_string(param_start_block) +
                          " differs from the header's " + std::to_string(h_data_block) +
                          "; using the header");
    }
    f.data_start = static_cast<std::int64_t>(data_block - 1) * static_cast<std::int64_t>(kBlock);

    // --- Frames: header first/last, with the 65535 overflow conventions.
    f.first_frame = h_first;
    std::int64_t frames = h_last >= h_first ? std::int64_t{h_last} - h_first + 1 : 0;
    bool frames_from_file_size = false;
    const C3dParameter* t_start = ps.find("TRIAL", "ACTUAL_START_FIELD");
    const C3dParameter* t_end = ps.find("TRIAL", "ACTUAL_END_FIELD");
    const C3dParameter* p_frames = ps.find("POINT", "FRAMES");
    auto field32 = [](const C3dParameter* p) -> std::int64_t {
        // Two int16 words, low then high, read unsigned (Vicon's 32-bit frame numbers).
        return static_cast<std::int64_t>(p->number(0, true)) +
               65536 * static_cast<std::int64_t>(p->number(1, true));
    };
    if (t_start && t_end && t_start->type == 2 && t_end->type == 2 && t_start->count() >= 2 &&
        t_end->count() >= 2 && field32(t_end) >= field32(t_start) && field32(t_start) > 0 &&
        (h_last == 65535 || field32(t_end) > 65535)) {
        f.first_frame = static_cast<int>(std::min<std::int64_t>(field32(t_start), INT32_MAX));
        frames = field32(t_end) - field32(t_start) + 1;
    } else if (p_frames && p_frames->count() > 0 && p_frames->type != -1 &&
               std::isfinite(p_frames->number(0, true)) &&
               p_frames->number(0, true) > static_cast<double>(frames) &&
               (h_last == 65535 || h_last < h_first || p_frames->type == 4)) {
        // POINT:FRAMES as unsigned int16 (up to 65535) or as float beyond.
        frames = static_cast<std::int64_t>(std::min(p_frames->number(0, true), 1e12));
    } else if (h_last == 65535 || h_last < h_first) {
        frames_from_file_size = true;  // resolved below once the frame size is known
    }

    // --- Layout: prefer parameter counts, fall back to the header's when only those fit.
    struct Layout {
        int points;
        std::int64_t analog_values;
    };
    std::vector<Layout> layouts;
    const std::int64_t param_analog = static_cast<std::int64_t>(channels) * spf;  // < 2^32
    for (int pts : {used, h_points})
        for (std::int64_t an : {param_analog, static_cast<std::int64_t>(h_analog_values)}) {
            Layout l{pts, an};
            bool dup = false;
            for (const auto& o : layouts)
                dup = dup || (o.points == l.points && o.analog_values == l.analog_values);
            if (!dup) layouts.push_back(l);
        }
    const std::int64_t available = static_cast<std::int64_t>(size) - f.data_start;
    auto frame_bytes_of = [&](const Layout& l) {
        return (4 * static_cast<std::int64_t>(l.points) + l.analog_values) *
               (f.float_storage ? 4 : 2);
    };
    auto frames_of = [&](const Layout& l) -> std::int64_t {
        const std::int64_t fb = frame_bytes_of(l);
        if (frames_from_file_size) return fb > 0 ? available / fb : 0;
        return frames;
    };
    const Layout* chosen = nullptr;
    for (int pass = 0; pass < 2 && !chosen; ++pass)
        for (const auto& l : layouts) {
            const std::int64_t fb = frame_bytes_of(l);
            const std::int64_t n = frames_of(l);
            if (fb > 0 && n > available / fb) continue;  // does not fit
            const std::int64_t trailing = available - n * fb;
            // Pass 0: only a tight fit (trailing bytes are padding, at most a frame + a block).
            if (pass == 0 && trailing >= fb + static_cast<std::int64_t>(kBlock) && fb > 0) continue;
            chosen = &l;
            break;
        }
    if (!chosen) {
        const Layout& l = layouts.front();
        const std::int64_t fb = frame_bytes_of(l);
        fail_at(file,
                static_cast<std::size_t>(
                    std::min<std::int64_t>(static_cast<std::int64_t>(size), f.data_start)),
                "data section truncated: " + std::to_string(frames_of(l)) + " frames of " +
                    std::to_string(fb) + " bytes (" + std::to_string(l.points) + " points, " +
                    std::to_string(l.analog_values) + " analog values) need " +
                    std::to_string(frames_of(l) * fb) + " bytes, but only " +
                    std::to_string(std::max<std::int64_t>(available, 0)) + " remain");
    }
    if (chosen->points != used)
        f.notes.push_back("POINT:USED " + std::to_string(used) +
                          " does not fit the data; using the header's " +
                          std::to_string(chosen->points) + " points");
    if (chosen->analog_values != param_analog && channels > 0)
        f.notes.push_back("ANALOG:USED x samples per frame = " + std::to_string(param_analog) +
                          " does not fit the data; using the header's " +
                          std::to_string(chosen->analog_values));
    f.point_count = chosen->points;
    f.analog_values_per_frame = static_cast<int>(chosen->analog_values);  // fits: <= file size
    f.frame_bytes = frame_bytes_of(*chosen);
    frames = frames_of(*chosen);
    if (frames_from_file_size && f.frame_bytes > 0) {
        // Counting frames from the file size also counts the block padding: drop trailing
        // frames that are all zero bytes (no writer stores a frame of zero coordinates).
        while (frames > 0) {
            const unsigned char* last = data + f.data_start + (frames - 1) * f.frame_bytes;
            if (std::any_of(last, last + f.frame_bytes, [](unsigned char c) { return c != 0; }))
                break;
            --frames;
        }
    }
    if (frames > kMaxFrames)
        fail_at(file, 8,
                "frame count " + std::to_string(frames) + " is absurd (expected at most " +
                    std::to_string(kMaxFrames) + ")");
    f.frame_count = static_cast<int>(frames);
    f.trailing_bytes = available - frames * f.frame_bytes;
    if (f.first_frame == 0) f.first_frame = 1;  // 1-based, "but some forgot" (ezc3d)

    // --- Labels (POINT:LABELS, LABELS2, ...), units, screen axes.
    std::vector<std::string> labels;
    for (int k = 1; k <= 99 && static_cast<int>(labels.size()) < f.point_count; ++k) {
        const C3dParameter* p = ps.find("POINT", k == 1 ? "LABELS" : "LABELS" + std::to_string(k));
        if (!p) {
            if (k > 1) break;
            continue;
        }
        for (auto& s : p->strings()) labels.push_back(printable(std::move(s)));
    }
    labels.resize(static_cast<std::size_t>(f.point_count));
    f.labels = unique_labels(std::move(labels), f.label_notes);
    if (const auto* p = ps.find("POINT", "UNITS")) f.units = printable(p->string());
    if (const auto* p = ps.find("POINT", "X_SCREEN")) f.x_screen = printable(p->string());
    if (const auto* p = ps.find("POINT", "Y_SCREEN")) f.y_screen = printable(p->string());

    // --- Samples.
    const std::size_t n =
        static_cast<std::size_t>(f.frame_count) * static_cast<std::size_t>(f.point_count);
    f.xyz.resize(3 * n);
    f.fourth.resize(n);
    switch (f.processor) {
        case C3dProcessor::Intel:
            decode_points<C3dProcessor::Intel>(data, f);
            break;
        case C3dProcessor::Dec:
            decode_points<C3dProcessor::Dec>(data, f);
            break;
        case C3dProcessor::Mips:
            decode_points<C3dProcessor::Mips>(data, f);
            break;
    }
    return f;
}

C3dFile read_c3d(const std::string& path) {
    const std::string bytes = read_file(path);
    return parse_c3d(bytes, path);
}

}  // namespace iamatree::motion

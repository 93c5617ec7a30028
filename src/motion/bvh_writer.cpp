#include "motion/bvh_writer.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "core/atomic_file.h"
#include "core/error.h"

namespace iamatree::motion {
namespace {

std::string_view channel_name(BvhChannel c) {
    switch (c) {
        case BvhChannel::Xposition:
            return "Xposition";
        case BvhChannel::Yposition:
            return "Yposition";
        case BvhChannel::Zposition:
            return "Zposition";
        case BvhChannel::Xrotation:
            return "Xrotation";
        case BvhChannel::Yrotation:
            return "Yrotation";
        case BvhChannel::Zrotation:
            return "Zrotation";
    }
    return "?";
}

// Fixed notation, `decimals` digits; values that round to zero print as "0" (never "-0.0000").
void append_fixed(std::string& out, double x, int decimals) {
    char buf[64];
    const double scale = std::pow(10.0, decimals);
    if (std::round(std::abs(x) * scale) == 0.0) {
        out += '0';
        return;
    }
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
    if (ec != std::errc{}) throw_internal_error("BVH writer: value out of range");
    // Trim trailing zeros of the fraction ("12.5000" -> "12.5"): smaller files, same value.
    char* p = end;
    if (decimals > 0) {
        while (p[-1] == '0') --p;
        if (p[-1] == '.') --p;
    }
    out.append(buf, p);
}

// Shortest text that reads back to exactly x (0.005 -> "0.005").
void append_shortest(std::string& out, double x) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    if (ec != std::errc{}) throw_internal_error("BVH writer: value out of range");
    out.append(buf, end);
}

void append_vec(std::string& out, const Vec3& v, int decimals) {
    append_fixed(out, v.x, decimals);
    out += ' ';
    append_fixed(out, v.y, decimals);
    out += ' ';
    append_fixed(out, v.z, decimals);
}

void validate(const BvhDocument& doc) {
    if (doc.joints.empty() || doc.joints[0].parent != -1)
        throw_internal_error("BVH writer: joint 0 must be the only ROOT");
    // Pre-order check: each parent must be on the current root-to-leaf path.
    std::vector<int> path;
    for (int i = 0; i < static_cast<int>(doc.joints.size()); ++i) {
        const int parent = doc.joints[i].parent;
        if (i > 0) {
            while (!path.empty() && path.back() != parent) path.pop_back();
            if (path.empty())
                throw_internal_error("BVH writer: joints are not in depth-first pre-order at '" +
                                     doc.joints[i].name + "'");
        }
        path.push_back(i);
    }
    if (!(doc.frame_time_s > 0.0) || doc.frame_count < 0)
        throw_internal_error("BVH writer: frame time must be > 0 and frame count >= 0");
    const std::size_t expected =
        static_cast<std::size_t>(doc.frame_count) * static_cast<std::size_t>(doc.channel_count());
    if (doc.values.size() != expected)
        throw_internal_error("BVH writer: " + std::to_string(doc.values.size()) +
                             " values, expected " + std::to_string(expected));
    for (double v : doc.values)
        if (!std::isfinite(v)) throw_internal_error("BVH writer: non-finite channel value");
}

}  // namespace

int BvhDocument::channel_count() const {
    int n = 0;
    for (const auto& j : joints) n += static_cast<int>(j.channels.size());
    return n;
}

std::string format_bvh(const BvhDocument& doc, int decimals) {
    validate(doc);
    std::string out;
    out.reserve(static_cast<std::size_t>(doc.frame_count) * doc.channel_count() * 9 + 4096);
    out += "HIERARCHY\n";
    const int n = static_cast<int>(doc.joints.size());
    std::vector<int> depth(n, 0);
    auto indent = [&out](int d) { out.append(static_cast<std::size_t>(d) * 2, ' '); };
    auto close_until = [&](std::vector<int>& open, int keep_parent) {
        while (!open.empty() && open.back() != keep_parent) {
            indent(depth[open.back()]);
            out += "}\n";
            open.pop_back();
        }
    };
    std::vector<int> open;
    for (int i = 0; i < n; ++i) {
        const auto& j = doc.joints[i];
        if (i > 0) close_until(open, j.parent);
        depth[i] = i == 0 ? 0 : depth[j.parent] + 1;
        indent(depth[i]);
        out += i == 0 ? "ROOT " : "JOINT ";
        out += j.name;
        out += '\n';
        indent(depth[i]);
        out += "{\n";
        indent(depth[i] + 1);
        out += "OFFSET ";
        append_vec(out, j.offset, decimals);
        out += '\n';
        indent(depth[i] + 1);
        out += "CHANNELS " + std::to_string(j.channels.size());
        for (auto c : j.channels) {
            out += ' ';
            out += channel_name(c);
        }
        out += '\n';
        if (j.end_site) {
            indent(depth[i] + 1);
            out += "End Site\n";
            indent(depth[i] + 1);
            out += "{\n";
            indent(depth[i] + 2);
            out += "OFFSET ";
            append_vec(out, *j.end_site, decimals);
            out += '\n';
            indent(depth[i] + 1);
            out += "}\n";
        }
        open.push_back(i);
    }
    close_until(open, -2);
    out += "MOTION\nFrames: " + std::to_string(doc.frame_count) + "\nFrame Time: ";
    append_shortest(out, doc.frame_time_s);
    out += '\n';
    const int channels = doc.channel_count();
    for (int f = 0; f < doc.frame_count; ++f) {
        const double* row = doc.values.data() + static_cast<std::size_t>(f) * channels;
        for (int c = 0; c < channels; ++c) {
            if (c > 0) out += ' ';
            append_fixed(out, row[c], decimals);
        }
        out += '\n';
    }
    return out;
}

void write_bvh(const std::filesystem::path& path, const BvhDocument& doc, int decimals) {
    write_file_atomically(path, format_bvh(doc, decimals));
}

}  // namespace iamatree::motion

#include "motion/bvh_reader.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unordered_set>

#include "core/atomic_file.h"
#include "core/error.h"

namespace iamatree::motion {
namespace {

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

// A token for messages: at most 40 characters, non-printable bytes shown as '?'.
std::string printable(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
    }
    if (s.size() > 40) out += "...";
    return out;
}

class Tokenizer {
public:
    Tokenizer(std::string_view text, const std::string& file) : m_text(text), m_file(file) {}

    // Next token ('{' and '}' are tokens on their own); empty at end of input.
    std::string_view next() {
        skip_space();
        m_token_line = m_line;
        if (m_pos >= m_text.size()) return {};
        const std::size_t start = m_pos;
        if (m_text[m_pos] == '{' || m_text[m_pos] == '}') return m_text.substr(m_pos++, 1);
        while (m_pos < m_text.size() && !is_space(m_text[m_pos]) && m_text[m_pos] != '{' &&
               m_text[m_pos] != '}')
            ++m_pos;
        return m_text.substr(start, m_pos - start);
    }
    std::string_view expect(std::string_view what) {
        std::string_view t = next();
        if (t.empty()) fail("unexpected end of file (expected " + std::string(what) + ")");
        return t;
    }
    void expect_keyword(std::string_view keyword) {
        std::string_view t = expect(keyword);
        if (!iequals(t, keyword))
            fail("expected " + std::string(keyword) + ", found '" + printable(t) + "'");
    }
    // The rest of the current line up to a '{' (not consumed), trimmed: joint names may
    // contain spaces, and "JOINT Name { OFFSET ..." may share a line.
    std::string_view rest_of_line() {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t')) ++m_pos;
        m_token_line = m_line;
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() && m_text[m_pos] != '\n' && m_text[m_pos] != '\r' &&
               m_text[m_pos] != '{')
            ++m_pos;
        std::string_view s = m_text.substr(start, m_pos - start);
        while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
        return s;
    }
    double number(std::string_view what) {
        std::string_view t = expect(what);
        return to_double(t, what);
    }
    double to_double(std::string_view t, std::string_view what) const {
        std::string_view s = t;
        if (!s.empty() && s[0] == '+') s.remove_prefix(1);
        double v = 0.0;
        auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
            fail("expected a number (" + std::string(what) + "), found '" + printable(t) + "'");
        if (!std::isfinite(v))
            fail("non-finite value '" + printable(t) + "' (" + std::string(what) + ")");
        return v;
    }
    // Parses the values of one MOTION line into out; returns how many. Stops at end of line.
    std::size_t line_values(std::vector<double>& out, std::string_view what) {
        std::size_t n = 0;
        m_token_line = m_line;
        for (;;) {
            while (m_pos < m_text.size() &&
                   (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r' ||
                    m_text[m_pos] == '\v' || m_text[m_pos] == '\f'))
                ++m_pos;
            if (m_pos >= m_text.size()) break;
            if (m_text[m_pos] == '\n') {
                ++m_pos;
                ++m_line;
                break;
            }
            const char* b = m_text.data() + m_pos;
            const char* e = m_text.data() + m_text.size();
            if (*b == '+') ++b;
            double v = 0.0;
            auto [ptr, ec] = std::from_chars(b, e, v);
            if (ec == std::errc::result_out_of_range && ptr > b) {
                // Underflow (1e-320) reads as 0; overflow stays an error below.
                const std::string tok(b, ptr);
                if (std::abs(std::strtod(tok.c_str(), nullptr)) < 1.0) {
                    v = 0.0;
                    ec = std::errc();
                }
            }
            const std::size_t end = static_cast<std::size_t>(ptr - m_text.data());
            if (ec != std::errc() || (end < m_text.size() && !is_space(m_text[end]))) {
                std::size_t tend = m_pos;
                while (tend < m_text.size() && !is_space(m_text[tend])) ++tend;
                fail("expected a number (" + std::string(what) + "), found '" +
                     printable(m_text.substr(m_pos, tend - m_pos)) + "'");
            }
            if (!std::isfinite(v) || std::abs(v) > 1e9)
                fail("value '" + printable(m_text.substr(m_pos, end - m_pos)) + "' is " +
                     (std::isfinite(v) ? "implausibly large" : "not finite") + " (" +
                     std::string(what) + ")");
            out.push_back(v);
            ++n;
            m_pos = end;
        }
        return n;
    }
    bool at_end() {
        skip_space();
        return m_pos >= m_text.size();
    }
    std::size_t remaining_bytes() const { return m_text.size() - m_pos; }
    int line() const { return m_token_line; }
    int current_line() const { return m_line; }
    [[noreturn]] void fail(const std::string& message) const {
        throw_input_error(m_file, m_token_line, message);
    }
    [[noreturn]] void fail_at(int line, const std::string& message) const {
        throw_input_error(m_file, line, message);
    }

private:
    void skip_space() {
        while (m_pos < m_text.size() && is_space(m_text[m_pos])) {
            if (m_text[m_pos] == '\n') ++m_line;
            ++m_pos;
        }
    }
    std::string_view m_text;
    const std::string& m_file;
    std::size_t m_pos = 0;
    int m_line = 1;
    int m_token_line = 1;
};

bool channel_from_name(std::string_view s, BvhChannel& out) {
    static constexpr std::pair<std::string_view, BvhChannel> kNames[] = {
        {"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition},
        {"Zposition", BvhChannel::Zposition}, {"Xrotation", BvhChannel::Xrotation},
        {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation}};
    for (const auto& [name, ch] : kNames)
        if (iequals(s, name)) {
            out = ch;
            return true;
        }
    return false;
}

// Joint name after ROOT/JOINT: the rest of the line up to '{'.
std::string read_name(Tokenizer& tok, bool& brace_pending) {
    std::string_view name = tok.rest_of_line();
    brace_pending = false;
    if (name.empty()) tok.fail("missing joint name");
    for (char c : name)
        if (static_cast<unsigned char>(c) < 32 || c == '{' || c == '}')
            tok.fail("invalid character in joint name '" + printable(name) + "'");
    return std::string(name);
}

}  // namespace

BvhFile parse_bvh(std::string_view text, std::string name) {
    BvhFile bvh;
    bvh.source = std::move(name);
    Tokenizer tok(text, bvh.source);

    if (tok.at_end()) tok.fail("empty file (expected a BVH file starting with HIERARCHY)");
    {
        std::string_view t = tok.next();
        if (!iequals(t, "HIERARCHY"))
            tok.fail("expected HIERARCHY at the start of a BVH file, found '" + printable(t) + "'");
    }

    std::unordered_set<std::string> names;
    std::vector<int> stack;  // open joints (explicit stack: no recursion on nesting depth)
    int channel_total = 0;
    // Parses the body of a joint after its name: '{' OFFSET x y z [CHANNELS n ...]; pushes it.
    auto open_joint = [&](std::string joint_name, bool end_site, int line, bool brace_pending) {
        if (static_cast<int>(bvh.joints.size()) >= kBvhMaxJoints)
            tok.fail("more than " + std::to_string(kBvhMaxJoints) + " joints");
        if (static_cast<int>(stack.size()) >= kBvhMaxDepth)
            tok.fail("hierarchy nested deeper than " + std::to_string(kBvhMaxDepth) + " levels");
        if (!brace_pending) tok.expect_keyword("{");
        BvhJoint j;
        j.parent = stack.empty() ? -1 : stack.back();
        j.end_site = end_site;
        j.line = line;
        if (end_site) {
            const std::string& parent_name = bvh.joints[j.parent].name;
            joint_name = parent_name + "_end";
            while (names.count(joint_name)) joint_name += "_";
        } else if (!names.insert(joint_name).second) {
            tok.fail_at(line, "duplicate joint name '" + printable(joint_name) + "'");
        }
        if (end_site) names.insert(joint_name);
        j.name = std::move(joint_name);
        tok.expect_keyword("OFFSET");
        j.offset.x = tok.number("OFFSET x");
        j.offset.y = tok.number("OFFSET y");
        j.offset.z = tok.number("OFFSET z");
        if (std::abs(j.offset.x) > 1e9 || std::abs(j.offset.y) > 1e9 || std::abs(j.offset.z) > 1e9)
            tok.fail("implausibly large OFFSET");
        j.first_channel = channel_total;
        bvh.joints.push_back(std::move(j));
        stack.push_back(static_cast<int>(bvh.joints.size()) - 1);
    };

    // ROOT blocks (several ROOTs are read as a forest; their channels follow in file order).
    std::string_view t = tok.expect("ROOT");
    if (!iequals(t, "ROOT"))
        tok.fail("expected ROOT after HIERARCHY, found '" + printable(t) + "'");
    for (;;) {
        if (stack.empty()) {
            // Between roots: another ROOT or MOTION.
            if (iequals(t, "ROOT")) {
                const int line = tok.line();
                bool brace = false;
                std::string n = read_name(tok, brace);
                open_joint(std::move(n), false, line, brace);
            } else if (iequals(t, "MOTION")) {
                break;
            } else {
                tok.fail("expected ROOT or MOTION, found '" + printable(t) + "'");
            }
        } else {
            BvhJoint& cur = bvh.joints[stack.back()];
            if (iequals(t, "CHANNELS")) {
                if (cur.end_site) tok.fail("End Site cannot have CHANNELS");
                if (!cur.channels.empty())
                    tok.fail("second CHANNELS line for joint '" + printable(cur.name) + "'");
                const double n = tok.number("channel count");
                if (n != std::floor(n) || n < 0 || n > 6)
                    tok.fail("channel count must be an integer 0..6, found " + std::to_string(n));
                unsigned seen = 0;
                for (int i = 0; i < static_cast<int>(n); ++i) {
                    std::string_view cn = tok.expect("a channel name");
                    BvhChannel ch{};
                    if (!channel_from_name(cn, ch))
                        tok.fail("unknown channel '" + printable(cn) +
                                 "' (expected Xposition, Yposition, Zposition, Xrotation, "
                                 "Yrotation or Zrotation)");
                    const unsigned bit = 1u << static_cast<unsigned>(ch);
                    if (seen & bit) tok.fail("channel '" + printable(cn) + "' listed twice");
                    seen |= bit;
                    bvh.joints[stack.back()].channels.push_back(ch);
                }
                channel_total += static_cast<int>(n);
            } else if (iequals(t, "JOINT")) {
                if (cur.end_site) tok.fail("End Site cannot have children");
                const int line = tok.line();
                bool brace = false;
                std::string n = read_name(tok, brace);
                open_joint(std::move(n), false, line, brace);
            } else if (iequals(t, "End")) {
                if (cur.end_site) tok.fail("End Site cannot have children");
                const int line = tok.line();
                tok.expect_keyword("Site");
                open_joint("", true, line, false);
            } else if (t == "}") {
                stack.pop_back();
            } else if (iequals(t, "MOTION")) {
                tok.fail("MOTION before the hierarchy is closed (missing '}' for joint '" +
                         printable(cur.name) + "')");
            } else if (iequals(t, "OFFSET")) {
                tok.fail("second OFFSET for joint '" + printable(cur.name) + "'");
            } else {
                tok.fail("unknown keyword '" + printable(t) +
                         "' in HIERARCHY (expected CHANNELS, JOINT, End Site or '}')");
            }
        }
        t = tok.next();
        if (t.empty())
            tok.fail(stack.empty() ? "unexpected end of file (expected MOTION)"
                                   : "unexpected end of file inside the hierarchy (missing '}')");
    }
    bvh.channel_count = channel_total;
    if (channel_total == 0) tok.fail("the hierarchy has no CHANNELS, so there is no motion");

    // MOTION header: "Frames: N" and "Frame Time: T" (a lone ':' token is accepted too).
    {
        std::string_view f = tok.expect("Frames:");
        if (iequals(f, "Frames")) {
            tok.expect_keyword(":");
        } else if (!iequals(f, "Frames:")) {
            tok.fail("expected 'Frames:' after MOTION, found '" + printable(f) + "'");
        }
    }
    std::string_view frames_tok = tok.expect("the frame count");
    std::int64_t declared = 0;
    {
        auto [ptr, ec] =
            std::from_chars(frames_tok.data(), frames_tok.data() + frames_tok.size(), declared);
        if (ec != std::errc() || ptr != frames_tok.data() + frames_tok.size() || declared < 0)
            tok.fail("expected a non-negative integer frame count after 'Frames:', found '" +
                     printable(frames_tok) + "'");
    }
    const int frames_line = tok.line();
    tok.expect_keyword("Frame");
    {
        std::string_view ft = tok.expect("Time:");
        if (iequals(ft, "Time")) {
            tok.expect_keyword(":");
        } else if (!iequals(ft, "Time:")) {
            tok.fail("expected 'Frame Time:', found 'Frame " + printable(ft) + "'");
        }
    }
    bvh.frame_time_s = tok.number("frame time");
    if (!(bvh.frame_time_s > 1e-6) || bvh.frame_time_s > 60.0)
        tok.fail("frame time must be in (1e-6, 60] seconds, found " +
                 std::to_string(bvh.frame_time_s));
    const int frame_time_line = tok.line();
    // Rest of the Frame Time line must be empty.
    {
        std::vector<double> dummy;
        if (tok.line_values(dummy, "nothing after the frame time") != 0)
            tok.fail_at(frame_time_line, "unexpected values after 'Frame Time:'");
    }

    // Frame lines: exactly channel_count values each; blank lines are skipped. Capacity grows
    // with the data read (bounded by the bytes left), never from the declared count.
    const std::size_t per_frame = static_cast<std::size_t>(channel_total);
    {
        const std::size_t by_bytes = tok.remaining_bytes() / (2 * per_frame) + 1;
        const std::size_t hint =
            std::min<std::size_t>(by_bytes, static_cast<std::size_t>(declared));
        bvh.values.reserve(hint * per_frame);
    }
    std::int64_t frames = 0;
    const std::string what = "frame data";
    while (!tok.at_end()) {
        const int line = tok.current_line();
        const std::size_t before = bvh.values.size();
        const std::size_t n = tok.line_values(bvh.values, what);
        if (n == 0) continue;
        if (n != per_frame)
            tok.fail_at(line, "frame line has " + std::to_string(n) + " values, expected " +
                                  std::to_string(per_frame) +
                                  " (the total of the CHANNELS counts)");
        (void)before;
        ++frames;
        if (frames > declared)
            tok.fail_at(line, "more frame lines than 'Frames: " + std::to_string(declared) +
                                  "' (line " + std::to_string(frames_line) + ")");
        if (frames > (std::int64_t{1} << 30)) tok.fail_at(line, "too many frames");
    }
    if (frames != declared)
        tok.fail_at(frames_line, "'Frames: " + std::to_string(declared) + "' but the file has " +
                                     std::to_string(frames) + " frame lines (truncated file?)");
    if (frames == 0) tok.fail_at(frames_line, "no frames ('Frames: 0')");
    bvh.frame_count = static_cast<int>(frames);
    return bvh;
}

BvhFile read_bvh_file(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kBvhMaxFileBytes)
        throw_input_error(path, 0,
                          "file is " + std::to_string(size >> 20) +
                              " MiB; BVH input is limited to " +
                              std::to_string(kBvhMaxFileBytes >> 20) + " MiB");
    const std::string text = read_file(path, kBvhMaxFileBytes);
    return parse_bvh(text, path);
}

}  // namespace iamatree::motion

#include "scene/frame_range.h"

#include <cctype>
#include <cstdint>
#include <unordered_set>

#include "core/error.h"

namespace iamatree::scene {
namespace {

class Parser {
public:
    Parser(const std::string& text, const std::string& what) : m_text(text), m_what(what) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw_input_error(
            "", 0,
            m_what + " '" + m_text + "': " + message +
                " (expected e.g. 12, 1-100, 1-100x2, 1-100:2, 1..40, 1-10y3, 1,5,10-20)");
    }
    bool done() const { return m_pos >= m_text.size(); }
    char peek(std::size_t ahead = 0) const {
        return m_pos + ahead < m_text.size() ? m_text[m_pos + ahead] : '\0';
    }
    void skip_separators() {
        while (!done() && (peek() == ',' || std::isspace(static_cast<unsigned char>(peek()))))
            ++m_pos;
    }
    bool at_item_end() const {
        return done() || peek() == ',' || std::isspace(static_cast<unsigned char>(peek()));
    }
    // An optionally negative integer.
    std::int64_t number() {
        const std::size_t start = m_pos;
        bool negative = false;
        if (peek() == '-' || peek() == '+') negative = (m_text[m_pos++] == '-');
        if (!std::isdigit(static_cast<unsigned char>(peek())))
            fail(start == m_pos
                     ? "expected a frame number at position " + std::to_string(start + 1)
                     : "expected digits after the sign at position " + std::to_string(m_pos + 1));
        std::int64_t v = 0;
        while (std::isdigit(static_cast<unsigned char>(peek()))) {
            v = v * 10 + (m_text[m_pos++] - '0');
            if (v > 1000000000) fail("frame number too large");
        }
        return negative ? -v : v;
    }
    std::size_t pos() const { return m_pos; }
    void advance(std::size_t n) { m_pos += n; }

private:
    const std::string& m_text;
    const std::string& m_what;
    std::size_t m_pos = 0;
};

}  // namespace

std::vector<int> parse_frame_range(const std::string& expression, const std::string& what,
                                   std::size_t max_frames) {
    Parser p(expression, what);
    std::vector<int> frames;
    std::unordered_set<int> seen;
    auto add = [&](std::int64_t f) {
        if (seen.insert(static_cast<int>(f)).second) {
            frames.push_back(static_cast<int>(f));
            if (frames.size() > max_frames)
                p.fail("more than " + std::to_string(max_frames) + " frames");
        }
    };
    p.skip_separators();
    if (p.done()) p.fail("empty frame range");
    while (!p.done()) {
        const std::int64_t a = p.number();
        if (p.at_item_end()) {
            add(a);
            p.skip_separators();
            continue;
        }
        if (p.peek() == '.' && p.peek(1) == '.')
            p.advance(2);
        else if (p.peek() == '-')
            p.advance(1);
        else
            p.fail("unexpected '" + std::string(1, p.peek()) + "' at position " +
                   std::to_string(p.pos() + 1));
        const std::int64_t b = p.number();
        if (b < a)
            p.fail("range " + std::to_string(a) + " to " + std::to_string(b) +
                   " ends before it starts");
        std::int64_t step = 1;
        bool inverse = false;
        if (!p.at_item_end()) {
            const char c = p.peek();
            if (c != 'x' && c != ':' && c != 'y')
                p.fail("unexpected '" + std::string(1, c) + "' at position " +
                       std::to_string(p.pos() + 1) + " (a step is written x N, :N or yN)");
            inverse = (c == 'y');
            p.advance(1);
            step = p.number();
            if (step < 1) p.fail("step must be at least 1");
            if (!p.at_item_end())
                p.fail("unexpected '" + std::string(1, p.peek()) + "' at position " +
                       std::to_string(p.pos() + 1));
        }
        if (static_cast<std::uint64_t>(b - a) / static_cast<std::uint64_t>(inverse ? 1 : step) >
            max_frames)
            p.fail("more than " + std::to_string(max_frames) + " frames");
        for (std::int64_t f = a; f <= b; f += inverse ? 1 : step) {
            const bool on_step = (f - a) % step == 0;
            if (!inverse || !on_step) add(f);
        }
        p.skip_separators();
    }
    if (frames.empty()) p.fail("the range selects no frames");
    return frames;
}

std::string format_frame_range(const std::vector<int>& frames) {
    std::string out;
    std::size_t i = 0;
    while (i < frames.size()) {
        // The longest arithmetic run starting at i (step >= 1).
        std::size_t j = i + 1;
        std::int64_t step = 0;
        if (j < frames.size() && frames[j] > frames[i]) {
            step = static_cast<std::int64_t>(frames[j]) - frames[i];
            while (j + 1 < frames.size() &&
                   static_cast<std::int64_t>(frames[j + 1]) - frames[j] == step)
                ++j;
        } else {
            j = i;
        }
        if (!out.empty()) out += ',';
        const std::size_t run = j - i + 1;
        if (run >= 3 || (run == 2 && step == 1)) {
            out += std::to_string(frames[i]) + "-" + std::to_string(frames[j]);
            if (step > 1) out += "x" + std::to_string(step);
            i = j + 1;
        } else {
            out += std::to_string(frames[i]);
            i += 1;
        }
    }
    return out;
}

}  // namespace iamatree::scene

#include "color/munsell_spec.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "core/error.h"

namespace iamatree::color {

const char* const kHueFamilies[10] = {"R", "YR", "Y", "GY", "G", "BG", "B", "PB", "P", "RP"};
const char* const kMunsellFormsHelp =
    "expected H V/C (e.g. 5GY 6/8, 7.5R 4.5/10.2), N V (e.g. N 5), or hue100 form (e.g. 37.5 6/8)";

namespace {

// Largest chroma accepted: far beyond any real surface colour (the renotation data stop at 50),
// but it keeps the extrapolation finite.
constexpr double kMaxChroma = 1000.0;

[[noreturn]] void bad_spec(std::string_view spec, const std::string& why = "") {
    std::string msg = "bad Munsell spec '" + std::string(spec) + "': " + kMunsellFormsHelp;
    if (!why.empty()) msg += " (" + why + ")";
    throw_input_error("", 0, msg);
}

std::string fmt(double x) {
    // Fewest decimals that parse back to the same double (no exponent form).
    char buf[64];
    for (int p = 0; p <= 17; ++p) {
        auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, p);
        double back = 0;
        std::from_chars(buf, r.ptr, back);
        if (back == x) return std::string(buf, r.ptr);
    }
    auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

// A small cursor over the spec text.
struct Cursor {
    std::string_view s;
    std::size_t i = 0;
    void skip_spaces() {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    }
    bool at_end() const { return i >= s.size(); }
    bool eat(char c) {
        if (i < s.size() && s[i] == c) {
            ++i;
            return true;
        }
        return false;
    }
    // Unsigned decimal: digits with an optional fraction ("7", "7.5", ".5", "7."), no
    // sign/exponent.
    std::optional<double> number() {
        const std::size_t start = i;
        std::size_t digits = 0;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
        if (i < s.size() && s[i] == '.') {
            ++i;
            while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
        }
        if (digits == 0) {
            i = start;
            return std::nullopt;
        }
        double v = 0;
        const auto r = std::from_chars(s.data() + start, s.data() + i, v);
        if (r.ec != std::errc()) {
            i = start;
            return std::nullopt;
        }
        return v;
    }
    // Hue family letters (case-insensitive), longest match: "YR" before "Y".
    std::string letters() {
        std::string w;
        while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i])))
            w += static_cast<char>(std::toupper(static_cast<unsigned char>(s[i++])));
        return w;
    }
};

void check_value(std::string_view spec, double v) {
    if (!(v >= 0.0 && v <= 10.0)) bad_spec(spec, "value " + fmt(v) + " is outside [0, 10]");
}
void check_chroma(std::string_view spec, double c) {
    if (!(c >= 0.0 && c <= kMaxChroma))
        bad_spec(spec, "chroma " + fmt(c) + " is outside [0, " + fmt(kMaxChroma) + "]");
}

}  // namespace

MunsellColor parse_munsell(std::string_view spec) {
    Cursor cur{spec};
    cur.skip_spaces();
    if (cur.at_end()) bad_spec(spec, "empty");

    // Neutral: N V, N V/, N V/0.
    if (cur.i < spec.size() && (spec[cur.i] == 'N' || spec[cur.i] == 'n')) {
        ++cur.i;
        cur.skip_spaces();
        const auto v = cur.number();
        if (!v) bad_spec(spec, "missing value after N");
        cur.skip_spaces();
        if (cur.eat('/')) {
            cur.skip_spaces();
            const auto c = cur.number();
            if (c && *c != 0.0) bad_spec(spec, "a neutral has chroma 0");
            cur.skip_spaces();
        }
        if (!cur.at_end()) bad_spec(spec, "unexpected text after the value");
        check_value(spec, *v);
        return {0.0, *v, 0.0};
    }

    const auto hue_number = cur.number();
    if (!hue_number) bad_spec(spec, "no hue");
    cur.skip_spaces();
    const std::string family = cur.letters();
    double hue100 = 0.0;
    if (family.empty()) {
        // hue100 form: "37.5 6/8"
        if (*hue_number > 100.0)
            bad_spec(spec, "hue100 " + fmt(*hue_number) + " is outside [0, 100]");
        hue100 = *hue_number;
    } else {
        int index = -1;
        for (int k = 0; k < 10; ++k)
            if (family == kHueFamilies[k]) index = k;
        if (index < 0)
            bad_spec(spec, "unknown hue family '" + family + "' (R YR Y GY G BG B PB P RP)");
        if (*hue_number > 10.0)
            bad_spec(spec, "hue number " + fmt(*hue_number) + " is outside [0, 10]");
        hue100 = 10.0 * index + *hue_number;
    }
    // Kept as written, like munsell.js: 10RP = 100 and 0R = 0 name the same hue.

    cur.skip_spaces();
    const auto value = cur.number();
    if (!value) bad_spec(spec, "missing value");
    cur.skip_spaces();
    if (!cur.eat('/')) bad_spec(spec, "missing '/' between value and chroma");
    cur.skip_spaces();
    const auto chroma = cur.number();
    if (!chroma) bad_spec(spec, "missing chroma");
    cur.skip_spaces();
    if (!cur.at_end()) bad_spec(spec, "unexpected text after the chroma");
    check_value(spec, *value);
    check_chroma(spec, *chroma);
    // Chroma 0 keeps its hue (as munsell.js does); the colour is the neutral either way.
    return {hue100, *value, *chroma};
}

std::string format_munsell(const MunsellColor& c) {
    // "N V" for the neutral with no hue; a hue with chroma 0 ("5R 5/0") is kept so numbers
    // round-trip exactly.
    if (c.chroma == 0.0 && c.hue100 == 0.0) return "N " + fmt(c.value);
    return format_munsell_hue(c.hue100) + " " + fmt(c.value) + "/" + fmt(c.chroma);
}

std::string format_munsell_hue(double hue100) {
    double h = std::fmod(hue100, 100.0);
    if (h < 0) h += 100.0;
    int k = static_cast<int>(std::floor(h / 10.0));
    if (k > 9) k = 9;
    double number = h - 10.0 * k;  // exact (Sterbenz) for k >= 1
    if (number == 0.0) {           // 0GY is written 10Y, 0R is 10RP
        k = (k + 9) % 10;
        number = 10.0;
    }
    // Fewest decimals of the hue number that give back the same hue100.
    std::string hs;
    char buf[64];
    for (int p = 0; p <= 17 && hs.empty(); ++p) {
        auto r = std::to_chars(buf, buf + sizeof buf, number, std::chars_format::fixed, p);
        double back = 0;
        std::from_chars(buf, r.ptr, back);
        double h_back = 10.0 * k + back;
        if (h_back >= 100.0) h_back -= 100.0;
        if (h_back == h) hs.assign(buf, r.ptr);
    }
    if (hs.empty()) hs = fmt(number);
    return hs + kHueFamilies[k];
}

double parse_munsell_hue(std::string_view hue) {
    Cursor cur{hue};
    cur.skip_spaces();
    const auto number = cur.number();
    cur.skip_spaces();
    const std::string family = cur.letters();
    cur.skip_spaces();
    auto bad = [&](const std::string& why) {
        throw_input_error("", 0,
                          "bad Munsell hue '" + std::string(hue) +
                              "': expected a hue such as 5R, 7.5GY, 10RP or a hue100 number "
                              "such as 37.5 (" +
                              why + ")");
    };
    if (!number || !cur.at_end()) bad("not a hue");
    double h = *number;
    if (family.empty()) {
        if (h > 100.0) bad("hue100 outside [0, 100]");
    } else {
        int index = -1;
        for (int k = 0; k < 10; ++k)
            if (family == kHueFamilies[k]) index = k;
        if (index < 0) bad("unknown hue family '" + family + "'");
        if (h > 10.0) bad("hue number outside [0, 10]");
        h += 10.0 * index;
    }
    return h;  // in [0, 100]; 100 (10RP) and 0 (0R) are the same hue
}

}  // namespace iamatree::color

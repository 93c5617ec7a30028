#include "app/compare_conditions.h"

#include <algorithm>
#include <cstdlib>

#include "app/split_list.h"
#include "app/subprocess.h"
#include "core/error.h"

namespace iamatree::app {
namespace {

[[noreturn]] void bad_condition(const std::string& token, const std::string& why) {
    throw_input_error("", 0, "--conditions '" + token + "': " + why);
}

unsigned long long parse_unsigned(const std::string& token, const std::string& value,
                                  unsigned long long max) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || value[0] == '-' || v > max)
        bad_condition(token, "'" + value + "' is not a number from 0 to " + std::to_string(max));
    return v;
}

// NAME[@key=value...]: a renderer with test-device variants (another seed or sample count).
Condition parse_one(const std::string& token, bool renderer_option) {
    const std::vector<std::string> parts = split_list(token, '@');
    Condition c;
    c.label = token;
    c.renderer = parts[0];
    if (c.renderer == "character") {  // the paper drew its stick figure in real-time GL
        c.renderer = "raster";
        c.subjects = "performers";
        c.compared = false;
    } else if (c.renderer != "path" && c.renderer != "raster") {
        bad_condition(token,
                      "unknown condition (expected character, raster or path, optionally with a "
                      "variant such as path@seed=2 or path@spp=4)");
    }
    if (c.renderer == "raster" && !renderer_option)
        bad_condition(token,
                      "this build's `iamatree render` has no --renderer option, so only the "
                      "path tracer can be rendered (expected path)");
    for (std::size_t i = 1; i < parts.size(); ++i) {
        const std::size_t eq = parts[i].find('=');
        const std::string key = parts[i].substr(0, eq);
        const std::string value = eq == std::string::npos ? "" : parts[i].substr(eq + 1);
        if (key == "seed")
            c.seed = parse_unsigned(token, value, ~0ULL);
        else if (key == "spp") {
            c.spp = static_cast<int>(parse_unsigned(token, value, 1 << 20));
            if (*c.spp == 0) bad_condition(token, "spp=0: expected at least 1 sample per pixel");
        } else
            bad_condition(token, "unknown variant '" + parts[i] + "' (expected seed=N or spp=N)");
    }
    return c;
}

}  // namespace

std::vector<Condition> parse_conditions(const std::string& list, bool renderer_option) {
    std::vector<Condition> out;
    for (const std::string& token : split_list(list, ',')) {
        if (token.empty()) continue;
        for (const Condition& c : out)
            if (c.label == token) bad_condition(token, "listed twice");
        out.push_back(parse_one(token, renderer_option));
    }
    // With the stick figure listed, each tile shows one subject: the trees draw without it.
    const bool character =
        std::any_of(out.begin(), out.end(), [](const Condition& c) { return !c.compared; });
    if (character)
        for (Condition& c : out)
            if (c.compared) c.subjects = "trees";
    if (std::none_of(out.begin(), out.end(), [](const Condition& c) { return c.compared; }))
        throw_input_error(
            "", 0,
            "--conditions '" + list +
                "': the character condition is shown beside the trees, not "
                "measured (expected a tree condition too, e.g. character,raster,path)");
    if (out.size() < 2)
        throw_input_error("", 0,
                          "--conditions '" + list +
                              "': expected at least two conditions to compare (e.g. raster,path)");
    return out;
}

std::size_t reference_condition(const std::vector<Condition>& conditions) {
    for (std::size_t i = 0; i < conditions.size(); ++i)
        if (conditions[i].label == "path") return i;
    for (std::size_t i = 0; i < conditions.size(); ++i)
        if (conditions[i].compared) return i;
    return 0;
}

bool render_has_renderer_option() {
    const ChildResult r = run_self({"render", "--help"}, true);
    return r.exit_code == 0 && r.out.find("--renderer") != std::string::npos;
}

}  // namespace iamatree::app

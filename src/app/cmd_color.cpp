// `iamatree color SPEC...`: Munsell colours as JSON (one object per spec, in order): the canonical
// spec, its numbers, XYZ (D65), linear Rec.709 before gamut mapping, the gamut-mapped albedo,
// 8-bit sRGB of the albedo and whether the colour was in gamut. See docs/COLOR.md.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "color/cie.h"
#include "color/gamut.h"
#include "color/munsell_convert.h"
#include "color/munsell_spec.h"
#include "core/error.h"

namespace iamatree::app {
namespace {

nlohmann::ordered_json vec_json(const Vec3& v) {
    return nlohmann::ordered_json::array({v.x, v.y, v.z});
}

nlohmann::ordered_json color_json(const color::MunsellColor& m) {
    using namespace iamatree::color;
    const Vec3 lch = munsell_to_lchab(m.hue100, m.value, m.chroma);
    const Vec3 xyz = munsell_to_xyz_d65(m.hue100, m.value, m.chroma);
    const Vec3 lin = xyz_to_linear_srgb(xyz);
    const GamutMapped g = map_to_gamut(m.hue100, m.value, m.chroma);
    const auto s8 = linear_to_srgb8(g.linear);
    nlohmann::ordered_json j;
    j["munsell"] = format_munsell(m);
    j["hue100"] = m.hue100;
    j["value"] = m.value;
    j["chroma"] = m.chroma;
    j["lchab_c"] = vec_json(lch);
    j["xyz_d65"] = vec_json(xyz);
    j["linear_srgb"] = vec_json(lin);
    j["albedo"] = vec_json(g.linear);
    j["albedo_chroma"] = g.chroma;
    j["srgb8"] = nlohmann::ordered_json::array({s8[0], s8[1], s8[2]});
    j["in_gamut"] = g.in_gamut;
    return j;
}

// Specs may come quoted ("5GY 6/8") or split by the shell (5GY 6/8): a word that is not a spec on
// its own is joined with the next one.
std::vector<color::MunsellColor> parse_specs(const std::vector<std::string>& args) {
    std::vector<color::MunsellColor> out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        try {
            out.push_back(color::parse_munsell(args[i]));
        } catch (const Error&) {
            if (i + 1 < args.size()) {
                try {
                    out.push_back(color::parse_munsell(args[i] + " " + args[i + 1]));
                    ++i;
                    continue;
                } catch (const Error&) {
                }
            }
            throw;
        }
    }
    return out;
}

}  // namespace

void add_color_command(CLI::App& app, int& exit_code) {
    auto specs = std::make_shared<std::vector<std::string>>();
    auto* sub = app.add_subcommand(
        "color", "Munsell colours -> JSON (XYZ D65, linear Rec.709, gamut-mapped albedo, sRGB8)");
    sub->add_option(
           "spec", *specs,
           "Munsell specs: H V/C (5GY 6/8, 7.5R 4.5/10.2), N V (N 5), or hue100 V/C (37.5 6/8)")
        ->required();
    sub->footer(
        "Hue100: R = (0, 10], YR = (10, 20], ... RP = (90, 100]; 10RP = 0R. Illuminant C "
        "renotation\n"
        "data (munsell.js 1.1.6) -> Bradford -> D65 -> linear Rec.709. Out-of-gamut colours lose\n"
        "chroma at constant hue and value (albedo); linear_srgb is before that mapping.");
    sub->callback([&exit_code, specs] {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const color::MunsellColor& m : parse_specs(*specs)) out.push_back(color_json(m));
        std::cout << out.dump(2) << "\n";
        exit_code = 0;
    });
}

}  // namespace iamatree::app

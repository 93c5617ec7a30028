// Docs and code list the same values: for each closed vocabulary a user types (scene keys, CLI
// flags), some line of the doc that documents it -- the line carrying its key or flag -- names
// every canonical value of the enum's table (core/enum_names.h). A value added to a table and not
// to the docs fails here, naming the doc and the line to fix.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "descriptors/analysis.h"
#include "descriptors/descriptor_labels.h"
#include "descriptors/descriptor_table.h"
#include "descriptors/plot.h"
#include "descriptors/windows.h"
#include "image/filter.h"
#include "image/view_transform.h"
#include "mapping/control_fields.h"
#include "mapping/mapping.h"
#include "motion/synth/action_time.h"
#include "motion/units.h"
#include "pipeline/tree_look.h"
#include "scene/motion_options.h"
#include "scene/scene.h"

namespace iamatree {
namespace {

std::vector<std::string> doc_lines(const std::string& doc) {
    const std::string path = std::string(IAT_DOCS_DIR) + "/" + doc;
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot read " << path;
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// `name` as a whole word: not inside a longer identifier or flag ("m" is not found in "mm").
bool has_word(const std::string& line, const std::string& name) {
    auto word_char = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    };
    for (std::size_t at = line.find(name); at != std::string::npos; at = line.find(name, at + 1)) {
        const std::size_t end = at + name.size();
        if ((at == 0 || !word_char(line[at - 1])) && (end == line.size() || !word_char(line[end])))
            return true;
    }
    return false;
}

// Some line of `doc` containing `anchor` names every canonical value of E.
template <class E>
void expect_documented(const std::string& doc, const std::string& anchor) {
    const std::vector<std::string> names = enum_choices<E>();
    std::string best;
    std::size_t best_missing = names.size() + 1;
    for (const std::string& line : doc_lines(doc)) {
        if (line.find(anchor) == std::string::npos) continue;
        std::size_t missing = 0;
        for (const std::string& n : names) missing += has_word(line, n) ? 0 : 1;
        if (missing < best_missing) best_missing = missing, best = line;
    }
    ASSERT_LE(best_missing, names.size()) << "docs/" << doc << " has no line with " << anchor;
    for (const std::string& n : names)
        EXPECT_TRUE(has_word(best, n))
            << "docs/" << doc << ": the line for " << anchor << " lacks '" << n
            << "' (values: " << enum_choices_text<E>() << ")\n  line: " << best;
}

TEST(VocabularyDocs, SceneKeys) {
    expect_documented<scene::SkyType>("SCENES.md", "| `type` |");
    expect_documented<scene::ShutterCurve>("SCENES.md", "| `shutter_curve` |");
    expect_documented<image::FilterKind>("SCENES.md", "| `filter` |");
    expect_documented<image::ViewKind>("SCENES.md", "| `view` |");
    expect_documented<scene::RendererKind>("SCENES.md", "| `renderer` |");
    expect_documented<scene::GlBackend>("SCENES.md", "| `gl_backend` |");
    expect_documented<scene::GlDevice>("SCENES.md", "| `gl_device` |");
    expect_documented<scene::FrameOver>("SCENES.md", "| `frame_over` |");
    expect_documented<scene::FilmMode>("SCENES.md", "| `film` |");
    expect_documented<scene::Subjects>("SCENES.md", "| `subjects` |");
}

TEST(VocabularyDocs, RenderFlags) {
    expect_documented<scene::RendererKind>("CLI.md", "--renderer");
    expect_documented<scene::GlBackend>("CLI.md", "--gl-backend");
    expect_documented<scene::GlDevice>("CLI.md", "--gl-device");
    expect_documented<image::ViewKind>("CLI.md", "--view");
    expect_documented<scene::FilmMode>("CLI.md", "--film");
}

TEST(VocabularyDocs, AnalysisFlags) {
    expect_documented<descriptors::JointWeights>("DESCRIPTORS.md", "--weights");
    expect_documented<descriptors::WindowAlign>("DESCRIPTORS.md", "--window");
    expect_documented<descriptors::GapPolicy>("DESCRIPTORS.md", "--gaps");
    expect_documented<motion::LengthUnit>("DESCRIPTORS.md", "--units");
    expect_documented<motion::UpAxis>("DESCRIPTORS.md", "--up-axis");
    expect_documented<motion::LengthUnit>("MOTION.md", "--units");
    expect_documented<descriptors::PlotView>("DESCRIPTORS.md", "--plot-view");
}

TEST(VocabularyDocs, MappingAndFigureKeys) {
    expect_documented<mapping::Scaling>("MAPPING.md", "scaling = ");
    expect_documented<motion::synth::Phase>("FIGURES.md", "| `at` |");
    expect_documented<motion::synth::ActionPoint>("FIGURES.md", "| `at` |");
    expect_documented<pipeline::LookQuantity>("FIGURES.md", "| `quantity` |");
}

// The units the figures print (descriptor_labels.cpp) are the units of DESCRIPTORS.md's table.
TEST(VocabularyDocs, DescriptorUnits) {
    const std::vector<std::string> lines = doc_lines("DESCRIPTORS.md");
    for (const descriptors::DescriptorLabel& l : descriptors::descriptor_labels()) {
        bool found = false;
        for (const std::string& line : lines)
            found = found || (line.rfind("| `", 0) == 0 && has_word(line, std::string(l.column)) &&
                              line.size() > l.unit.size() + 4 &&
                              line.compare(line.size() - l.unit.size() - 4, l.unit.size() + 4,
                                           "| " + std::string(l.unit) + " |") == 0);
        EXPECT_TRUE(found) << "docs/DESCRIPTORS.md: no row for `" << l.column << "` ending in | "
                           << l.unit << " |";
    }
}

// Every row of the load/analysis table (scene/motion_option_table.h) has its scene-key row in
// SCENES.md "Loading and analysis", naming its flag and (for a closed vocabulary) every value, and
// its flag in DESCRIPTORS.md's synopsis.
TEST(VocabularyDocs, MotionOptions) {
    for (const scene::MotionOptionRow& row : scene::kMotionOptionRows) {
        const std::string key =
            "| `" + std::string(row.key) + "` | `" + std::string(row.flag) + "` |";
        bool found = false;
        for (const std::string& line : doc_lines("SCENES.md"))
            found = found || line.rfind(key, 0) == 0;
        EXPECT_TRUE(found) << "docs/SCENES.md has no row starting \"" << key << "\"";
        bool flag = false;
        for (const std::string& line : doc_lines("DESCRIPTORS.md"))
            flag = flag || has_word(line, std::string(row.flag));
        EXPECT_TRUE(flag) << "docs/DESCRIPTORS.md never names " << row.flag;
    }
    expect_documented<motion::LengthUnit>("SCENES.md", "| `units` | `--units` |");
    expect_documented<motion::UpAxis>("SCENES.md", "| `up_axis` | `--up-axis` |");
    expect_documented<descriptors::GapPolicy>("SCENES.md", "| `gaps` | `--gaps` |");
    expect_documented<descriptors::JointWeights>("SCENES.md", "| `weights` | `--weights` |");
    expect_documented<descriptors::WindowAlign>("SCENES.md", "| `window` | `--window` |");
    expect_documented<descriptors::ComModel>("SCENES.md", "| `com` | `--com` |");
    expect_documented<descriptors::CalibrationMode>("SCENES.md", "| `mode` |");
}

// Mapping files name a parameter per row: each has its row in MAPPING.md's parameter table.
TEST(VocabularyDocs, MappedParameters) {
    for (const std::string& name : enum_choices<mapping::Parameter>()) {
        bool found = false;
        for (const std::string& line : doc_lines("MAPPING.md"))
            found = found || line.rfind("| `" + name + "` |", 0) == 0;
        EXPECT_TRUE(found) << "docs/MAPPING.md has no parameter row \"| `" << name << "` |\"";
    }
}

}  // namespace
}  // namespace iamatree

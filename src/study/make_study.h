#pragma once
// `iamatree study make STUDY.toml -o DIR`: renders every stimulus clip (or keeps one whose
// recorded content hash matches), then writes the design (manifest.json, orders.json,
// study.json) and the rating page into DIR. docs/STUDY.md.
#include <filesystem>
#include <string>

namespace iamatree::study {

struct MakeOptions {
    std::filesystem::path study_file;
    std::filesystem::path out_dir;
    bool no_render = false;  // the design and page without clips, for planning (and tests)
    int threads = 0;         // passed to `render --threads` (0 = its default)
    std::string version;     // this build, part of every stimulus hash
};

struct MakeSummary {
    int stimuli = 0, rendered = 0, reused = 0;
    std::string order_design;
};

MakeSummary make_study(const MakeOptions& options);

// Writes the rating page (embedded at build time from src/study/page/) into dir.
void write_page(const std::filesystem::path& dir);

}  // namespace iamatree::study

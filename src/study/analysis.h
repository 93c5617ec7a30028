#pragma once
// `iamatree study analyze`: the paper's tables and figures from DIR/answers.jsonl.
// Table 2: adjective counts per emotion and condition; Table 3: mean valence/arousal with 95 %
// Student-t intervals per emotion x condition (and over all conditions); a Wilcoxon
// signed-rank comparison of every pair of conditions per emotion and item; Figures 14-15 style
// charts. docs/STUDY.md.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/answers.h"
#include "study/design.h"
#include "study/stats.h"

namespace iamatree::study {

struct ConfusionRow {
    std::string condition, emotion;  // condition "all" = every condition pooled
    std::vector<int> counts;         // per design.adjectives
    int total = 0;
    std::vector<int> group_counts;  // per design.adjective_groups
    int grouped_total = 0;          // answers whose adjective is in a group
};

struct RatingCell {
    std::string item, condition, emotion;  // condition "all" pooled
    std::string chunk;                     // "" = every chunk pooled
    MeanCI stats;
};

struct PairedComparison {
    std::string item, emotion, condition_a, condition_b;  // differences a - b per participant
    WilcoxonResult test;
};

struct StudyAnalysis {
    int answers = 0, participants = 0, duplicates = 0;
    std::vector<std::string> problems;
    std::vector<ConfusionRow> confusion;
    std::vector<RatingCell> ratings;
    std::vector<PairedComparison> paired;
};

// Pure computation from the design and the parsed answer lines (answers referring to
// stimuli or participants not in the design are reported as problems and left out).
StudyAnalysis analyze_answers(const Design& d, const AnswerFile& answers);

nlohmann::json analysis_json(const Design& d, const StudyAnalysis& a);

// Writes confusion.csv, ratings.csv, paired.csv, report.json, report.md and (unless
// `plots` is false) valence_arousal_<emotion>.{png,pdf} into out_dir, each atomically.
void write_report(const Design& d, const StudyAnalysis& a, const std::filesystem::path& out_dir,
                  bool plots);

}  // namespace iamatree::study

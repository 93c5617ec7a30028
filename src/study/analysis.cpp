#include "study/analysis.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "study/answers.h"
#include "study/plot_charts.h"

namespace iamatree::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string num(double v, const char* fmt = "%.10g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// CSV field: quoted when it holds a comma, quote or newline.
std::string csv(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::vector<std::string> with_all(const std::vector<std::string>& names) {
    std::vector<std::string> v = names;
    if (names.size() > 1) v.push_back("all");
    return v;
}

}  // namespace

StudyAnalysis analyze_answers(const Design& d, const AnswerFile& file) {
    StudyAnalysis out;
    out.problems = file.problems;
    out.duplicates = file.duplicates;
    std::vector<Answer> answers;
    std::set<std::string> people;
    for (const json& j : file.answers) {
        Answer a;
        if (auto problem = validate_answer(d, j, a)) {
            out.problems.push_back("answer " + j.dump() + " left out: " + *problem);
            continue;
        }
        answers.push_back(a);
        people.insert(a.participant);
    }
    out.answers = static_cast<int>(answers.size());
    out.participants = static_cast<int>(people.size());

    auto in_condition = [](const Stimulus& s, const std::string& condition) {
        return condition == "all" || s.condition == condition;
    };
    const auto conditions = with_all(d.conditions);
    for (const std::string& condition : conditions)
        for (const std::string& emotion : d.emotions) {
            ConfusionRow row{condition, emotion, std::vector<int>(d.adjectives.size(), 0), 0};
            for (const Answer& a : answers) {
                const Stimulus& s = *d.find_stimulus(a.stimulus);
                if (s.emotion != emotion || !in_condition(s, condition)) continue;
                for (std::size_t k = 0; k < d.adjectives.size(); ++k)
                    if (d.adjectives[k] == a.adjective) ++row.counts[k];
                ++row.total;
            }
            row.group_counts.assign(d.adjective_groups.size(), 0);
            for (std::size_t g = 0; g < d.adjective_groups.size(); ++g)
                for (const std::string& adj : d.adjective_groups[g].adjectives)
                    for (std::size_t k = 0; k < d.adjectives.size(); ++k)
                        if (d.adjectives[k] == adj) {
                            row.group_counts[g] += row.counts[k];
                            row.grouped_total += row.counts[k];
                        }
            out.confusion.push_back(row);
        }

    std::vector<std::string> chunks = {""};
    chunks.insert(chunks.end(), d.chunks.begin(), d.chunks.end());
    for (const LikertItem& item : d.likert)
        for (const std::string& condition : conditions)
            for (const std::string& emotion : d.emotions)
                for (const std::string& chunk : chunks) {
                    std::vector<double> values;
                    for (const Answer& a : answers) {
                        const Stimulus& s = *d.find_stimulus(a.stimulus);
                        if (s.emotion == emotion && in_condition(s, condition) &&
                            (chunk.empty() || s.chunk == chunk))
                            values.push_back(a.likert.at(item.id));
                    }
                    out.ratings.push_back({item.id, condition, emotion, chunk, mean_ci95(values)});
                }

    // Paired by participant: each one's mean over the emotion's chunks in each condition.
    for (const LikertItem& item : d.likert)
        for (const std::string& emotion : d.emotions)
            for (std::size_t i = 0; i < d.conditions.size(); ++i)
                for (std::size_t j = i + 1; j < d.conditions.size(); ++j) {
                    std::vector<double> diffs;
                    for (const std::string& p : d.participants) {
                        double sum[2] = {0, 0};
                        int n[2] = {0, 0};
                        for (const Answer& a : answers) {
                            const Stimulus& s = *d.find_stimulus(a.stimulus);
                            if (a.participant != p || s.emotion != emotion) continue;
                            for (int k = 0; k < 2; ++k)
                                if (s.condition == d.conditions[k == 0 ? i : j]) {
                                    sum[k] += a.likert.at(item.id);
                                    ++n[k];
                                }
                        }
                        if (n[0] > 0 && n[1] > 0) diffs.push_back(sum[0] / n[0] - sum[1] / n[1]);
                    }
                    out.paired.push_back({item.id, emotion, d.conditions[i], d.conditions[j],
                                          wilcoxon_signed_rank(diffs)});
                }
    return out;
}

json analysis_json(const Design& d, const StudyAnalysis& a) {
    json confusion = json::array();
    for (const ConfusionRow& r : a.confusion) {
        json counts = json::object();
        for (std::size_t k = 0; k < d.adjectives.size(); ++k) counts[d.adjectives[k]] = r.counts[k];
        json groups = json::object();
        for (std::size_t g = 0; g < d.adjective_groups.size(); ++g)
            groups[d.adjective_groups[g].name] = r.group_counts[g];
        confusion.push_back({{"condition", r.condition},
                             {"emotion", r.emotion},
                             {"total", r.total},
                             {"counts", counts},
                             {"grouped_total", r.grouped_total},
                             {"group_counts", groups}});
    }
    json ratings = json::array();
    for (const RatingCell& c : a.ratings)
        ratings.push_back({{"item", c.item},
                           {"condition", c.condition},
                           {"emotion", c.emotion},
                           {"chunk", c.chunk.empty() ? json(nullptr) : json(c.chunk)},
                           {"n", c.stats.n},
                           {"mean", c.stats.mean},
                           {"sd", c.stats.sd},
                           {"ci95_low", c.stats.ci_low},
                           {"ci95_high", c.stats.ci_high}});
    json paired = json::array();
    for (const PairedComparison& p : a.paired)
        paired.push_back({{"item", p.item},
                          {"emotion", p.emotion},
                          {"condition_a", p.condition_a},
                          {"condition_b", p.condition_b},
                          {"n_pairs", p.test.n_pairs},
                          {"n_zero", p.test.n_zero},
                          {"n", p.test.n},
                          {"ties", p.test.ties},
                          {"w_plus", p.test.w_plus},
                          {"w_minus", p.test.w_minus},
                          {"method", p.test.method},
                          {"z", p.test.z},
                          {"p", p.test.p}});
    return {{"format", "iamatree-study-report"},
            {"version", 1},
            {"title", d.title},
            {"answers", a.answers},
            {"participants_answering", a.participants},
            {"duplicates_ignored", a.duplicates},
            {"problems", a.problems},
            {"adjectives", d.adjectives},
            {"confusion", confusion},
            {"ratings", ratings},
            {"paired", paired}};
}

namespace {

std::string confusion_csv(const Design& d, const StudyAnalysis& a) {
    std::string s = "condition,emotion,adjective,count,percent\n";
    for (const ConfusionRow& r : a.confusion)
        for (std::size_t k = 0; k < d.adjectives.size(); ++k)
            s += csv(r.condition) + "," + csv(r.emotion) + "," + csv(d.adjectives[k]) + "," +
                 std::to_string(r.counts[k]) + "," +
                 (r.total ? num(100.0 * r.counts[k] / r.total) : std::string()) + "\n";
    return s;
}

std::string grouped_csv(const Design& d, const StudyAnalysis& a) {
    std::string s = "condition,emotion,group,count,percent\n";
    for (const ConfusionRow& r : a.confusion)
        for (std::size_t g = 0; g < d.adjective_groups.size(); ++g)
            s += csv(r.condition) + "," + csv(r.emotion) + "," + csv(d.adjective_groups[g].name) +
                 "," + std::to_string(r.group_counts[g]) + "," +
                 (r.grouped_total ? num(100.0 * r.group_counts[g] / r.grouped_total)
                                  : std::string()) +
                 "\n";
    return s;
}

std::string ratings_csv(const StudyAnalysis& a) {
    std::string s = "item,condition,emotion,chunk,n,mean,sd,ci95_low,ci95_high\n";
    for (const RatingCell& c : a.ratings)
        s += csv(c.item) + "," + csv(c.condition) + "," + csv(c.emotion) + "," +
             csv(c.chunk.empty() ? "all" : c.chunk) + "," + std::to_string(c.stats.n) + "," +
             num(c.stats.mean) + "," + num(c.stats.sd) + "," + num(c.stats.ci_low) + "," +
             num(c.stats.ci_high) + "\n";
    return s;
}

std::string paired_csv(const StudyAnalysis& a) {
    std::string s =
        "item,emotion,condition_a,condition_b,n_pairs,n_zero,n,ties,w_plus,w_minus,"
        "method,z,p\n";
    for (const PairedComparison& p : a.paired)
        s += csv(p.item) + "," + csv(p.emotion) + "," + csv(p.condition_a) + "," +
             csv(p.condition_b) + "," + std::to_string(p.test.n_pairs) + "," +
             std::to_string(p.test.n_zero) + "," + std::to_string(p.test.n) + "," +
             (p.test.ties ? "yes" : "no") + "," + num(p.test.w_plus) + "," + num(p.test.w_minus) +
             "," + p.test.method + "," + num(p.test.z) + "," + num(p.test.p) + "\n";
    return s;
}

std::string markdown(const Design& d, const StudyAnalysis& a, bool plots) {
    std::ostringstream md;
    md << "# " << d.title << "\n\n"
       << a.answers << " answers from " << a.participants << " of " << d.participants.size()
       << " participants (" << d.stimuli.size() << " stimuli; orders: " << d.order_design
       << "). Generated by `iamatree study analyze`; numbers in CSV/JSON beside this file.\n\n";
    if (a.duplicates) md << a.duplicates << " duplicate answers ignored (the first counts).\n\n";
    if (!a.problems.empty()) {
        md << "## Problems in answers.jsonl\n\n";
        for (const std::string& p : a.problems) md << "- " << p << "\n";
        md << "\n";
    }
    md << "## Adjectives per emotion (Table 2 of the paper; % of the emotion's answers)\n\n";
    for (const std::string& condition : with_all(d.conditions)) {
        md << "### Condition: " << condition << "\n\n| emotion | n |";
        for (const std::string& adj : d.adjectives) md << " " << adj << " |";
        md << "\n| --- | --- |";
        for (std::size_t k = 0; k < d.adjectives.size(); ++k) md << " --- |";
        md << "\n";
        for (const ConfusionRow& r : a.confusion) {
            if (r.condition != condition) continue;
            md << "| " << r.emotion << " | " << r.total << " |";
            for (int c : r.counts)
                md << " " << (r.total ? num(100.0 * c / r.total, "%.1f%%") : "–") << " |";
            md << "\n";
        }
        md << "\n";
    }
    if (!d.adjective_groups.empty()) {
        md << "## Grouped adjectives, as the paper's Table 2\n\nRows: the adjective group "
              "chosen; columns: the emotion of the video; % of that video's answers that fall "
              "in a group (adjectives in no group are left out, as the paper left out Calm and "
              "Soft).\n\n";
        for (const std::string& condition : with_all(d.conditions)) {
            md << "### Condition: " << condition << "\n\n| adjective |";
            for (const std::string& e : d.emotions) md << " " << e << " |";
            md << "\n| --- |";
            for (std::size_t k = 0; k < d.emotions.size(); ++k) md << " --- |";
            md << "\n";
            for (std::size_t g = 0; g < d.adjective_groups.size(); ++g) {
                md << "| " << d.adjective_groups[g].name << " |";
                for (const ConfusionRow& r : a.confusion)
                    if (r.condition == condition)
                        md << " "
                           << (r.grouped_total
                                   ? num(100.0 * r.group_counts[g] / r.grouped_total, "%.1f%%")
                                   : "–")
                           << " |";
                md << "\n";
            }
            md << "\n";
        }
    }
    md << "## Mean ratings with 95 % confidence intervals (Table 3 of the paper)\n\n"
       << "Student t interval over all answers of the cell (every chunk pooled).\n\n| item | "
          "condition |";
    for (const std::string& e : d.emotions) md << " " << e << " |";
    md << "\n| --- | --- |";
    for (std::size_t k = 0; k < d.emotions.size(); ++k) md << " --- |";
    md << "\n";
    for (const LikertItem& item : d.likert)
        for (const std::string& condition : with_all(d.conditions)) {
            md << "| " << item.id << " | " << condition << " |";
            for (const std::string& e : d.emotions)
                for (const RatingCell& c : a.ratings)
                    if (c.item == item.id && c.condition == condition && c.emotion == e &&
                        c.chunk.empty())
                        md << " "
                           << (c.stats.n ? num(c.stats.mean, "%.3f") + " [" +
                                               num(c.stats.ci_low, "%.2f") + ", " +
                                               num(c.stats.ci_high, "%.2f") +
                                               "] n=" + std::to_string(c.stats.n)
                                         : std::string("–"))
                           << " |";
            md << "\n";
        }
    if (!a.paired.empty()) {
        md << "\n## Paired comparisons (Wilcoxon signed-rank, two-sided)\n\n"
           << "Per participant: mean over the emotion's chunks in each condition; difference "
              "a − b; zero differences dropped. `exact` = exact null distribution (no ties, n ≤ "
           << kWilcoxonExactMax
           << "); `normal` = normal approximation with tie and continuity correction.\n\n"
              "| item | emotion | a − b | n | W+ | W− | method | p |\n| --- | --- | --- | --- | "
              "--- | --- | --- | --- |\n";
        for (const PairedComparison& p : a.paired)
            md << "| " << p.item << " | " << p.emotion << " | " << p.condition_a << " − "
               << p.condition_b << " | " << p.test.n << " | " << num(p.test.w_plus) << " | "
               << num(p.test.w_minus) << " | " << p.test.method << " | " << num(p.test.p, "%.4g")
               << " |\n";
    }
    if (plots) {
        md << "\n## Charts (Figures 14–15 of the paper)\n\n";
        for (const std::string& e : d.emotions)
            md << "![" << e << "](valence_arousal_" << e << ".png) ([PDF](valence_arousal_" << e
               << ".pdf))\n\n";
    }
    return md.str();
}

}  // namespace

void write_report(const Design& d, const StudyAnalysis& a, const fs::path& out_dir, bool plots) {
    fs::create_directories(out_dir);
    write_file_atomically(out_dir / "confusion.csv", confusion_csv(d, a));
    if (!d.adjective_groups.empty())
        write_file_atomically(out_dir / "confusion_grouped.csv", grouped_csv(d, a));
    write_file_atomically(out_dir / "ratings.csv", ratings_csv(a));
    write_file_atomically(out_dir / "paired.csv", paired_csv(a));
    write_file_atomically(out_dir / "report.json", analysis_json(d, a).dump(2) + "\n");
    if (plots) write_valence_arousal_charts(d, a, out_dir);
    write_file_atomically(out_dir / "report.md", markdown(d, a, plots));
}

}  // namespace iamatree::study

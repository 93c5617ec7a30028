#pragma once
// A study's design as `study make` writes it and `serve`/`analyze` read it: the stimuli (one
// per emotion x chunk x condition, with opaque ids so the page reveals nothing), the rating
// items, the participants and their orders. Files: DIR/manifest.json (everything),
// DIR/orders.json, DIR/study.json (the blinded view the page loads). docs/STUDY.md.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/study_file.h"

namespace iamatree::study {

struct Stimulus {
    std::string id;    // "s01" ... opaque on purpose: participants can see it in the page
    std::string file;  // relative to DIR: "clips/s01.mp4"
    std::string emotion, chunk, condition;
    double start_s = 0.0, end_s = 0.0;
    int first_frame = 0, last_frame = 0;  // at the study's fps, inclusive
    std::string hash;  // content hash of everything that makes the clip (16 hex digits)
};

// One field list for writing and reading (manifest.json keys = the field names).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Stimulus, id, file, emotion, chunk, condition, start_s, end_s,
                                   first_frame, last_frame, hash)

struct Design {
    std::string title;
    std::uint64_t seed = 1;
    int fps = 25;
    std::string consent_text;
    std::vector<LikertItem> likert;
    std::vector<std::string> adjectives;
    std::vector<AdjectiveGroup> adjective_groups;
    std::vector<std::string> emotions, chunks, conditions;  // study-file order
    std::vector<Stimulus> stimuli;
    std::optional<std::string> practice;    // id of the stimulus shown as the practice trial
    std::vector<std::string> participants;  // "P01" ...
    std::string order_design;               // "williams" or "shuffle"
    bool clips_rendered = false;            // false: made with --no-render (planning; clips absent)
    std::map<std::string, std::vector<std::string>> orders;  // participant -> stimulus ids

    const Stimulus* find_stimulus(const std::string& id) const;
    bool has_participant(const std::string& id) const;
};

// Stimuli, participants and orders of a study. `version` is part of every stimulus hash (a new
// build re-renders). Does not touch the disk beyond reading the files the hashes cover.
Design make_design(const Study& study, const std::string& version);

// Williams square for n treatments: n rows when n is even, 2n (the square and its mirror) when
// odd; every treatment once per row and per column, every ordered pair of neighbours equally
// often. Row r, column k -> treatment index.
std::vector<std::vector<int>> williams_square(int n);

// Orders for `participants` over `n` stimuli (indices), by `design` (resolved from Auto).
std::vector<std::vector<int>> participant_orders(int n, int participants, std::uint64_t seed,
                                                 OrderDesign design, std::string& design_name);

nlohmann::json manifest_json(const Design& d);
nlohmann::json orders_json(const Design& d);
nlohmann::json public_json(const Design& d);  // what the page may see: no emotion/chunk/condition

// Reads DIR/manifest.json and DIR/orders.json back; malformed files are input errors.
Design load_design(const std::filesystem::path& dir);

}  // namespace iamatree::study

#include "study/design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"

namespace iamatree::study {
namespace fs = std::filesystem;
using nlohmann::json;

const Stimulus* Design::find_stimulus(const std::string& id) const {
    for (const Stimulus& s : stimuli)
        if (s.id == id) return &s;
    return nullptr;
}

bool Design::has_participant(const std::string& id) const { return orders.count(id) != 0; }

namespace {

// FNV-1a, 64 bit: stable across platforms and builds, enough to tell "same clip inputs".
struct Fnv64 {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    void add(std::string_view bytes) {
        for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
        add_separator();
    }
    void add_separator() { h = (h ^ 0xffu) * 0x100000001b3ULL; }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

std::string zero_padded(const std::string& prefix, std::size_t i, std::size_t count) {
    const int width = std::max(2, static_cast<int>(std::to_string(count).size()));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*zu", width, i);
    return prefix + buf;
}

// Fisher-Yates over the counter-based RNG (no std::distribution: identical everywhere).
void shuffle(std::vector<int>& v, Rng rng) {
    for (std::size_t i = v.size(); i > 1; --i) {
        const auto j = static_cast<std::size_t>(rng.uniform_double() * static_cast<double>(i));
        std::swap(v[i - 1], v[std::min(j, i - 1)]);
    }
}

std::vector<int> identity(int n) {
    std::vector<int> v(static_cast<std::size_t>(n));
    std::iota(v.begin(), v.end(), 0);
    return v;
}

}  // namespace

std::vector<std::vector<int>> williams_square(int n) {
    IAT_CHECK(n >= 1);
    // First row 0, 1, n-1, 2, n-2, ...; row r adds r (mod n). For odd n the mirrored rows are
    // needed too, or each ordered pair of neighbours would follow in one direction only.
    std::vector<int> first;
    for (int k = 0, lo = 1, hi = n - 1; k < n; ++k)
        first.push_back(k == 0 ? 0 : (k % 2 == 1 ? lo++ : hi--));
    std::vector<std::vector<int>> rows;
    for (int r = 0; r < n; ++r) {
        std::vector<int> row;
        for (int x : first) row.push_back((x + r) % n);
        rows.push_back(row);
    }
    if (n % 2 == 1)
        for (int r = 0; r < n; ++r)
            rows.emplace_back(rows[static_cast<std::size_t>(r)].rbegin(),
                              rows[static_cast<std::size_t>(r)].rend());
    return rows;
}

std::vector<std::vector<int>> participant_orders(int n, int participants, std::uint64_t seed,
                                                 OrderDesign design, std::string& design_name) {
    const int rows = n % 2 == 0 ? n : 2 * n;
    if (design == OrderDesign::Auto)
        design = participants % rows == 0 ? OrderDesign::Williams : OrderDesign::Shuffle;
    if (design == OrderDesign::Williams && participants % rows != 0)
        throw_input_error("", 0,
                          "order = \"williams\" needs the participant count to be a multiple of " +
                              std::to_string(rows) + " (the Williams square's rows for " +
                              std::to_string(n) + " stimuli); got " + std::to_string(participants) +
                              " (use \"auto\" or \"shuffle\")");
    std::vector<std::vector<int>> orders;
    if (design == OrderDesign::Williams) {
        design_name = "williams";
        // Randomise the square without breaking its balance: relabel the treatments and permute
        // the rows, both seeded.
        const auto square = williams_square(n);
        std::vector<int> label = identity(n), row_of = identity(rows);
        shuffle(label, Rng::for_key(seed, RngPurpose::StudyOrder, 0, 1));
        shuffle(row_of, Rng::for_key(seed, RngPurpose::StudyOrder, 0, 2));
        for (int p = 0; p < participants; ++p) {
            std::vector<int> order;
            for (int t :
                 square[static_cast<std::size_t>(row_of[static_cast<std::size_t>(p % rows)])])
                order.push_back(label[static_cast<std::size_t>(t)]);
            orders.push_back(order);
        }
    } else {
        design_name = "shuffle";
        for (int p = 0; p < participants; ++p) {
            std::vector<int> order = identity(n);
            shuffle(order,
                    Rng::for_key(seed, RngPurpose::StudyOrder, 1, static_cast<std::uint64_t>(p)));
            orders.push_back(order);
        }
    }
    return orders;
}

Design make_design(const Study& study, const std::string& version) {
    Design d;
    d.title = study.title;
    d.seed = study.seed;
    d.fps = study.render.fps;
    d.consent_text = study.consent_text;
    d.likert = study.likert;
    d.adjectives = study.adjectives;
    d.adjective_groups = study.adjective_groups;
    for (const auto& m : study.motions) d.emotions.push_back(m.emotion);
    for (const auto& c : study.chunks) d.chunks.push_back(c.name);
    for (const auto& c : study.conditions) d.conditions.push_back(c.name);

    const std::size_t count = study.motions.size() * study.chunks.size() * study.conditions.size();
    for (const MotionSpec& m : study.motions)
        for (const ChunkSpec& c : study.chunks)
            for (const ConditionSpec& cond : study.conditions) {
                Stimulus s;
                s.id = zero_padded("s", d.stimuli.size() + 1, count);
                s.file = "clips/" + s.id + ".mp4";
                s.emotion = m.emotion;
                s.chunk = c.name;
                s.condition = cond.name;
                s.start_s = c.start_s;
                s.end_s = c.end_s;
                s.first_frame = static_cast<int>(std::lround(c.start_s * study.render.fps));
                s.last_frame = std::max(
                    s.first_frame, static_cast<int>(std::lround(c.end_s * study.render.fps)) - 1);
                // Everything that changes the clip's pixels as far as the study knows it: the
                // scene and motion bytes, renderer, settings, frames, seed and the build.
                Fnv64 h;
                h.add("iamatree-study-stimulus-1");
                h.add(version);
                h.add(cond.name);
                h.add(cond.renderer);
                for (const fs::path& f : {cond.scene, m.scene, m.motion, study.render.base_scene,
                                          study.render.calibration})
                    h.add(f.empty() ? std::string() : read_file(f));
                h.add(std::to_string(study.render.width) + "x" +
                      std::to_string(study.render.height) + "@" + std::to_string(study.render.spp) +
                      "spp," + std::to_string(study.render.fps) + "fps,seed" +
                      std::to_string(study.seed) + ",frames" + std::to_string(s.first_frame) + "-" +
                      std::to_string(s.last_frame));
                s.hash = h.hex();
                d.stimuli.push_back(s);
            }
    if (study.practice)
        for (const Stimulus& s : d.stimuli)
            if (s.emotion == study.practice->emotion && s.chunk == study.practice->chunk &&
                s.condition == study.practice->condition)
                d.practice = s.id;

    for (int p = 0; p < study.participants; ++p)
        d.participants.push_back(zero_padded("P", static_cast<std::size_t>(p + 1),
                                             static_cast<std::size_t>(study.participants)));
    const auto orders = participant_orders(static_cast<int>(d.stimuli.size()), study.participants,
                                           study.seed, study.order, d.order_design);
    for (std::size_t p = 0; p < orders.size(); ++p) {
        std::vector<std::string> ids;
        for (int i : orders[p]) ids.push_back(d.stimuli[static_cast<std::size_t>(i)].id);
        d.orders[d.participants[p]] = ids;
    }
    return d;
}

namespace {

json ratings_json(const Design& d) { return {{"likert", d.likert}, {"adjectives", d.adjectives}}; }

json groups_json(const Design& d) {
    const json groups = d.adjective_groups;
    return groups.is_null() ? json::array() : groups;
}

}  // namespace

json manifest_json(const Design& d) {
    const json stimuli = d.stimuli;
    return {{"format", "iamatree-study-manifest"},
            {"version", 1},
            {"title", d.title},
            {"seed", d.seed},
            {"fps", d.fps},
            {"consent", d.consent_text},
            {"ratings", ratings_json(d)},
            {"adjective_groups", groups_json(d)},
            {"emotions", d.emotions},
            {"chunks", d.chunks},
            {"conditions", d.conditions},
            {"practice", d.practice ? json(*d.practice) : json(nullptr)},
            {"clips_rendered", d.clips_rendered},
            {"participants", d.participants},
            {"stimuli", stimuli}};
}

json orders_json(const Design& d) {
    json orders = json::object();
    for (const auto& [p, ids] : d.orders) orders[p] = ids;
    return {{"format", "iamatree-study-orders"},
            {"version", 1},
            {"design", d.order_design},
            {"seed", d.seed},
            {"orders", orders}};
}

json public_json(const Design& d) {
    json stimuli = json::array();
    for (const Stimulus& s : d.stimuli) stimuli.push_back({{"id", s.id}, {"file", s.file}});
    json practice = nullptr;
    if (d.practice) practice = {{"file", d.find_stimulus(*d.practice)->file}};
    return {{"title", d.title},
            {"consent", d.consent_text},
            {"ratings", ratings_json(d)},
            {"practice", practice},
            {"stimuli", stimuli}};
}

namespace {

json parse_json_file(const fs::path& path) {
    try {
        return json::parse(read_file(path));
    } catch (const json::exception& e) {
        throw_input_error(path.string(), 0, std::string("not valid JSON: ") + e.what());
    }
}

}  // namespace

Design load_design(const fs::path& dir) {
    const fs::path mpath = dir / "manifest.json", opath = dir / "orders.json";
    if (!fs::is_regular_file(mpath))
        throw_input_error(mpath.string(), 0,
                          "no study manifest here (expected a folder made by 'iamatree study "
                          "make')");
    const json m = parse_json_file(mpath);
    const json o = parse_json_file(opath);
    Design d;
    try {
        if (m.at("format") != "iamatree-study-manifest" || m.at("version") != 1)
            throw_input_error(mpath.string(), 0, "not an iamatree study manifest, version 1");
        d.title = m.at("title");
        d.seed = m.at("seed");
        d.fps = m.at("fps");
        d.consent_text = m.at("consent");
        d.likert = m.at("ratings").at("likert").get<std::vector<LikertItem>>();
        d.adjectives = m.at("ratings").at("adjectives").get<std::vector<std::string>>();
        d.adjective_groups = m.at("adjective_groups").get<std::vector<AdjectiveGroup>>();
        d.emotions = m.at("emotions").get<std::vector<std::string>>();
        d.chunks = m.at("chunks").get<std::vector<std::string>>();
        d.conditions = m.at("conditions").get<std::vector<std::string>>();
        if (!m.at("practice").is_null()) d.practice = m.at("practice").get<std::string>();
        d.participants = m.at("participants").get<std::vector<std::string>>();
        d.clips_rendered = m.at("clips_rendered");
        d.stimuli = m.at("stimuli").get<std::vector<Stimulus>>();
        if (o.at("format") != "iamatree-study-orders")
            throw_input_error(opath.string(), 0, "not an iamatree study orders file");
        d.order_design = o.at("design");
        for (const auto& [p, ids] : o.at("orders").items())
            d.orders[p] = ids.get<std::vector<std::string>>();
    } catch (const json::exception& e) {
        throw_input_error(mpath.string(), 0, std::string("malformed study files: ") + e.what());
    }
    for (const auto& [p, ids] : d.orders)
        for (const std::string& id : ids)
            if (!d.find_stimulus(id))
                throw_input_error(opath.string(), 0,
                                  "participant " + p + " has unknown stimulus '" + id + "'");
    return d;
}

}  // namespace iamatree::study

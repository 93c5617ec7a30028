#include "pipeline/scene_animation.h"

#include <algorithm>
#include <cmath>

#include "color/leaf_palette.h"
#include "core/error.h"
#include "core/log.h"
#include "descriptors/analysis.h"
#include "descriptors/calibration.h"
#include "mapping/controls.h"
#include "mapping/mapping.h"
#include "motion/load_motion.h"
#include "pipeline/calibration_sets.h"
#include "pipeline/frame_count.h"
#include "pipeline/motion_options.h"
#include "pipeline/shutter_states.h"
#include "pipeline/tree_geometry.h"
#include "pipeline/tree_setup.h"
#include "sim/cache.h"
#include "sim/record_release.h"

namespace iamatree::pipeline {

SceneAnimation::SceneAnimation(double fps, double rate_hz, std::vector<sim::TreeInfo> trees,
                               std::vector<sim::FrameRecord> records)
    : m_fps(fps),
      m_rate_hz(rate_hz),
      m_trees(std::move(trees)),
      m_records(std::make_shared<sim::MemoryFrames>(std::move(records), rate_hz)) {
    m_frames = m_records;
    m_frame_count = m_records->frame_count();
}

namespace {

// Output frame f samples the simulation step floor(f * rate / fps) (exact when rate/fps is whole).
std::int64_t step_of_frame(int frame, double rate_hz, double fps) {
    return static_cast<std::int64_t>(std::floor(frame * rate_hz / fps + 1e-9));
}

}  // namespace

SceneAnimation SceneAnimation::simulate(const std::vector<scene::TreeSpec>& trees,
                                        const AnimationOptions& options) {
    if (!(options.fps > 0.0 && options.fps <= 1000.0))
        throw_input_error(SourceLoc{},
                          "fps must be in (0, 1000], got " + std::to_string(options.fps));
    if (trees.empty()) throw_input_error(SourceLoc{}, "the scene has no [[tree]]");
    if (!(options.shutter >= 0.0 && options.shutter <= 1.0))
        throw_input_error(SourceLoc{}, "camera.shutter must be in [0, 1] (a fraction of a frame)");
    // Every tree's options first: a bad value is reported before any analysis.
    std::vector<MotionOptions> motion_options_of;
    for (const scene::TreeSpec& spec : trees)
        motion_options_of.push_back(motion_options(spec.options));

    // 1. Descriptors of every tree's motion.
    std::vector<descriptors::DescriptorTable> tables;
    tables.reserve(trees.size());
    for (std::size_t i = 0; i < trees.size(); ++i) {
        inform("tree '" + trees[i].name + "': analysing " + trees[i].motion);
        tables.push_back(load_and_analyze(trees[i].motion, motion_options_of[i]));
    }
    // 2. Calibrations: the scene's trees, a calibration set or a file.
    const std::vector<descriptors::Calibration> calibrations =
        tree_calibrations(trees, motion_options_of, tables, options.calibration_sets);

    // 3. Mapping -> controls -> simulations.
    std::vector<sim::TreeSim> sims;
    std::vector<color::LeafPalette> palettes;
    std::vector<sim::TreeInfo> infos;
    double rate = tables.front().rate_hz;
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const scene::TreeSpec& spec = trees[i];
        const descriptors::Calibration& cal = calibrations[i];
        if (tables[i].rate_hz != rate)
            throw_internal_error("descriptor tables of one scene have different rates");
        const mapping::Mapping map =
            spec.mapping.empty() ? mapping::default_mapping() : mapping::load_mapping(spec.mapping);
        sims.emplace_back(tree_params(spec, static_cast<int>(i)),
                          mapping::compute_controls(map, tables[i], cal));
        palettes.push_back(spec.palette.empty() ? color::default_leaf_palette()
                                                : color::load_leaf_palette(spec.palette));
        infos.push_back(tree_info(spec));
    }

    // 4. Step all trees; sample the output frames. The longest motion sets the length; shorter
    // ones hold their last controls. Each frame records the trees' states and the leaves born
    // since the previous frame (sim/frame_record.h): memory grows with births, not frames x
    // live leaves.
    std::int64_t total_steps = 0;
    for (const auto& s : sims) total_steps = std::max(total_steps, s.natural_steps());
    const int frames = output_frame_count(total_steps, rate, options.fps);
    if (options.before_simulating) {
        AnimationPlan plan;
        plan.trees = trees.size();
        plan.frames = static_cast<std::uint64_t>(frames);
        plan.shutter_instants = options.shutter > 0.0 ? kShutterTimeSteps : 0;
        for (const scene::TreeSpec& spec : trees)  // emission adds at most rate_max dt a step
            plan.births_bound +=
                sim::kBranchCount *
                (static_cast<std::uint64_t>(
                     std::ceil(spec.leaves.rate_max * static_cast<double>(total_steps) / rate)) +
                 1);
        options.before_simulating(plan);
    }
    for (const auto& s : sims)
        if (s.dt() != 1.0 / rate)
            throw_internal_error("a tree's time step differs from 1 / the analysis rate");
    const int simulated =
        options.last_frame ? std::clamp(*options.last_frame + 1, 1, frames) : frames;
    std::vector<sim::FrameRecord> records;
    records.reserve(static_cast<std::size_t>(simulated));
    sim::LiveWindow window;
    std::optional<sim::RecordRelease> release;
    if (options.first_read_frame || options.last_read_frame)
        release.emplace(options.first_read_frame.value_or(0),
                        options.last_read_frame.value_or(std::numeric_limits<int>::max() - 1));
    std::uint64_t births = 0;
    std::vector<ShutterSampler> shutter_samplers(sims.begin(), sims.end());
    for (int f = 0; f < simulated; ++f) {
        const std::int64_t target = step_of_frame(f, rate, options.fps);
        sim::FrameRecord rec;
        rec.frame = f;
        rec.step = target;
        rec.time_s = static_cast<double>(target) / rate;
        const std::vector<double> instants =
            options.shutter > 0.0 ? shutter_instants(target, rate, options.fps, options.shutter)
                                  : std::vector<double>{};
        for (double s : instants) rec.shutter.push_back({s / rate, {}});
        for (std::size_t i = 0; i < sims.size(); ++i) {
            try {
                // The shutter's instants up to the frame's step, the frame, then the rest (the
                // simulation only steps forward).
                std::size_t k = 0;
                for (; k < instants.size() && instants[k] <= static_cast<double>(target); ++k)
                    rec.shutter[k].trees.push_back(shutter_samplers[i].at(instants[k]));
                while (sims[i].step_index() < target) sims[i].step();
                rec.trees.push_back(sims[i].state(/*with_leaves=*/false));
                // Births past the frame's step (a shutter closing later) are kept with this
                // frame's; readers take a birth only from its birth_step on.
                for (; k < instants.size(); ++k)
                    rec.shutter[k].trees.push_back(shutter_samplers[i].at(instants[k]));
            } catch (const Error& e) {
                throw_input_error(SourceLoc{}, "output frame " + std::to_string(f) + ": " +
                                                   e.message() + " (scene line " +
                                                   std::to_string(trees[i].source_line) + ")");
            }
            std::vector<sim::LeafBirth> born = sims[i].take_births();
            for (sim::LeafBirth& b : born) {
                sim::LeafState& l = b.born;
                l.albedo = Vec3f(color::leaf_albedo(palettes[i], l.hue_control, l.value_control));
                if (!sim::all_finite(l))
                    throw_internal_error("frame " + std::to_string(f) +
                                         " has a non-finite leaf after the stability guard");
            }
            births += born.size();
            rec.births.push_back(std::move(born));
        }
        sim::FrameState check;
        check.trees = rec.trees;
        if (!sim::all_finite(check))
            throw_internal_error("frame " + std::to_string(f) +
                                 " has non-finite values after the stability guard");
        rec.first_live_frame = window.add(rec);
        records.push_back(std::move(rec));
        if (options.each_frame) {
            scene::FrameGeometry g =
                to_frame_geometry(infos, sim::state_from_records(records, f, 1.0 / rate));
            options.each_frame(f, g);
        }
        if (release) release->after_frame(records);
    }
    std::size_t peak = 0;
    for (const auto& s : sims) peak += s.leaves().peak_live();
    inform("simulated " + std::to_string(trees.size()) + " tree(s), " +
           std::to_string(sims.front().step_index()) + " steps at " +
           std::to_string(static_cast<int>(rate)) + " Hz, " + std::to_string(simulated) +
           (simulated < frames ? " of " + std::to_string(frames) : std::string()) +
           " frames; peak live leaves " + std::to_string(peak) + ", " + std::to_string(births) +
           " leaf births");
    SceneAnimation a(options.fps, rate, std::move(infos), std::move(records));
    a.m_frame_count = frames;
    if (release) {
        a.m_read_from = options.first_read_frame.value_or(0);
        a.m_read_to = options.last_read_frame.value_or(std::numeric_limits<int>::max());
    }
    a.m_shutter = options.shutter;
    return a;
}

SceneAnimation SceneAnimation::read_cache(const std::string& path) {
    std::shared_ptr<sim::CacheReader> reader = sim::CacheReader::open(path);
    SceneAnimation a;
    a.m_fps = reader->header().fps;
    a.m_rate_hz = reader->header().rate_hz;
    a.m_shutter = reader->header().shutter;
    a.m_trees = reader->header().trees;
    a.m_animation_hash = reader->header().animation_hash;
    a.m_frame_count = reader->frame_count();
    a.m_frames = std::move(reader);
    return a;
}

namespace {
sim::CacheHeader cache_header(double fps, double rate, const std::vector<sim::TreeInfo>& trees,
                              const std::string& hash, double shutter) {
    sim::CacheHeader d;
    d.animation_hash = hash;
    d.shutter = shutter;
    d.fps = fps;
    d.rate_hz = rate;
    d.trees = trees;
    return d;
}
}  // namespace

void SceneAnimation::write_cache(const std::string& path) const {
    if (!m_records || m_records->frame_count() != m_frame_count || m_read_from > 0 ||
        m_read_to < m_frame_count - 1)
        throw_internal_error("only a wholly simulated animation can be written as a cache");
    sim::write_cache_binary(cache_header(m_fps, m_rate_hz, m_trees, m_animation_hash, m_shutter),
                            m_records->records(), path);
}

void SceneAnimation::write_cache_json(const std::string& path) const {
    if (!m_frames || m_frames->frame_count() != m_frame_count || m_read_from > 0 ||
        m_read_to < m_frame_count - 1)
        throw_internal_error("only a whole animation can be written as a cache");
    sim::write_cache_json(cache_header(m_fps, m_rate_hz, m_trees, m_animation_hash, m_shutter),
                          *m_frames, path);
}

sim::FrameState SceneAnimation::state(int frame) const {
    if (frame < 0 || frame >= frame_count())
        throw_input_error(SourceLoc{}, "frame " + std::to_string(frame) +
                                           " out of range (the animation has " +
                                           std::to_string(frame_count()) + " frames, 0.." +
                                           std::to_string(frame_count() - 1) + ")");
    if (frame >= m_frames->frame_count())
        throw_internal_error("frame " + std::to_string(frame) + " was not simulated (last_frame)");
    if (frame < m_read_from || frame > m_read_to)
        throw_internal_error("frame " + std::to_string(frame) +
                             " was freed (outside AnimationOptions::first/last_read_frame)");
    return m_frames->state(frame);
}

scene::FrameGeometry SceneAnimation::frame_geometry(int frame) const {
    return to_frame_geometry(m_trees, state(frame));
}

}  // namespace iamatree::pipeline

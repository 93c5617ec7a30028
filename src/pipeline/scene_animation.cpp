#include "pipeline/scene_animation.h"

#include <cmath>

#include "color/leaf_palette.h"
#include "core/error.h"
#include "core/log.h"
#include "descriptors/analysis.h"
#include "descriptors/calibration.h"
#include "mapping/controls.h"
#include "mapping/mapping.h"
#include "pipeline/calibration_sets.h"
#include "pipeline/frame_count.h"
#include "pipeline/motion_options.h"
#include "pipeline/tree_geometry.h"
#include "pipeline/tree_setup.h"
#include "sim/cache.h"

namespace iamatree::pipeline {

SceneAnimation::SceneAnimation(double fps, double rate_hz, std::vector<sim::TreeInfo> trees,
                               std::vector<sim::FrameState> frames)
    : m_fps(fps), m_rate_hz(rate_hz), m_trees(std::move(trees)), m_frames(std::move(frames)) {}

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
    // ones hold their last controls.
    std::int64_t total_steps = 0;
    for (const auto& s : sims) total_steps = std::max(total_steps, s.natural_steps());
    const int frames = output_frame_count(total_steps, rate, options.fps);
    std::vector<sim::FrameState> states;
    states.reserve(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        const std::int64_t target = step_of_frame(f, rate, options.fps);
        sim::FrameState fs;
        fs.frame = f;
        fs.step = target;
        fs.time_s = static_cast<double>(target) / rate;
        for (std::size_t i = 0; i < sims.size(); ++i) {
            try {
                while (sims[i].step_index() < target) sims[i].step();
            } catch (const Error& e) {
                throw_input_error(SourceLoc{}, "output frame " + std::to_string(f) + ": " +
                                                   e.message() + " (scene line " +
                                                   std::to_string(trees[i].source_line) + ")");
            }
            sim::TreeState ts = sims[i].state();
            for (sim::LeafState& l : ts.leaves)
                l.albedo = Vec3f(color::leaf_albedo(palettes[i], l.hue_control, l.value_control));
            fs.trees.push_back(std::move(ts));
        }
        if (!sim::all_finite(fs))
            throw_internal_error("frame " + std::to_string(f) +
                                 " has non-finite values after the stability guard");
        states.push_back(std::move(fs));
    }
    std::size_t peak = 0;
    for (const auto& s : sims) peak += s.leaves().peak_live();
    inform("simulated " + std::to_string(trees.size()) + " tree(s), " +
           std::to_string(total_steps) + " steps at " + std::to_string(static_cast<int>(rate)) +
           " Hz, " + std::to_string(frames) + " frames; peak live leaves " + std::to_string(peak));
    return SceneAnimation(options.fps, rate, std::move(infos), std::move(states));
}

SceneAnimation SceneAnimation::read_cache(const std::string& path) {
    sim::CacheData d = sim::read_cache(path);
    SceneAnimation a(d.fps, d.rate_hz, std::move(d.trees), std::move(d.frames));
    a.set_animation_hash(std::move(d.animation_hash));
    return a;
}

namespace {
sim::CacheData to_cache(double fps, double rate, const std::vector<sim::TreeInfo>& trees,
                        const std::vector<sim::FrameState>& frames, const std::string& hash) {
    sim::CacheData d;
    d.animation_hash = hash;
    d.fps = fps;
    d.rate_hz = rate;
    d.trees = trees;
    d.frames = frames;
    return d;
}
}  // namespace

void SceneAnimation::write_cache(const std::string& path) const {
    sim::write_cache_binary(to_cache(m_fps, m_rate_hz, m_trees, m_frames, m_animation_hash), path);
}

void SceneAnimation::write_cache_json(const std::string& path) const {
    sim::write_cache_json(to_cache(m_fps, m_rate_hz, m_trees, m_frames, m_animation_hash), path);
}

const sim::FrameState& SceneAnimation::state(int frame) const {
    if (frame < 0 || frame >= frame_count())
        throw_input_error(SourceLoc{}, "frame " + std::to_string(frame) +
                                           " out of range (the animation has " +
                                           std::to_string(frame_count()) + " frames, 0.." +
                                           std::to_string(frame_count() - 1) + ")");
    return m_frames[static_cast<std::size_t>(frame)];
}

scene::FrameGeometry SceneAnimation::frame_geometry(int frame) const {
    return to_frame_geometry(m_trees, state(frame));
}

}  // namespace iamatree::pipeline

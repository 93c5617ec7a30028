#pragma once
// A scene's trees, animated: for every tree load_motion -> descriptors::analyze_motion (with the
// tree's load and analysis options, motion_options.h) -> calibration (calibration_sets.h:
// "scene", "set:NAME" or a file) -> mapping -> sim::TreeSim, sampled at the output fps.
// Deterministic (no threads), and the cache round-trips it exactly, so a render node can build
// any frame's FrameGeometry from the cache without re-simulating.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/calibration_set.h"
#include "scene/frame_geometry.h"
#include "scene/tree_spec.h"
#include "sim/frame_record.h"
#include "sim/frame_state.h"

namespace iamatree::pipeline {

// What a simulation will make, known after the analysis and before any step: enough to
// estimate its memory and cache size (app/cost_limits.h check_cache_limit).
struct AnimationPlan {
    std::uint64_t trees = 0, frames = 0;
    std::uint64_t births_bound = 0;      // every emitter at rate_max for the whole animation
    std::uint64_t shutter_instants = 0;  // motion-blur instants per frame (0 = sharp frames)
};

struct AnimationOptions {
    double fps = 25.0;  // output frames per second
    // Called with the plan before simulating; throws to refuse (nothing is simulated).
    std::function<void(const AnimationPlan&)> before_simulating;
    // A render of known frames stops after the last one it needs: its time and memory then
    // depend on that frame, not on the animation's length. frame_count() stays the whole
    // animation's; state(n) of a later frame is an internal error.
    std::optional<int> last_frame;
    // A render of known frames reads only [first_read_frame, last_read_frame]: the records of
    // other frames are freed while simulating (sim/record_release.h), so its memory follows the
    // live leaves and the frames it renders, not the frame index. state(n) of another frame is
    // then an internal error, and no cache can be written.
    std::optional<int> first_read_frame, last_read_frame;
    // Called with every simulated frame's geometry (frame_geometry(f)), in frame order, as soon
    // as the frame is simulated: framing over the animation reads every frame here, before the
    // early ones are freed. The callee may add to the geometry (performers).
    std::function<void(int frame, scene::FrameGeometry& geometry)> each_frame;
    // Motion blur: the shutter as a fraction of a frame (scene::Camera::shutter); > 0 records
    // the trees at kShutterTimeSteps instants over each frame's shutter (FrameState::shutter).
    double shutter = 0.0;
    // The scene's [[calibration_set]]s, for trees with calibration = "set:NAME".
    std::vector<scene::CalibrationSetSpec> calibration_sets;
};

class SceneAnimation {
public:
    // Throws iamatree::Error (input) for bad motions/calibrations/mappings and for an unstable
    // simulation (naming the tree, frame and spring); never returns a broken animation.
    static SceneAnimation simulate(const std::vector<scene::TreeSpec>& trees,
                                   const AnimationOptions& options);
    // Versioned binary cache (docs/CACHE.md); errors name the file. Opens it for random access:
    // each state(n) reads frame n's record and the births it needs, not the whole file.
    static SceneAnimation read_cache(const std::string& path);
    // Binary, atomic; only for a simulated animation (the records are in memory).
    void write_cache(const std::string& path) const;
    void write_cache_json(const std::string& path) const;  // for inspection, atomic

    int frame_count() const { return m_frame_count; }
    // The scene's animation hash this animation was made from (stored in the cache header, so
    // render --cache refuses a cache of another scene); "" if unknown.
    const std::string& animation_hash() const { return m_animation_hash; }
    void set_animation_hash(std::string h) { m_animation_hash = std::move(h); }
    double fps() const { return m_fps; }
    double rate_hz() const { return m_rate_hz; }
    // The camera.shutter its frames carry motion-blur states for (0 = none: sharp frames).
    double shutter() const { return m_shutter; }
    const std::vector<sim::TreeInfo>& trees() const { return m_trees; }
    // Frame in [0, frame_count), live leaves rebuilt from their births (sim/frame_record.h).
    sim::FrameState state(int frame) const;
    // FrameGeometry::trees[i] = the scene's trees[i]; leaves carry `tree`. Material indices are 0
    // (the renderer maps TreeSpec bark/leaf material names).
    scene::FrameGeometry frame_geometry(int frame) const;

    // For tools and tests.
    SceneAnimation(double fps, double rate_hz, std::vector<sim::TreeInfo> trees,
                   std::vector<sim::FrameRecord> records);
    SceneAnimation() = default;

private:
    double m_fps = 25.0, m_rate_hz = 200.0, m_shutter = 0.0;
    std::string m_animation_hash;
    std::vector<sim::TreeInfo> m_trees;
    int m_frame_count = 0;  // the animation's (a render may simulate fewer: last_frame)
    // Frames outside [m_read_from, m_read_to] were freed (AnimationOptions::first_read_frame).
    int m_read_from = 0, m_read_to = std::numeric_limits<int>::max();
    std::shared_ptr<const sim::FrameSource> m_frames;
    std::shared_ptr<const sim::MemoryFrames> m_records;  // simulated: what write_cache writes
};

}  // namespace iamatree::pipeline

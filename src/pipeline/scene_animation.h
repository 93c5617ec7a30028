#pragma once
// A scene's trees, animated: for every tree load_motion -> descriptors::analyze_motion (with the
// tree's load and analysis options, motion_options.h) -> calibration (calibration_sets.h:
// "scene", "set:NAME" or a file) -> mapping -> sim::TreeSim, sampled at the output fps.
// Deterministic (no threads), and the cache round-trips it exactly, so a render node can build
// any frame's FrameGeometry from the cache without re-simulating.
#include <string>
#include <vector>

#include "scene/calibration_set.h"
#include "scene/frame_geometry.h"
#include "scene/tree_spec.h"
#include "sim/frame_state.h"

namespace iamatree::pipeline {

struct AnimationOptions {
    double fps = 25.0;  // output frames per second
    // The scene's [[calibration_set]]s, for trees with calibration = "set:NAME".
    std::vector<scene::CalibrationSetSpec> calibration_sets;
};

class SceneAnimation {
public:
    // Throws iamatree::Error (input) for bad motions/calibrations/mappings and for an unstable
    // simulation (naming the tree, frame and spring); never returns a broken animation.
    static SceneAnimation simulate(const std::vector<scene::TreeSpec>& trees,
                                   const AnimationOptions& options);
    // Versioned binary cache (docs/CACHE.md); errors name the file.
    static SceneAnimation read_cache(const std::string& path);
    void write_cache(const std::string& path) const;       // binary, atomic
    void write_cache_json(const std::string& path) const;  // for inspection, atomic

    int frame_count() const { return static_cast<int>(m_frames.size()); }
    // The scene's animation hash this animation was made from (stored in the cache header, so
    // render --cache refuses a cache of another scene); "" if unknown.
    const std::string& animation_hash() const { return m_animation_hash; }
    void set_animation_hash(std::string h) { m_animation_hash = std::move(h); }
    double fps() const { return m_fps; }
    double rate_hz() const { return m_rate_hz; }
    const std::vector<sim::TreeInfo>& trees() const { return m_trees; }
    const sim::FrameState& state(int frame) const;  // frame in [0, frame_count)
    // FrameGeometry::trees[i] = the scene's trees[i]; leaves carry `tree`. Material indices are 0
    // (the renderer maps TreeSpec bark/leaf material names).
    scene::FrameGeometry frame_geometry(int frame) const;

    // For tools and tests.
    SceneAnimation(double fps, double rate_hz, std::vector<sim::TreeInfo> trees,
                   std::vector<sim::FrameState> frames);
    SceneAnimation() = default;

private:
    double m_fps = 25.0, m_rate_hz = 200.0;
    std::string m_animation_hash;
    std::vector<sim::TreeInfo> m_trees;
    std::vector<sim::FrameState> m_frames;
};

}  // namespace iamatree::pipeline

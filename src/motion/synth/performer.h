#pragma once
// The demo performer: "The Disappearing Box" played in one emotion, as joint rotations per
// frame on the performer skeleton, then as a BVH document (`iamatree synth`). Deterministic: a
// pure function of (emotion, seconds, seed, rate); the seed varies timing and amplitudes a
// little, never the scenario.
#include <cstdint>
#include <vector>

#include "motion/bvh_writer.h"
#include "motion/synth/emotion_style.h"
#include "motion/synth/skeleton.h"

namespace iamatree::motion::synth {

struct SynthOptions {
    Emotion emotion = Emotion::Neutral;
    double seconds = 24.0;  // (0, 600]
    std::uint64_t seed = 1;
    double rate_hz = 200.0;  // [10, 1000]
};

// Throws an input error naming the accepted values when an option is out of range.
void validate(const SynthOptions& options);

// One pose per frame (frame k at t = k / rate), root already corrected for ground contact.
std::vector<Pose> synthesize_poses(const SynthOptions& options);

// Poses as BVH channel values for performer_joints().
BvhDocument to_bvh(const std::vector<Pose>& poses, double rate_hz);

// synthesize_poses + to_bvh.
BvhDocument synthesize_performance(const SynthOptions& options);

}  // namespace iamatree::motion::synth

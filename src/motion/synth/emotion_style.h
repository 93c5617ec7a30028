#pragma once
// How each emotion shapes the performance. The directions follow the expressive-movement
// literature (Wallbott 1998; Gross, Crane & Fredrickson 2012; Laban Effort qualities):
//   happy    expansive (arms wide, upright), quick, light, bouncy;
//   sad      slumped (spine/neck flexed, head down, arms close), slow, confined, low amplitude;
//   stressed quick, jerky (abrupt onsets, tremor, twitches), bound (tense, smaller, fast);
//   cool     relaxed, smooth, open, moderately slow, weight on one leg;
//   neutral  in between.
#include <optional>
#include <string>
#include <string_view>

namespace iamatree::motion::synth {

enum class Emotion { Cool, Happy, Neutral, Sad, Stressed };

struct EmotionStyle {
    Emotion emotion;
    std::string_view name;  // lower case, as on the command line
    double tempo;           // scale of every oscillation frequency (1 = neutral)
    double amplitude;       // scale of gesture amplitudes (1 = neutral)
    double openness_deg;    // extra arm abduction while gesturing (+ wide, − close to the body)
    double spine_flex_deg;  // trunk posture: + slumped forward, − upright/extended
    double neck_flex_deg;   // + head carried forward/down
    double head_flex_deg;
    double shrug_deg;        // clavicle elevation (tension)
    double protraction_deg;  // shoulders rolled forward (collapse)
    double elbow_flex_deg;   // baseline elbow flexion (tension keeps the arms bent)
    double knee_flex_deg;    // baseline knee flexion
    double stance_deg;       // leg abduction (stance width)
    double bounce_deg;       // knee bounce amplitude (lightness)
    double bounce_hz;
    double sway_deg;  // weight shift (pelvis roll)
    double sway_hz;
    double head_tilt_deg;        // lateral head tilt (relaxed "cool" attitude)
    double bow_depth_deg;        // depth of the bows
    double transition_fraction;  // share of each key segment spent moving (rest is held)
    double onset_sharpness;      // 0 symmetric ease-in-out, 1 abrupt onset then settle
    double tremor_deg;           // high-frequency tremor amplitude on arms and head
    double tremor_hz;
    double twitch_rate_hz;  // sudden short jerks per second
    double twitch_deg;
    double breath_deg;       // chest breathing amplitude
    double hand_circle_deg;  // slow small circles of the hands (sad: curved, hesitant paths)
};

const EmotionStyle& emotion_style(Emotion e);
// Case-insensitive; nullopt for an unknown name.
std::optional<Emotion> emotion_from_name(std::string_view name);
std::string_view emotion_name(Emotion e);
// "cool, happy, neutral, sad, stressed".
std::string emotion_names_list();

}  // namespace iamatree::motion::synth

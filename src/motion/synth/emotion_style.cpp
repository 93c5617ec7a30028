#include "motion/synth/emotion_style.h"

#include <array>
#include <cctype>

namespace iamatree::motion::synth {
namespace {

// Columns as in EmotionStyle. Tempo × amplitude sets the accelerations (Time Effort ~ A·f²)
// and speeds (Weight Effort ~ (A·f)²): happy 1.40·1.35, stressed 1.55·0.75 plus tremor and
// twitches, cool 0.85·1.00, neutral 1·0.9, sad 0.60·0.50, so sad is lowest on both by far.
const std::array<EmotionStyle, 5> kStyles{{
    // emotion, name, tempo, ampl, open, spine, neck, head, shrug, protr, elbow, knee, stance,
    // bounce, bounce_hz, sway, sway_hz, tilt, bow, trans, onset, tremor, tremor_hz,
    // twitch_rate, twitch, breath, hand_circle
    {Emotion::Cool, "cool", 0.85, 1.00, 10.0, -3.0, -2.0, -2.0, -2.0, 0.0, 10.0, 3.0, 4.0, 0.0,
     0.0,           2.5,    0.18, 6.0,  40.0, 0.95, 0.0,  0.0,  0.0,  0.0, 0.0,  1.2, 0.0},
    {Emotion::Happy, "happy", 1.40, 1.35, 22.0, -6.0, -4.0, -6.0, 0.0,
     -3.0,           8.0,     2.0,  8.0,  4.0,  1.6,  1.0,  0.35, 0.0,
     45.0,           0.60,    0.2,  0.0,  0.0,  0.0,  0.0,  1.5,  0.0},
    {Emotion::Neutral,
     "neutral",
     1.00,
     0.90,
     0.0,
     0.0,
     0.0,
     0.0,
     0.0,
     0.0,
     12.0,
     2.0,
     3.0,
     0.0,
     0.0,
     1.0,
     0.25,
     0.0,
     40.0,
     0.80,
     0.1,
     0.0,
     0.0,
     0.0,
     0.0,
     1.0,
     0.0},
    {Emotion::Sad, "sad", 0.60, 0.50, -8.0, 12.0, 12.0, 16.0, -3.0, 8.0, 25.0, 6.0, 1.5, 0.0,
     0.0,          0.8,   0.12, 3.0,  35.0, 1.00, 0.0,  0.0,  0.0,  0.0, 0.0,  0.8, 7.0},
    {Emotion::Stressed,
     "stressed",
     1.55,
     0.75,
     -5.0,
     4.0,
     5.0,
     2.0,
     8.0,
     4.0,
     25.0,
     6.0,
     2.5,
     0.0,
     0.0,
     0.6,
     0.5,
     0.0,
     30.0,
     0.5,
     0.6,
     0.25,
     8.5,
     0.9,
     7.0,
     1.8,
     0.0},
}};

}  // namespace

const EmotionStyle& emotion_style(Emotion e) { return kStyles[static_cast<int>(e)]; }

std::optional<Emotion> emotion_from_name(std::string_view name) {
    for (const auto& s : kStyles) {
        if (s.name.size() != name.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i < name.size() && same; ++i)
            same = std::tolower(static_cast<unsigned char>(name[i])) == s.name[i];
        if (same) return s.emotion;
    }
    return std::nullopt;
}

std::string_view emotion_name(Emotion e) { return emotion_style(e).name; }

std::string emotion_names_list() {
    std::string out;
    for (const auto& s : kStyles) {
        if (!out.empty()) out += ", ";
        out += s.name;
    }
    return out;
}

}  // namespace iamatree::motion::synth

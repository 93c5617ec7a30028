#pragma once
// Figure files (`iamatree figure FILE.toml`, docs/FIGURES.md): a still of the paper's Figures
// 11–13 as data — which scene's trees, at which moment of each demo performer's own scenario,
// seen from which camera, and which measured contrast the figure is about.
#include <string>
#include <vector>

#include "core/math.h"
#include "motion/synth/action_time.h"
#include "motion/synth/performer.h"
#include "pipeline/tree_look.h"

namespace iamatree::app {

struct FigurePanel {
    std::string tree;                       // a [[tree]] name of the scene
    std::string label;                      // drawn above the panel
    motion::synth::SynthOptions performer;  // the `iamatree synth` run that made its motion
    int line = 0;
};

// "quantity of panel `larger` exceeds that of panel `smaller`" (panel indices).
struct FigureContrast {
    pipeline::LookQuantity quantity = pipeline::LookQuantity::TipSpread;
    int larger = 0, smaller = 1;
    int line = 0;
};

struct FigureFile {
    std::string file, title;
    std::string scene;                     // absolute
    std::string at_text;                   // "incantations:start"
    motion::synth::ActionMoment at;        // on each panel performer's own timeline
    std::vector<std::string> defines;      // -D overrides of the scene ("render.spp=64")
    Vec3 camera_position{0.0, -3.0, 1.1};  // relative to each panel's tree base
    Vec3 camera_look_at{0.0, 0.0, 0.95};
    double camera_fov_deg = 32.0;
    std::string output;  // PNG of the two-panel still, absolute
    std::vector<FigurePanel> panels;
    std::vector<FigureContrast> contrasts;
};

// Strict: unknown keys, unknown trees' names are checked later (load_figure does not read the
// scene); bad values are input errors with file:line.
FigureFile load_figure_file(const std::string& path);

}  // namespace iamatree::app

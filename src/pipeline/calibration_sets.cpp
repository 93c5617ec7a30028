// Each tree's calibration: the scene's trees, a [[calibration_set]] or a file
// (pipeline/calibration_sets.h).
#include "pipeline/calibration_sets.h"

#include <map>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/log.h"

namespace iamatree::pipeline {

namespace {

const std::string kFix =
    "give a set that spans the performer's range: [[calibration_set]] name = \"lab\", motions = "
    "[\"happy.bvh\", \"sad.bvh\", ...] and calibration = \"set:lab\" in the [[tree]], or a file "
    "from `iamatree calibrate` (docs/SCENES.md \"Calibration\")";

descriptors::Calibration calibrate_tables(const std::vector<const descriptors::DescriptorTable*>& t,
                                          descriptors::CalibrationMode mode,
                                          const MotionOptions& options) {
    descriptors::Calibration c = descriptors::calibrate(t, mode);
    c.options = motion_options_record(options);
    return c;
}

}  // namespace

descriptors::Calibration calibrate_set(const scene::CalibrationSetSpec& set) {
    const auto mode = enum_from_name<descriptors::CalibrationMode>(set.mode);
    if (!mode)
        throw_input_error(
            set.file, set.mode_line,
            "[[calibration_set]] '" + set.name + "' mode: unknown value '" + set.mode +
                "' (expected one of: " + enum_choices_text<descriptors::CalibrationMode>() + ")");
    const MotionOptions options = motion_options(set.options);
    if (set.motions.size() < 2)
        warn(set.file + ":" + std::to_string(set.source_line) + ": [[calibration_set]] '" +
             set.name +
             "' has one motion: every tree calibrated on it is scaled against that "
             "capture alone, so its descriptors span [0, 1] whatever its emotion; " +
             kFix);
    std::vector<descriptors::DescriptorTable> tables;
    for (const std::string& m : set.motions) {
        inform("calibration set '" + set.name + "': analysing " + m);
        tables.push_back(load_and_analyze(m, options));
    }
    std::vector<const descriptors::DescriptorTable*> ptrs;
    for (const auto& t : tables) ptrs.push_back(&t);
    descriptors::Calibration c = calibrate_tables(ptrs, *mode, options);
    c.motions = set.motions;
    return c;
}

std::vector<descriptors::Calibration> tree_calibrations(
    const std::vector<scene::TreeSpec>& trees, const std::vector<MotionOptions>& options,
    const std::vector<descriptors::DescriptorTable>& tables,
    const std::vector<scene::CalibrationSetSpec>& sets) {
    std::vector<descriptors::Calibration> out;
    std::optional<descriptors::Calibration> scene_calibration;
    std::map<std::string, descriptors::Calibration> set_calibrations;
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const scene::TreeSpec& spec = trees[i];
        const std::string file = spec.options.file;
        const int line = spec.calibration.line > 0 ? spec.calibration.line : spec.source_line;
        const std::string tree = "tree '" + spec.name + "'";
        switch (spec.calibration.kind) {
            case scene::CalibrationSource::Kind::Scene: {
                if (!scene_calibration) {
                    std::vector<const descriptors::DescriptorTable*> all;
                    std::set<std::string> motions;
                    for (std::size_t k = 0; k < tables.size(); ++k) {
                        all.push_back(&tables[k]);
                        motions.insert(trees[k].motion);
                    }
                    if (motions.size() < 2)
                        warn(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + tree +
                             " has calibration = \"scene\" but the scene has one motion: it is "
                             "scaled against itself, so its descriptors span [0, 1] whatever its "
                             "emotion (an angry and a sad take look alike); " +
                             kFix);
                    scene_calibration = calibrate_tables(all, descriptors::CalibrationMode::Robust,
                                                         options.front());
                }
                check_calibration_options(*scene_calibration,
                                          "the scene calibration (over all trees, tree '" +
                                              trees.front().name + "' first)",
                                          options[i], file, line, tree);
                out.push_back(*scene_calibration);
                break;
            }
            case scene::CalibrationSource::Kind::Set: {
                const scene::CalibrationSetSpec* set = nullptr;
                for (const auto& s : sets)
                    if (s.name == spec.calibration.set) set = &s;
                if (!set)
                    throw_input_error(file, line,
                                      "calibration = \"set:" + spec.calibration.set +
                                          "\": no [[calibration_set]] of that name");
                auto it = set_calibrations.find(set->name);
                if (it == set_calibrations.end())
                    it = set_calibrations.emplace(set->name, calibrate_set(*set)).first;
                check_calibration_options(it->second, "calibration set '" + set->name + "'",
                                          options[i], file, line, tree);
                out.push_back(it->second);
                break;
            }
            case scene::CalibrationSource::Kind::File: {
                descriptors::Calibration cal = descriptors::load_calibration(spec.calibration.file);
                descriptors::check_compatible(cal, tables[i], spec.calibration.file);
                check_calibration_options(cal, spec.calibration.file, options[i], file, line, tree);
                out.push_back(std::move(cal));
                break;
            }
        }
    }
    return out;
}

}  // namespace iamatree::pipeline

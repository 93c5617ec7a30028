#pragma once
// How a motion is loaded and analysed: ONE table of options shared by the command line
// (`analyze`/`calibrate` flags, app/descriptor_cli.cpp), the scene file (keys of [[tree]],
// [[performer]] and [[calibration_set]], read by read_motion_option_values) and the calibration
// file (each recorded value, checked against the scene's: pipeline/motion_options.h).
//
// One row per option: X(scene key, command-line flag, group, member, kind, help).
//   member: the field of pipeline::MotionOptions it sets (app::DescriptorCliOptions derives
//           from it), so the value types — and with them the closed vocabularies
//           (motion/units.h, descriptors/analysis.h) — are written once, beside their enums.
//   group:  Load     — how the file is read (a per-file fact: a calibration made with another
//                      value warns, since a calibration set may mix formats);
//           Analysis — what the descriptors mean (another value in the calibration: an error);
//           Guard    — what happens at the edges (gaps, length limit): not compared.
//   kind:   Choice (a closed vocabulary), File (a path, relative to the scene file in a
//           scene), NameOrFile (a built-in name, or a path when it ends in .toml), Positive
//           (a number > 0).
// This header includes nothing: scene/ reads only the keys and kinds (it knows neither
// motion/ nor descriptors/); pipeline/ and app/ bind the members.
#define IAT_MOTION_OPTIONS(X)                                                                   \
    X("units", "--units", Load, load.units, Choice,                                             \
      "Length unit of the file (default: from the file for C3D, inferred from the stature for " \
      "BVH)")                                                                                   \
    X("up_axis", "--up-axis", Load, load.up_axis, Choice,                                       \
      "Up axis of the file (default: BVH y, C3D as stored)")                                    \
    X("roles", "--roles", Load, load.roles_file, File,                                          \
      "BVH: TOML file overriding joint -> role (docs/MOTION.md)")                               \
    X("markerset", "--markerset", Load, load.markerset, NameOrFile,                             \
      "C3D marker set name or TOML file")                                                       \
    X("gaps", "--gaps", Guard, analysis.gaps, Choice, "NaN gaps: fail, or skip (NaN rows)")     \
    X("lowpass", "--lowpass", Analysis, lowpass_hz, Positive,                                   \
      "Zero-phase 4th-order Butterworth on positions at this cutoff (Hz); off by default")      \
    X("weights", "--weights", Analysis, analysis.weights, Choice,                               \
      "Joint weights: uniform or mass (de Leva segment masses)")                                \
    X("window", "--window", Analysis, analysis.window, Choice,                                  \
      "Sliding windows (trailing or centred)")                                                  \
    X("com", "--com", Analysis, analysis.com, Choice,                                           \
      "Centre of mass: body (de Leva, needs the body roles; default) or markers-mean (a "       \
      "partial model, chosen explicitly)")                                                      \
    X("max_duration_s", "--max-duration", Guard, analysis.max_duration_s, Positive,             \
      "Refuse motions longer than this many seconds, before analysing (default 3600)")

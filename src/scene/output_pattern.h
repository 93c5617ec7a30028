#pragma once
// Output path patterns with a frame token (docs/CLI.md):
//   output/happy.####.exr   a run of N '#' -> the frame zero-padded to N digits (Blender, Houdini)
//   output/happy.$F4.exr    $F -> the frame, $FN -> zero-padded to N digits (husk / Houdini)
//   output/happy.%04d.exr   printf style %d / %0Nd
// Negative frames keep their sign in front of the padding: -7 with #### -> -007 (Blender).
#include <string>

namespace iamatree::scene {

// True if `pattern` contains a frame token.
bool has_frame_token(const std::string& pattern);

// Replaces every frame token by `frame`.
std::string expand_output_pattern(const std::string& pattern, int frame);

// `pattern` with ".####" inserted before its extension if it has no frame token (for runs of
// more than one frame, as Blender appends ####): out/a.exr -> out/a.####.exr.
std::string with_frame_token(const std::string& pattern);

// Same path with another extension: a/b.0001.exr + ".png" -> a/b.0001.png.
std::string replace_extension(const std::string& path, const std::string& extension);

}  // namespace iamatree::scene

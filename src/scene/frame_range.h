#pragma once
// Frame-range expressions as render farms write them (docs/CLI.md "Frame ranges"):
//   12            one frame
//   1-100         inclusive range        1..40    the same, Blender's spelling
//   1-100x2       every 2nd frame        1-100:2  the same (Open Job Description, Slurm)
//   1-10y3        all but every 3rd (OpenCue inverse step): 2,3,5,6,8,9
//   1,5,10-20     lists, separated by commas and/or spaces
//   -8--5         negative frames
// Frames keep the order given; a frame listed twice is rendered once.
#include <string>
#include <vector>

namespace iamatree::scene {

// Expands `expression`; throws an input error naming `what` (e.g. "--frames") on bad syntax,
// an empty result, a step < 1, start > end, or more than `max_frames` frames.
std::vector<int> parse_frame_range(const std::string& expression,
                                   const std::string& what = "frames",
                                   std::size_t max_frames = 1000000);

// Canonical compact form: runs of consecutive frames as "a-b", steps as "a-bxN", joined by ",".
std::string format_frame_range(const std::vector<int>& frames);

}  // namespace iamatree::scene

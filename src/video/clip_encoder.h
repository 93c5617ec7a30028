#pragma once
// Frames -> a video clip through Debian's ffmpeg (docs/FARM.md "Clips"): raw
// display pixels are piped to `ffmpeg -f rawvideo -i -`, so frames need not follow ffmpeg's
// numbering rules and the EXR path has exactly the PNG's pixels. The clip is written under a
// temporary name, verified with ffprobe (frame count, pixel format) and only then renamed.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "image/display_frame.h"

namespace iamatree::video {

enum class Codec { H264, ProRes, ProRes4444 };
inline constexpr EnumName<Codec> kCodecNames[] = {
    {Codec::H264, "h264"}, {Codec::ProRes, "prores"}, {Codec::ProRes4444, "prores4444"}};
constexpr std::span<const EnumName<Codec>> enum_names(Codec) { return kCodecNames; }
bool codec_has_alpha(Codec codec);  // ProRes 4444 carries the EXR's coverage as alpha

struct ClipSettings {
    Codec codec = Codec::H264;
    double fps = 25.0;
    int crf = 18;  // H.264 only: 0 (lossless) .. 51; 18 is visually lossless
    int width = 0, height = 0;
};

// The ffmpeg/ffprobe executables, found on PATH; throws an input error (exit 2) naming what is
// missing and how to install it, so `clip` can fail before any work.
struct VideoTools {
    std::string ffmpeg, ffprobe;
};
VideoTools find_video_tools();

// The full ffmpeg argv (argv[0] = `ffmpeg`) reading raw frames of `settings` on stdin and
// writing `output`, whose container is named by `container` ("mp4" or "mov").
std::vector<std::string> ffmpeg_arguments(const std::string& ffmpeg, const ClipSettings& settings,
                                          const std::string& container, const std::string& output);

// What ffprobe says of a clip's first video stream.
struct ClipInfo {
    long long frames = 0;
    int width = 0, height = 0;
    std::string codec, pix_fmt, color_space, color_primaries, color_transfer, color_range;
};
ClipInfo probe_clip(const std::string& ffprobe, const std::string& path);

// Encodes frames 0..count-1 (frame(i) returns the i-th display frame, all of settings' size) to
// `output` (.mp4 or .mov). progress(encoded) follows ffmpeg's own progress report. On any failure
// (ffmpeg error, full disk, frame count not verified) nothing is left at `output` and an input
// error carries ffmpeg's message.
void encode_clip(const VideoTools& tools, const ClipSettings& settings, std::size_t count,
                 const std::function<image::DisplayFrame(std::size_t i)>& frame,
                 const std::string& output,
                 const std::function<void(long long encoded)>& progress = {});

}  // namespace iamatree::video

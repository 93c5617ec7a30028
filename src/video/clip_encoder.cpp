#include "video/clip_encoder.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "core/interrupt.h"
#include "video/subprocess.h"

namespace fs = std::filesystem;

namespace iamatree::video {

bool codec_has_alpha(Codec codec) { return codec == Codec::ProRes4444; }

VideoTools find_video_tools() {
    VideoTools t;
    for (auto [name, slot] : {std::pair{"ffmpeg", &t.ffmpeg}, std::pair{"ffprobe", &t.ffprobe}}) {
        auto found = find_on_path(name);
        if (!found)
            throw_input_error("", 0,
                              std::string(name) +
                                  " not found on PATH (iamatree clip encodes through Debian's "
                                  "ffmpeg: apt-get install ffmpeg)");
        *slot = *found;
    }
    return t;
}

std::vector<std::string> ffmpeg_arguments(const std::string& ffmpeg, const ClipSettings& s,
                                          const std::string& container, const std::string& output) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", s.fps);
    std::vector<std::string> a = {
        ffmpeg,         "-nostdin",
        "-hide_banner", "-loglevel",
        "error",        "-nostats",
        "-progress",
        "pipe:2",  // key=value progress blocks on stderr, parsed for the progress bar
        "-f",           "rawvideo",
        "-pix_fmt",     codec_has_alpha(s.codec) ? "rgba" : "rgb24",
        "-s",           std::to_string(s.width) + "x" + std::to_string(s.height),
        "-framerate",   rate,
        "-i",           "-"};
    // The pixels are sRGB-encoded display values; they are converted to Y'CbCr with the BT.709
    // matrix in TV range and tagged so (without out_color_matrix swscale would use BT.601 and
    // leave the stream untagged, and players would guess).
    // setparams stamps the frames themselves: from a rawvideo RGB input the encoder would
    // otherwise take the frames' "unknown" and ProRes would come out untagged.
    const std::string tags =
        ",setparams=color_primaries=bt709:color_trc=bt709:colorspace=bt709:range=tv";
    const std::string scale =
        "scale=trunc(iw/2)*2:trunc(ih/2)*2:out_color_matrix=bt709:out_range=tv";
    switch (s.codec) {
        case Codec::H264:
            a.insert(a.end(), {"-vf", scale + ",format=yuv420p" + tags, "-c:v", "libx264",
                               "-preset", "medium", "-crf", std::to_string(s.crf), "-profile:v",
                               "high", "-pix_fmt", "yuv420p"});
            break;
        case Codec::ProRes:  // ProRes 422 HQ, 10 bit
            a.insert(a.end(), {"-vf", scale + ",format=yuv422p10le" + tags, "-c:v", "prores_ks",
                               "-profile:v", "3", "-vendor", "apl0", "-pix_fmt", "yuv422p10le"});
            break;
        case Codec::ProRes4444:  // ProRes 4444 with alpha, 10 bit (no chroma subsampling)
            a.insert(a.end(),
                     {"-vf",
                      std::string("scale=out_color_matrix=bt709:out_range=tv,format=yuva444p10le") +
                          tags,
                      "-c:v", "prores_ks", "-profile:v", "4", "-vendor", "apl0", "-pix_fmt",
                      "yuva444p10le", "-alpha_bits", "16"});
            break;
    }
    a.insert(a.end(), {"-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709",
                       "-color_range", "tv", "-r", rate});
    if (container == "mp4") a.insert(a.end(), {"-movflags", "+faststart"});
    a.insert(a.end(), {"-f", container, "-y", output});
    return a;
}

ClipInfo probe_clip(const std::string& ffprobe, const std::string& path) {
    std::string out, err;
    const int rc = run_capture(
        {ffprobe, "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
         "stream=nb_read_frames,width,height,codec_name,pix_fmt,color_space,"
         "color_primaries,color_transfer,color_range",
         "-of", "json", path},
        out, err);
    if (rc != 0) throw_input_error(SourceLoc{path}, "ffprobe cannot read the clip: " + err);
    ClipInfo info;
    try {
        const auto j = nlohmann::json::parse(out);
        const auto& s = j.at("streams").at(0);
        auto str = [&](const char* k) { return s.contains(k) ? s[k].get<std::string>() : ""; };
        info.frames = std::stoll(str("nb_read_frames"));
        info.width = s.value("width", 0);
        info.height = s.value("height", 0);
        info.codec = str("codec_name");
        info.pix_fmt = str("pix_fmt");
        info.color_space = str("color_space");
        info.color_primaries = str("color_primaries");
        info.color_transfer = str("color_transfer");
        info.color_range = str("color_range");
    } catch (const std::exception& e) {
        throw_input_error(SourceLoc{path},
                          std::string("ffprobe gave no video stream: ") + e.what());
    }
    return info;
}

namespace {

// Beside the target (one filesystem, so the rename is atomic), unique per host, PID and random
// bytes, the container extension kept last.
fs::path temporary_name(const fs::path& target) {
    char host[256] = "host";
    ::gethostname(host, sizeof host - 1);
    std::random_device rd;
    char tag[16];
    std::snprintf(tag, sizeof tag, "%08x", rd());
    char name[512];
    std::snprintf(name, sizeof name, ".%s.tmp-%s-%ld-%s%s", target.stem().c_str(), host,
                  static_cast<long>(::getpid()), tag, target.extension().c_str());
    fs::path tmp = target;
    tmp.replace_filename(name);
    return tmp;
}

}  // namespace

void encode_clip(const VideoTools& tools, const ClipSettings& settings, std::size_t count,
                 const std::function<image::DisplayFrame(std::size_t)>& frame,
                 const std::string& output, const std::function<void(long long)>& progress) {
    const fs::path target(output);
    const std::string ext = target.extension().string();
    const std::string container = ext == ".mp4" ? "mp4" : "mov";
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const fs::path tmp = temporary_name(target);
    const ScopedTemporary guard(tmp.string());
    auto fail = [&](const std::string& why) {
        fs::remove(tmp, ec);
        throw_input_error(SourceLoc{output}, why);
    };

    std::mutex log_mutex;
    std::string log;
    std::atomic<long long> encoded{0};
    int status = 0;
    {
        Subprocess ff(ffmpeg_arguments(tools.ffmpeg, settings, container, tmp.string()),
                      [&](const std::string& line) {
                          if (line.rfind("frame=", 0) == 0) {
                              encoded = std::atoll(line.c_str() + 6);
                              if (progress) progress(encoded);
                          } else if (line.find('=') == std::string::npos ||
                                     line.find(' ') != std::string::npos) {
                              const std::lock_guard<std::mutex> lock(log_mutex);
                              if (log.size() < 4096) log += line + "\n";
                          }
                      });
        bool piped = true;
        try {
            // Decode frame i+1 while frame i goes down the pipe (ffmpeg encodes meanwhile).
            std::future<image::DisplayFrame> next = std::async(std::launch::async, frame, 0);
            for (std::size_t i = 0; i < count && piped; ++i) {
                const image::DisplayFrame f = next.get();
                if (i + 1 < count) next = std::async(std::launch::async, frame, i + 1);
                piped = ff.write_stdin(f.pixels.data(), f.pixels.size());
            }
        } catch (...) {  // an unreadable frame: stop ffmpeg, keep nothing
            ff.wait();
            fs::remove(tmp, ec);
            throw;
        }
        status = ff.wait();
        if (status != 0 || !piped)
            fail("ffmpeg failed (exit " + std::to_string(status) + ")" +
                 (log.empty() ? std::string()
                              : ": " + log.substr(0, log.find_last_not_of('\n') + 1)));
    }
    ClipInfo info;
    try {
        info = probe_clip(tools.ffprobe, tmp.string());
    } catch (const Error& e) {
        fail(e.message());
    }
    if (info.frames != static_cast<long long>(count))
        fail("the encoded clip has " + std::to_string(info.frames) + " frames, expected " +
             std::to_string(count) + " (not kept)");
    // Durable before it becomes visible: a crash after the rename must not leave a torn clip.
    if (const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
        const bool synced = ::fsync(fd) == 0;
        ::close(fd);
        if (!synced) fail(std::string("cannot flush the clip to disk: ") + std::strerror(errno));
    }
    fs::rename(tmp, target, ec);
    if (ec) fail("cannot rename the finished clip into place: " + ec.message());
}

}  // namespace iamatree::video

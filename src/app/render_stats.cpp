#include "app/render_stats.h"

#include <sys/resource.h>

#include "app/render_chunk.h"
#include "core/atomic_file.h"
#include "scene/frame_range.h"

namespace iamatree::app {

namespace {
double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}
}  // namespace

RunStats::RunStats(std::string path, const RenderPlan& plan, const nlohmann::json& renderer,
                   const std::string& software, const std::string& command_line,
                   std::chrono::steady_clock::time_point start)
    : m_path(expand_slurm_tokens(path, plan.chunk_index)), m_start(start) {
    const scene::Scene& scene = plan.scene;
    m_json = {
        {"software", software},
        {"command_line", command_line},
        {"scene", scene.file},
        {"scene_hash", scene.hash},
        {"seed", scene.render.seed},
        {"lock_seed", scene.render.lock_seed},
        {"threads", scene.render.threads},
        {"spp", scene.render.spp},
        {"resolution", {scene.render.width, scene.render.height}},
        {"frames_requested", scene::format_frame_range(plan.frames)},
        {"time_s", {{"load", plan.load_s}, {"simulate", plan.simulate_s}}},
        {"frames", nlohmann::json::array()},
    };
    if (plan.chunk_index)
        m_json["chunk"] = {{"index", *plan.chunk_index}, {"size", plan.frames.size()}};
    m_json.update(renderer);  // renderer name, Embree config or GL strings
}

double RunStats::elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void RunStats::add_frame(const FrameResult& f) {
    nlohmann::json frame = {{"frame", f.frame},   {"exr", f.outputs.exr}, {"png", f.outputs.png},
                            {"leaves", f.leaves}, {"write_s", f.write_s}, {"frame_s", f.frame_s}};
    frame.update(f.render.stats);  // the renderer's own per-frame statistics
    m_json["frames"].push_back(frame);
    ++m_rendered;
}

void RunStats::save() {
    if (m_path.empty()) return;
    m_json["peak_rss_mb"] = peak_rss_mb();
    m_json["time_s"]["total"] = elapsed_s();
    write_file_atomically(m_path, m_json.dump(2) + "\n");
}

}  // namespace iamatree::app

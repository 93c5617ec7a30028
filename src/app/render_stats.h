#pragma once
// `iamatree render`, step 3 of 3: the run's statistics (--stats-json), rewritten atomically
// after every frame so a killed run still leaves what it measured.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "app/render_frame.h"
#include "app/render_plan.h"

namespace iamatree::app {

class RunStats {
public:
    // `renderer` = FrameRenderer::describe(): the renderer's run-level facts, merged in.
    RunStats(std::string path, const RenderPlan& plan, const nlohmann::json& renderer,
             const std::string& software, const std::string& command_line,
             std::chrono::steady_clock::time_point start);
    void add_frame(const FrameResult& frame);
    void add_skipped() { ++m_skipped; }
    int rendered() const { return m_rendered; }
    int skipped() const { return m_skipped; }
    double elapsed_s() const;
    void save();  // no-op without a path

private:
    std::string m_path;
    nlohmann::json m_json;
    std::chrono::steady_clock::time_point m_start;
    int m_rendered = 0, m_skipped = 0;
};

}  // namespace iamatree::app

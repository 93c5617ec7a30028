#include "study/make_study.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "study/design.h"
#include "study/embedded_page.h"
#include "study/process.h"
#include "study/study_file.h"

namespace iamatree::study {
namespace fs = std::filesystem;

void write_page(const fs::path& dir) {
    for (const EmbeddedPageFile& f : embedded_page_files())
        write_file_atomically(dir / f.name, f.contents);
}

namespace {

// What one stimulus is rendered from: the scene and the -D overrides that put the emotion's
// motion into it.
struct RenderJob {
    fs::path scene;
    std::vector<std::string> defines;
};

std::string toml_string(const fs::path& p) {
    std::string s = "\"";
    for (char c : p.string())
        s += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return s + "\"";
}

RenderJob job_for(const Study& study, const MotionSpec& m, const ConditionSpec& c) {
    RenderJob job;
    if (c.name == "character") {
        // The condition's scene draws the capture named by performer[0].motion, alone (a tree
        // the scene may also hold is dropped: render.subjects).
        job.scene = c.scene;
        job.defines.push_back("performer[0].motion=" + toml_string(m.motion));
        job.defines.push_back("render.subjects=\"performers\"");
    } else if (!m.scene.empty()) {
        job.scene = c.scene.empty() ? m.scene : c.scene;
    } else {
        job.scene = c.scene.empty() ? study.render.base_scene : c.scene;
        job.defines.push_back("tree[0].motion=" + toml_string(m.motion));
        if (!study.render.calibration.empty())
            job.defines.push_back("tree[0].calibration=" + toml_string(study.render.calibration));
    }
    job.defines.push_back("render.fps=" + std::to_string(study.render.fps));
    return job;
}

std::vector<std::string> render_args(const std::string& self, const RenderJob& job,
                                     const ConditionSpec& c, const Study& study,
                                     const std::string& frames) {
    std::vector<std::string> args = {
        self,
        "render",
        job.scene.string(),
        "--renderer",
        c.renderer,
        "--frames",
        frames,
        "--res",
        std::to_string(study.render.width) + "x" + std::to_string(study.render.height),
        "--seed",
        std::to_string(study.seed)};
    if (c.renderer == "path")
        args.insert(args.end(), {"--spp", std::to_string(study.render.spp), "--lock-seed"});
    for (const std::string& d : job.defines) args.insert(args.end(), {"-D", d});
    return args;
}

// The subcommands a real render needs come from other work (issues #12, #13); say which one is
// missing instead of failing half-way through the stimuli.
void check_capabilities(const std::string& self, const Study& study, const Design& design) {
    // `clip --help` on a build without `clip` prints the main help and exits 0, so look for the
    // subcommand's own usage line.
    std::string help;
    if (run_process_output({self, "clip", "--help"}, help) != 0 ||
        help.find("iamatree clip") == std::string::npos)
        throw_input_error("", 0,
                          "this iamatree has no 'clip' command (ffmpeg encoding of frames, issue "
                          "#13), so 'study make' cannot encode the stimuli; use --no-render to "
                          "write the design and page without clips");
    if (run_process({"ffmpeg", "-version"}, true) != 0)
        throw_input_error("", 0, "'study make' needs ffmpeg on PATH (Debian package ffmpeg)");
    for (const ConditionSpec& c : study.conditions) {
        const MotionSpec& m = study.motions.front();
        const Stimulus& first = design.stimuli.front();
        std::vector<std::string> args =
            render_args(self, job_for(study, m, c), c, study,
                        std::to_string(first.first_frame) + "-" + std::to_string(first.last_frame));
        args.push_back("--list-frames");
        if (run_process(args, true) != 0)
            throw_input_error(
                study.file.string(), 0,
                "condition '" + c.name + "': 'iamatree render --renderer " + c.renderer +
                    "' refuses this scene (" + job_for(study, m, c).scene.string() +
                    ") or this build has no --renderer option (issue #12)" +
                    (c.name == "character" ? " or no [[performer]] section (issue #12)"
                                           : std::string()) +
                    "; run that command with --list-frames to see why, or use "
                    "--no-render");
    }
}

// Once participants have answered, the stimuli's meaning and the orders are fixed: a changed
// study file would silently re-label the answers already stored.
void check_answers_still_fit(const fs::path& dir, const Design& next) {
    std::error_code ec;
    const fs::path answers = dir / "answers.jsonl";
    if (!fs::is_regular_file(answers, ec) || fs::file_size(answers, ec) == 0) return;
    const Design previous = load_design(dir);
    bool same = previous.orders == next.orders && previous.stimuli.size() == next.stimuli.size();
    for (std::size_t i = 0; same && i < next.stimuli.size(); ++i) {
        const Stimulus &a = previous.stimuli[i], &b = next.stimuli[i];
        same = a.id == b.id && a.emotion == b.emotion && a.chunk == b.chunk &&
               a.condition == b.condition;
    }
    same = same && previous.likert.size() == next.likert.size() &&
           previous.adjectives == next.adjectives;
    for (std::size_t i = 0; same && i < next.likert.size(); ++i)
        same = previous.likert[i].id == next.likert[i].id &&
               previous.likert[i].min == next.likert[i].min &&
               previous.likert[i].max == next.likert[i].max;
    if (!same)
        throw_input_error(answers.string(), 0,
                          "this folder already holds answers, and the study file now gives other "
                          "stimuli, orders or rating items; make the new design in a new folder");
}

bool clip_current(const fs::path& clip, const fs::path& hash_file, const std::string& hash) {
    std::error_code ec;
    if (!fs::is_regular_file(clip, ec) || fs::file_size(clip, ec) == 0) return false;
    if (!fs::is_regular_file(hash_file, ec)) return false;
    return read_file(hash_file) == hash + "\n";
}

}  // namespace

MakeSummary make_study(const MakeOptions& options) {
    const Study study = load_study(options.study_file);
    Design design = make_design(study, options.version);
    const fs::path dir = fs::absolute(options.out_dir);
    MakeSummary summary;
    summary.stimuli = static_cast<int>(design.stimuli.size());
    summary.order_design = design.order_design;
    const std::string self = self_executable();
    check_answers_still_fit(dir, design);  // before writing anything
    if (!options.no_render) check_capabilities(self, study, design);
    fs::create_directories(dir / "clips");

    if (!options.no_render) {
        for (const Stimulus& s : design.stimuli) {
            const MotionSpec& m =
                *std::find_if(study.motions.begin(), study.motions.end(),
                              [&](const MotionSpec& x) { return x.emotion == s.emotion; });
            const ConditionSpec& c =
                *std::find_if(study.conditions.begin(), study.conditions.end(),
                              [&](const ConditionSpec& x) { return x.name == s.condition; });
            const fs::path clip = dir / s.file;
            const fs::path hash_file = dir / "clips" / (s.id + ".hash");
            if (clip_current(clip, hash_file, s.hash)) {
                ++summary.reused;
                inform("study make: " + s.id + " (" + s.emotion + ", " + s.chunk + ", " +
                       s.condition + ") is current, kept");
                continue;
            }
            inform("study make: rendering " + s.id + " (" + s.emotion + ", " + s.chunk + ", " +
                   s.condition + ")");
            const std::string frames =
                std::to_string(s.first_frame) + "-" + std::to_string(s.last_frame);
            // EXR + PNG per frame (PNG-only jobs cannot --skip-existing); a killed make
            // resumes from the frames already written.
            const fs::path frame_dir = dir / "frames" / s.id;
            std::vector<std::string> render =
                render_args(self, job_for(study, m, c), c, study, frames);
            render.insert(render.end(), {"-o", (frame_dir / "f.####.exr").string(),
                                         "--skip-existing", "--progress", "lines"});
            if (options.threads > 0)
                render.insert(render.end(), {"--threads", std::to_string(options.threads)});
            if (const int rc = run_process(render); rc != 0)
                throw_internal_error("rendering " + s.id +
                                     " failed (iamatree render "
                                     "exit " +
                                     std::to_string(rc) + ")");
            fs::remove(hash_file);  // the old hash must not survive a failed encode
            const std::vector<std::string> encode = {
                self,          "clip",  (frame_dir / "f.####.png").string(),
                "--frames",    frames,  "-o",
                clip.string(), "--fps", std::to_string(study.render.fps),
                "--codec",     "h264"};
            if (const int rc = run_process(encode); rc != 0)
                throw_internal_error("encoding " + s.id + " failed (iamatree clip exit " +
                                     std::to_string(rc) + ")");
            write_file_atomically(hash_file, s.hash + "\n");
            ++summary.rendered;
        }
        design.clips_rendered = true;
    }

    write_file_atomically(dir / "manifest.json", manifest_json(design).dump(2) + "\n");
    write_file_atomically(dir / "orders.json", orders_json(design).dump(2) + "\n");
    write_file_atomically(dir / "study.json", public_json(design).dump(2) + "\n");
    write_page(dir);
    return summary;
}

}  // namespace iamatree::study

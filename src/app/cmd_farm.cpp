// `iamatree farm slurm SCENE --frames RANGE --chunk-size N -o PATTERN [--submit]`: writes a
// self-contained Slurm job set (simulate once -> render array -> check + clip) into a job
// directory, and with --submit submits it. The scripts: app/farm_slurm.cpp; docs/FARM.md.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/farm_slurm.h"
#include "app/render_common.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"
#include "scene/scene.h"
#include "video/subprocess.h"

namespace fs = std::filesystem;

namespace iamatree::app {
namespace {

struct FarmOptions {
    std::string scene, frames, output, partition, time, mem, job_dir, clip;
    int chunk_size = 0, cpus_per_task = 1;
    bool submit = false;
    std::vector<std::string> defines;
};

std::string self_executable() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
        throw_internal_error("cannot find the iamatree binary (/proc/self/exe): " + ec.message());
    return p.string();
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

int run_farm_slurm(const FarmOptions& o, bool with_check) {
    // The scene is read here with the same overrides the tasks get, so a bad scene, pattern or
    // range fails now rather than on the cluster.
    std::vector<std::string> defines = o.defines;
    defines.push_back("output=" + toml_quote(o.output));
    const scene::Scene scene = scene::load_scene(o.scene, defines);
    const std::string range = o.frames.empty() ? scene.render.frames : o.frames;
    if (range.empty())
        throw_input_error(SourceLoc{o.scene}, "no frames: pass --frames (e.g. 0-749)");
    const std::vector<int> frames = scene::parse_frame_range(range, "--frames");
    if (fs::path(scene.output).extension() != ".exr")
        throw_input_error("", 0,
                          "-o '" + o.output + "': the farm renders EXR frames (expected .exr)");
    if (o.submit && !video::find_on_path("sbatch"))
        throw_input_error("", 0, "--submit: sbatch not found on PATH (is Slurm installed here?)");

    SlurmJobSpec spec;
    spec.iamatree = self_executable();
    spec.scene = absolute(o.scene);
    spec.frames = scene::format_frame_range(frames);
    spec.frame_count = static_cast<int>(frames.size());
    spec.chunk_size = o.chunk_size;
    spec.pattern = scene::has_frame_token(scene.output) || frames.size() == 1
                       ? scene.output
                       : scene::with_frame_token(scene.output);
    spec.job_dir =
        absolute(o.job_dir.empty() ? "farm/" + fs::path(o.scene).stem().string() : o.job_dir);
    spec.clip = o.clip.empty() ? spec.job_dir + "/clip.mp4" : absolute(o.clip);
    spec.fps = scene.render.fps;
    spec.defines = o.defines;
    spec.partition = o.partition;
    spec.time = o.time;
    spec.mem = o.mem;
    spec.cpus_per_task = o.cpus_per_task;
    spec.with_check = with_check;

    std::error_code ec;
    for (const char* sub : {"logs", "stats"}) fs::create_directories(spec.job_dir + "/" + sub, ec);
    for (const auto& [name, text] : slurm_job_set(spec)) {
        const fs::path file = fs::path(spec.job_dir) / name;
        write_file_atomically(file, text);
        if (name != "README.txt")
            fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec,
                            fs::perm_options::add, ec);
    }
    std::printf("Wrote: '%s' (%d frame(s) in %zu chunk(s) of %d)\n", spec.job_dir.c_str(),
                spec.frame_count, (frames.size() + o.chunk_size - 1) / o.chunk_size, o.chunk_size);
    std::fflush(stdout);
    if (!o.submit) return 0;

    std::string out, err;
    const int rc = video::run_capture({"/bin/bash", spec.job_dir + "/submit.sh"}, out, err);
    if (rc != 0)
        throw_input_error(SourceLoc{spec.job_dir + "/submit.sh"},
                          "submission failed (exit " + std::to_string(rc) + "): " + err);
    std::printf("Submitted: %s", out.c_str());
    std::fflush(stdout);
    return 0;
}

}  // namespace

void add_farm_command(CLI::App& app, int& exit_code) {
    CLI::App* farm = app.add_subcommand("farm", "Make (and submit) render-farm job sets");
    farm->require_subcommand(1);
    auto o = std::make_shared<FarmOptions>();
    CLI::App* sub = farm->add_subcommand(
        "slurm", "Slurm job set: simulate once, an sbatch array of render chunks, check + clip");
    sub->add_option("scene", o->scene, "Scene file (TOML)")->required();
    sub->add_option("-f,--frames", o->frames, "Frames (default: the scene's render.frames)");
    sub->add_option("--chunk-size", o->chunk_size, "Frames per array task")
        ->required()
        ->check(CLI::Range(1, 1000000));
    sub->add_option("-o,--output", o->output, "Output pattern on the shared filesystem (.exr)")
        ->required();
    sub->add_option("--partition", o->partition, "sbatch --partition (default: the cluster's)");
    sub->add_option("--time", o->time, "sbatch --time per task, e.g. 02:00:00");
    sub->add_option("--cpus-per-task", o->cpus_per_task, "CPUs (= render threads) per task")
        ->check(CLI::Range(1, 4096));
    sub->add_option("--mem", o->mem, "sbatch --mem per task, e.g. 8G");
    sub->add_option("--job-dir", o->job_dir, "Where the scripts go (default farm/<scene stem>)");
    sub->add_option("--clip", o->clip, "The clip assembled at the end (default JOBDIR/clip.mp4)");
    sub->add_option("-D,--define", o->defines, "Scene override passed to every job (repeatable)")
        ->allow_extra_args(false);
    sub->add_flag("--submit", o->submit, "Submit with sbatch and print the job ids");
    // `check` verifies frames before the clip; older binaries without it go straight to clip.
    sub->callback([o, &app, &exit_code] {
        const bool has_check =
            !app.get_subcommands([](CLI::App* c) { return c->get_name() == "check"; }).empty();
        exit_code = run_farm_slurm(*o, has_check);
    });
}

}  // namespace iamatree::app

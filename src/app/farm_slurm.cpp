#include "app/farm_slurm.h"

#include <cstdio>

#include "app/render_chunk.h"

namespace iamatree::app {
namespace {

std::string sbatch_header(const SlurmJobSpec& s, const std::string& name, int cpus) {
    std::string h = "#SBATCH --job-name=" + name + "\n";
    h += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
    if (!s.partition.empty()) h += "#SBATCH --partition=" + s.partition + "\n";
    if (!s.time.empty()) h += "#SBATCH --time=" + s.time + "\n";
    if (!s.mem.empty()) h += "#SBATCH --mem=" + s.mem + "\n";
    return h;
}

std::string defines_args(const SlurmJobSpec& s) {
    std::string a;
    for (const std::string& d : s.defines) a += " -D " + shell_quote(d);
    return a;
}

std::string preamble(const SlurmJobSpec& s) {
    return "set -euo pipefail\n"
           "# The binary this job set was made with; set IAMATREE to use another one (e.g. the\n"
           "# cluster's module) — it must be the same version, or frames will not be identical.\n"
           "IAMATREE=\"${IAMATREE:-" +
           s.iamatree + "}\"\n";
}

}  // namespace

std::string shell_quote(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::vector<std::pair<std::string, std::string>> slurm_job_set(const SlurmJobSpec& s) {
    const std::string dir = s.job_dir;
    const std::string cache = dir + "/scene.cache";
    const int tasks = chunk_count(static_cast<std::size_t>(s.frame_count), s.chunk_size);
    const std::string q_scene = shell_quote(s.scene), q_pattern = shell_quote(s.pattern),
                      q_frames = shell_quote(s.frames);
    char fps[32];
    std::snprintf(fps, sizeof fps, "%.9g", s.fps);

    std::string simulate =
        "#!/bin/bash\n"
        "# iamatree job set, step 1 of 3: simulate the scene once (descriptors, mapping, springs)\n"
        "# and write the state cache onto the shared filesystem, so every render task reads the\n"
        "# same animation and frames do not depend on how the range is split.\n" +
        sbatch_header(s, "iat-simulate", 1) + "#SBATCH --output=" + dir +
        "/logs/simulate_%j.log\n" + preamble(s) +
        "# exec: SIGTERM from Slurm reaches iamatree itself (exit 143, no partial cache).\n"
        "exec \"$IAMATREE\" simulate " +
        q_scene + " -o " + shell_quote(cache) + " --fps " + fps + defines_args(s) + "\n";

    std::string render =
        "#!/bin/bash\n"
        "# iamatree job set, step 2 of 3: " +
        std::to_string(tasks) + " array task(s), each rendering one chunk of " +
        std::to_string(s.chunk_size) +
        " consecutive frame(s)\n"
        "# of " +
        s.frames + " (" + std::to_string(s.frame_count) +
        " frames). Task I renders chunk I (iamatree reads SLURM_ARRAY_TASK_ID) with\n"
        "# SLURM_CPUS_PER_TASK threads. Submitted by submit.sh with --dependency=afterok on the\n"
        "# simulation.\n"
        "#\n"
        "# Pre-emption, scancel and the time limit send SIGTERM: iamatree stops at once, removes "
        "its\n"
        "# temporaries and exits 143, so no torn frame is ever at a final path. --requeue puts a\n"
        "# pre-empted task back in the queue; --skip-existing then keeps every finished frame and\n"
        "# renders only the rest. Logs are appended across requeues.\n"
        "#SBATCH --array=0-" +
        std::to_string(tasks - 1) + "\n" + sbatch_header(s, "iat-render", s.cpus_per_task) +
        "#SBATCH --requeue\n"
        "#SBATCH --open-mode=append\n"
        "#SBATCH --output=" +
        dir + "/logs/render_%A_%a.log\n" + preamble(s) + "exec \"$IAMATREE\" render " + q_scene +
        " --cache " + shell_quote(cache) + " --frames " + q_frames + " --chunk-size " +
        std::to_string(s.chunk_size) + " -o " + q_pattern +
        " --skip-existing --progress lines --stats-json " + shell_quote(dir + "/stats/%A_%a.json") +
        defines_args(s) + "\n";

    std::string assemble =
        "#!/bin/bash\n"
        "# iamatree job set, step 3 of 3: once every render task succeeded (afterok on the "
        "array),\n"
        "# verify the frames and encode the clip (H.264, BT.709; written under a temporary name,\n"
        "# renamed after ffprobe has counted its frames).\n" +
        sbatch_header(s, "iat-assemble", s.cpus_per_task) + "#SBATCH --output=" + dir +
        "/logs/assemble_%j.log\n" + preamble(s) +
        (s.with_check ? "# Every frame present, whole and rendered from this scene, or stop here.\n"
                        "\"$IAMATREE\" check " +
                            q_pattern + " --frames " + q_frames + " --scene " + q_scene + "\n"
                      : std::string()) +
        "exec \"$IAMATREE\" clip " + q_pattern + " --frames " + q_frames + " --scene " + q_scene +
        " --fps " + fps + " -o " + shell_quote(s.clip) + " --progress lines\n";

    std::string submit =
        "#!/bin/bash\n"
        "# Submits the job set: simulate -> render array (afterok) -> assemble (afterok on the\n"
        "# whole array). Prints the job ids as 'simulate=ID render=ID assemble=ID'.\n"
        "# Run it again to resume after a failure or a cancelled task: the simulation is skipped\n"
        "# when scene.cache exists (delete it after changing the scene), and render tasks skip\n"
        "# every frame already rendered, so only the missing ones are redone.\n"
        "set -euo pipefail\n"
        "cd " +
        shell_quote(dir) +
        "\n"
        "mkdir -p logs stats\n"
        "dependency=()\n"
        "if [ -s scene.cache ]; then\n"
        "  sim=skipped\n"
        "else\n"
        "  sim=$(sbatch --parsable simulate.sbatch)\n"
        "  sim=${sim%%;*}\n"
        "  dependency=(--dependency=afterok:$sim)\n"
        "fi\n"
        "render=$(sbatch --parsable \"${dependency[@]}\" render.sbatch)\n"
        "render=${render%%;*}\n"
        "# --kill-on-invalid-dep: if a render task fails, the assemble job is cancelled instead "
        "of\n"
        "# waiting forever; fix the cause and run submit.sh again.\n"
        "assemble=$(sbatch --parsable --dependency=afterok:$render --kill-on-invalid-dep=yes "
        "assemble.sbatch)\n"
        "assemble=${assemble%%;*}\n"
        "echo \"simulate=$sim render=$render assemble=$assemble\"\n";

    std::string readme =
        "iamatree Slurm job set (made by `iamatree farm slurm`; docs/FARM.md)\n\n"
        "  scene    " +
        s.scene + "\n  frames   " + s.frames + " (" + std::to_string(s.frame_count) + " frames, " +
        std::to_string(tasks) + " chunk(s) of " + std::to_string(s.chunk_size) + ")\n  output   " +
        s.pattern + "\n  clip     " + s.clip +
        "\n\nAssumes a filesystem shared by the submit host and the nodes at these absolute "
        "paths,\n"
        "and iamatree at " +
        s.iamatree +
        " on every node (or IAMATREE=... in the environment\n"
        "sbatch exports). Submit with ./submit.sh; watch with squeue -u $USER; logs in logs/,\n"
        "per-task statistics in stats/<array job>_<task>.json.\n";

    return {{"simulate.sbatch", simulate},
            {"render.sbatch", render},
            {"assemble.sbatch", assemble},
            {"submit.sh", submit},
            {"README.txt", readme}};
}

}  // namespace iamatree::app

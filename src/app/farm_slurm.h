#pragma once
// The Slurm job set of `iamatree farm slurm` (docs/FARM.md): plain, commented sbatch scripts
// that run on any cluster with a shared filesystem, written into one job directory.
#include <string>
#include <utility>
#include <vector>

namespace iamatree::app {

struct SlurmJobSpec {
    std::string iamatree;  // absolute path of the binary
    std::string scene;     // absolute
    std::string frames;    // canonical range
    int frame_count = 0;   // frames in the range
    int chunk_size = 1;
    std::string pattern;               // absolute output pattern with a frame token
    std::string job_dir;               // absolute
    std::string clip;                  // absolute
    double fps = 25.0;                 // the scene's render.fps (simulate must use the same)
    std::vector<std::string> defines;  // -D overrides, passed to simulate and render
    std::string partition, time, mem;  // empty = the cluster's defaults
    int cpus_per_task = 1;
    bool with_check = true;  // run `iamatree check` before the clip
};

// File name -> contents: simulate.sbatch, render.sbatch, assemble.sbatch, submit.sh, README.txt.
std::vector<std::pair<std::string, std::string>> slurm_job_set(const SlurmJobSpec& spec);

// 'text' quoted for bash (single quotes; a ' inside becomes '\'').
std::string shell_quote(const std::string& text);

}  // namespace iamatree::app

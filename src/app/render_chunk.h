#pragma once
// Splitting a frame list over farm tasks (docs/FARM.md "Chunks"), and naming per-task files.
#include <optional>
#include <string>
#include <vector>

namespace iamatree::app {

// Number of chunks of `chunk_size` consecutive frames: ceil(frames / chunk_size). A farm submits
// exactly this many tasks (array indices 0 .. count-1).
int chunk_count(std::size_t frames, int chunk_size);

// The chunk index: `index` if given, else SLURM_ARRAY_TASK_ID. Throws an input error if neither
// is set or the value is not a non-negative integer.
int resolve_chunk_index(std::optional<int> index);

// The `index`-th run of `chunk_size` consecutive entries of `frames` (the last chunk may be
// shorter). An index past the end is an input error naming the chunk count: a task the farm
// should not have submitted is a misconfigured job, not a silent success.
std::vector<int> select_chunk(const std::vector<int>& frames, int chunk_size, int index);

// Expands Slurm's filename tokens in `pattern` (sbatch --output style): %A array job id, %a array
// task id, %j job id, %% a literal %. Outside Slurm, %A and %j become "local" and %a the chunk
// index if there is one (else 0), so one pattern serves farm and workstation.
std::string expand_slurm_tokens(const std::string& pattern, std::optional<int> chunk_index = {});

}  // namespace iamatree::app

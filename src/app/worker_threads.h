#pragma once
// How many threads a render should use when --threads is not given (docs/FARM.md "Threads"):
//   1. SLURM_CPUS_PER_TASK, when set (the CPUs Slurm granted this task);
//   2. else the CPUs this process may really use: the cgroup CPU quota (v2 cpu.max, v1
//      cpu.cfs_quota_us / cpu.cfs_period_us; containers, Kubernetes limits), rounded up, and the
//      sched_getaffinity mask (taskset, cpusets), whichever is smaller;
//   3. else the core count (std::thread::hardware_concurrency); source "cores" means nothing
//      limits the process, and render then keeps the scene's render.threads.
// Threads never change pixels (the renderer is deterministic per tile), only speed.
#include <optional>
#include <string>

namespace iamatree::app {

struct WorkerThreads {
    int count = 1;
    std::string source;  // "SLURM_CPUS_PER_TASK", "cgroup cpu.max", "affinity mask", "cores"
};

WorkerThreads default_worker_threads();

// Pieces, for tests: the cgroup quota in CPUs (rounded up) from the files under `cgroup_root`
// (normally /sys/fs/cgroup), or nullopt when there is no quota.
std::optional<int> cgroup_cpu_quota(const std::string& cgroup_root);
std::optional<int> affinity_cpu_count();

}  // namespace iamatree::app

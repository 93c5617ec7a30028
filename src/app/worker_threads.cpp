#include "app/worker_threads.h"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace iamatree::app {
namespace {

std::optional<int> positive_int(const char* text) {
    if (!text || !*text) return std::nullopt;
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (*end != '\0' || v <= 0 || v > 65536) return std::nullopt;
    return static_cast<int>(v);
}

std::optional<int> quota_cpus(double quota, double period) {
    if (quota <= 0 || period <= 0) return std::nullopt;
    return std::max(1, static_cast<int>(std::ceil(quota / period)));
}

}  // namespace

std::optional<int> cgroup_cpu_quota(const std::string& root) {
    // cgroup v2: "max 100000" (no quota) or "200000 100000" (2 CPUs) in the process's cgroup;
    // inside a container that is the root of the cgroup namespace.
    if (std::ifstream v2(root + "/cpu.max"); v2) {
        std::string quota;
        double period = 0;
        if (v2 >> quota >> period) {
            if (quota == "max") return std::nullopt;
            return quota_cpus(std::atof(quota.c_str()), period);
        }
        return std::nullopt;
    }
    // cgroup v1: quota -1 means none.
    for (const std::string dir : {"/cpu", "/cpu,cpuacct", "/cpuacct,cpu"}) {
        std::ifstream q(root + dir + "/cpu.cfs_quota_us"), p(root + dir + "/cpu.cfs_period_us");
        double quota = 0, period = 0;
        if (q >> quota && p >> period) return quota_cpus(quota, period);
    }
    return std::nullopt;
}

std::optional<int> affinity_cpu_count() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) return std::nullopt;
    const int n = CPU_COUNT(&set);
    return n > 0 ? std::optional<int>(n) : std::nullopt;
}

WorkerThreads default_worker_threads() {
    if (auto slurm = positive_int(std::getenv("SLURM_CPUS_PER_TASK")))
        return {*slurm, "SLURM_CPUS_PER_TASK"};
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int affinity = affinity_cpu_count().value_or(cores);
    const auto quota = cgroup_cpu_quota("/sys/fs/cgroup");
    // Only a real limit counts: an unconstrained process keeps the scene's render.threads.
    if (quota && *quota < std::min(affinity, cores)) return {*quota, "cgroup CPU quota"};
    if (affinity < cores) return {affinity, "affinity mask"};
    return {cores, "cores"};
}

}  // namespace iamatree::app

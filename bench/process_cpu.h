#pragma once
// CPU seconds (user + system) of the whole process, all threads: the comparable figure on a
// shared machine where wall times swing with others' jobs (docs/PERFORMANCE.md).
#include <sys/resource.h>

namespace iamatree::bench {

inline double process_cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace iamatree::bench

#pragma once
// Running this same binary as a child process (`compare` renders each condition with
// `iamatree render`, so a condition is exactly what a user's render command produces).
#include <string>
#include <vector>

namespace iamatree::app {

struct ChildResult {
    int exit_code = -1;  // -1 when the child was killed by a signal
    int signal = 0;
    std::string out;  // the child's stdout when captured
};

// Runs /proc/self/exe with `args` (argv[1..]), stdin from /dev/null. The child's stdout is
// captured when `capture_stdout`, else sent to our stderr (so our stdout stays machine-readable);
// its stderr is ours. Throws an internal error if the process cannot be started.
ChildResult run_self(const std::vector<std::string>& args, bool capture_stdout);

}  // namespace iamatree::app

#pragma once
// Running a helper program (this binary's own subcommands, gnuplot) and waiting for it.
#include <string>
#include <vector>

namespace iamatree::study {

// Runs argv[0] (looked up on PATH when it has no '/') with argv; stdin is /dev/null; stdout
// and stderr are inherited, or sent to /dev/null when `quiet`. Returns the exit status, or
// 128 + signal when it was killed, or -1 when it could not be started.
int run_process(const std::vector<std::string>& argv, bool quiet = false);

// Runs like run_process (stderr to /dev/null) and returns the exit status; `out` gets stdout.
int run_process_output(const std::vector<std::string>& argv, std::string& out);

// The path of the running executable (/proc/self/exe resolved), for running our own
// subcommands as subprocesses.
std::string self_executable();

}  // namespace iamatree::study

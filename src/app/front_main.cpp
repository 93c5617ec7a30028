// iamatree: the command users run. It starts without the image and render stack (no
// OpenImageIO, Embree or TBB: a few ms and a few MB instead of ~0.2 s and ~130 MB), runs the
// commands that need none of it (`--version`, info, synth, color) itself,
// and replaces itself (execv: same pid, stdio, signals and exit status) with iamatree-render,
// installed beside it, for every other command line — help, usage errors and unknown options
// included, so those behave exactly as the full binary's (docs/ARCHITECTURE.md "Two
// executables, one command").
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/cli_app.h"

namespace {

// True when argv is `[global flags] --version` or `[global flags] COMMAND …` with COMMAND
// one of the front commands; anything else (no command, --help, a combined or unknown flag)
// goes to the full binary, which answers it as it always has.
bool runs_here(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "-q" || a == "--quiet" || a == "-v" || a == "--verbose") continue;
        return a == "--version" || iamatree::app::is_front_command(a);
    }
    return false;
}

// iamatree-render beside this executable (/proc/self/exe resolved, so a symlink to iamatree
// on PATH still finds it).
std::string full_binary() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return "iamatree-render";
    return (self.parent_path() / "iamatree-render").string();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace iamatree;
    if (!runs_here(argc, argv)) {
        const std::string full = full_binary();
        execv(full.c_str(), argv);
        std::fprintf(stderr,
                     "iamatree: error: %s: cannot run it (%s); the render and image commands "
                     "live in that binary, installed beside iamatree (reinstall both)\n",
                     full.c_str(), std::strerror(errno));
        return 1;
    }
    CLI::App app;
    app::configure_app(app);
    int exit_code = 0;
    app::add_front_commands(app, exit_code);
    return app::run_app(app, argc, argv, exit_code);
}

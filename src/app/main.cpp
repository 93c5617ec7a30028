// iamatree: motion capture -> expressive descriptors -> mass-spring tree -> path-traced frames.
// main only parses, dispatches, and turns exceptions into one message and an exit status:
// 0 success, 2 bad input or usage, 1 internal failure; 143/130 on SIGTERM/SIGINT
// (core/interrupt.h, docs/FARM.md "Exit codes").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "app/commands.h"
#include "app/version.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"

namespace {
void print_error(const std::string& message) {
    std::fprintf(stderr, "iamatree: error: %s\n", message.c_str());
}
}  // namespace

int main(int argc, char** argv) {
    using namespace iamatree;
    CLI::App app{
        "iamatree — turns a human motion capture into an expressive, physically animated\n"
        "tree and renders it (Larboulette & Gibet, \"I Am a Tree\", MOCO'16)."};
    app.name("iamatree");
    app.set_version_flag("--version", std::string("iamatree ") + app::kVersion + "\n");
    app.require_subcommand(1);
    app.fallthrough();
    bool quiet = false, verbose = false;
    app.add_flag("-q,--quiet", quiet, "Only errors on stderr");
    app.add_flag("-v,--verbose", verbose, "More detail on stderr");
    app.parse_complete_callback([&] {
        if (quiet)
            set_log_level(LogLevel::Quiet);
        else if (verbose)
            set_log_level(LogLevel::Debug);
    });

    int exit_code = 0;
    app::add_info_command(app, exit_code);
    app::add_synth_command(app, exit_code);
    app::add_analyze_command(app, exit_code);
    app::add_calibrate_command(app, exit_code);
    app::add_simulate_command(app, exit_code);
    app::add_render_command(app, exit_code);
    app::add_export_command(app, exit_code);
    app::add_color_command(app, exit_code);
    app::add_palette_command(app, exit_code);
    app::add_compare_command(app, exit_code);
    app::add_figure_command(app, exit_code);
    app::add_study_command(app, exit_code);
    app::add_clip_command(app, exit_code);
    app::add_check_command(app, exit_code);
    app::add_farm_command(app, exit_code);
    // SIGTERM/SIGINT (Slurm pre-emption, scancel, Ctrl-C): exit 143/130, no file at a final path.
    install_interrupt_handlers();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        print_error(std::string(e.what()) +
                    "\nRun 'iamatree --help' (or 'iamatree COMMAND --help') for usage.");
        return 2;
    } catch (const Error& e) {
        print_error(e.what());
        return e.exit_code();
    } catch (const std::bad_alloc&) {
        print_error("out of memory");
        return 1;
    } catch (const std::exception& e) {
        print_error(std::string("internal error: ") + e.what());
        return 1;
    }
    return exit_code;
}

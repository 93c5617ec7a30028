#include "app/cli_app.h"

#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "app/commands.h"
#include "app/version.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"

namespace iamatree::app {
namespace {

void print_error(const std::string& message) {
    std::fprintf(stderr, "iamatree: error: %s\n", message.c_str());
}

}  // namespace

void configure_app(CLI::App& app) {
    app.description(
        "iamatree — turns a human motion capture into an expressive, physically animated\n"
        "tree and renders it (Larboulette & Gibet, \"I Am a Tree\", MOCO'16).");
    app.name("iamatree");
    app.set_version_flag("--version", std::string("iamatree ") + kVersion + "\n");
    app.require_subcommand(1);
    app.fallthrough();
    CLI::Option* quiet = app.add_flag("-q,--quiet")->description("Only errors on stderr");
    CLI::Option* verbose = app.add_flag("-v,--verbose")->description("More detail on stderr");
    app.parse_complete_callback([quiet, verbose] {
        if (quiet->count() > 0)
            set_log_level(LogLevel::Quiet);
        else if (verbose->count() > 0)
            set_log_level(LogLevel::Debug);
    });
}

// The names of the commands add_front_commands registers, side by side with it.
constexpr std::string_view kFrontCommands[] = {"info", "synth", "color"};

void add_front_commands(CLI::App& app, int& exit_code) {
    add_info_command(app, exit_code);
    add_synth_command(app, exit_code);
    add_color_command(app, exit_code);
}

bool is_front_command(std::string_view name) {
    for (std::string_view c : kFrontCommands)
        if (name == c) return true;
    return false;
}

int run_app(CLI::App& app, int argc, char** argv, const int& exit_code) {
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

}  // namespace iamatree::app

#pragma once
// What both executables share (docs/ARCHITECTURE.md "Two executables, one command"): the
// top-level CLI11 app (description, --version, -q/-v) and the run that turns exceptions into
// one message and an exit status: 0 success, 2 bad input or usage, 1 internal failure; 143/130
// on SIGTERM/SIGINT (core/interrupt.h, docs/FARM.md "Exit codes").
#include <CLI/CLI.hpp>
#include <string_view>

namespace iamatree::app {

// The top-level app as `iamatree` shows it, with the global options; subcommands are added by
// the caller (commands.h).
void configure_app(CLI::App& app);

// The commands that need no image or render stack, registered on both executables: info,
// synth, analyze, calibrate, color (the `iamatree` front runs them itself).
void add_front_commands(CLI::App& app, int& exit_code);
// True if `name` is one of them.
bool is_front_command(std::string_view name);

// Parses and runs the chosen subcommand; returns the process exit status.
int run_app(CLI::App& app, int argc, char** argv, const int& exit_code);

}  // namespace iamatree::app

#pragma once
// One file per subcommand; each registers itself on the CLI11 app. A command's callback runs
// its job and stores the exit code in `exit_code`; errors are thrown and handled in main.
#include <CLI/CLI.hpp>

namespace iamatree::app {

void add_info_command(CLI::App& app, int& exit_code);
void add_synth_command(CLI::App& app, int& exit_code);
void add_analyze_command(CLI::App& app, int& exit_code);
void add_calibrate_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_color_command(CLI::App& app, int& exit_code);
void add_palette_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_figure_command(CLI::App& app, int& exit_code);
void add_study_command(CLI::App& app, int& exit_code);
void add_clip_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_farm_command(CLI::App& app, int& exit_code);

}  // namespace iamatree::app

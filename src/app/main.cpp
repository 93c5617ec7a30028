// iamatree-render: every iamatree command, the image and render stack included (OpenImageIO,
// Embree, TBB). Users run `iamatree` (front_main.cpp), which runs the light commands itself
// and hands every other command line to this binary unchanged (docs/ARCHITECTURE.md "Two
// executables, one command"). A new command is registered here; it is also added to the front
// only if it needs none of the image stack (cli_app.cpp, add_front_commands).
#include <CLI/CLI.hpp>

#include "app/cli_app.h"
#include "app/commands.h"

int main(int argc, char** argv) {
    using namespace iamatree;
    CLI::App app;
    app::configure_app(app);
    int exit_code = 0;
    app::add_front_commands(app, exit_code);  // info, synth, color
    app::add_analyze_command(app, exit_code);
    app::add_calibrate_command(app, exit_code);
    app::add_simulate_command(app, exit_code);
    app::add_render_command(app, exit_code);
    app::add_export_command(app, exit_code);
    app::add_palette_command(app, exit_code);
    app::add_compare_command(app, exit_code);
    app::add_figure_command(app, exit_code);
    app::add_study_command(app, exit_code);
    app::add_clip_command(app, exit_code);
    app::add_check_command(app, exit_code);
    app::add_farm_command(app, exit_code);
    return app::run_app(app, argc, argv, exit_code);
}

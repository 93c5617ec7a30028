// `iamatree color`: not implemented yet; registers nothing so it does not appear in --help.
#include "app/commands.h"

namespace iamatree::app {
void add_color_command(CLI::App&, int&) {}
}  // namespace iamatree::app

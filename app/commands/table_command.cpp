#include "app/commands/commands.hpp"
namespace es::app {
void add_table_command(CLI::App&) {}
}

#include "app/cli.h"
#include "app/commands.h"

namespace polywall::app {

int report_command(int, char**) { throw cli::InputError("not built yet"); }

}  // namespace polywall::app

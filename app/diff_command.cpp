#include "app/cli.h"
#include "app/commands.h"

namespace polywall::app {

int diff_command(int, char**) { throw cli::InputError("not built yet"); }

}  // namespace polywall::app

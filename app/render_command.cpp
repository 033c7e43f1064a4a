#include "app/cli.h"
#include "app/commands.h"

namespace polywall::app {

int render_command(int, char**) { throw cli::InputError("not built yet"); }

}  // namespace polywall::app

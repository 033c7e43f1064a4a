// The binary with the drawing commands. `polywall` itself links no renderer: Mesa's OSMesa brings LLVM,
// and their dynamic relocations cost more CPU at every start-up than a short run's file writing. So the
// commands that draw (render, report, diff, sweep, whose --report draws) live in polywall-draw, a
// polywall with every command, and `polywall` hands them over by exec: same process, same arguments.
#pragma once

namespace polywall::app {

// Replaces this process with polywall-draw, given the whole command line (argv[0] included). It sits
// beside this binary in the build tree (build/app/) and in ../lib/polywall/ once installed. Returns only
// by throwing: a RuntimeError naming where it looked.
[[noreturn]] void exec_draw_binary(char** argv);

}  // namespace polywall::app

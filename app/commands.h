// The polywall subcommands. Each takes the arguments after its own name and returns an exit code;
// errors of input surface as cli::InputError, ScenarioError or OutputError and are mapped in main.
#pragma once

namespace polywall::app {

int run_command(int argc, char** argv);       // app/run_command.cpp
int validate_command(int argc, char** argv);  // app/validate_command.cpp
int render_command(int argc, char** argv);    // app/render_command.cpp
int report_command(int argc, char** argv);    // app/report_command.cpp
int diff_command(int argc, char** argv);      // app/diff_command.cpp
int sweep_command(int argc, char** argv);     // app/sweep_command.cpp

}  // namespace polywall::app

// The foresight CLI's subcommand registry.
//
// Each subcommand lives in its own app/cmd_<name>.cc, which defines a function adding the
// subcommand (options and callback) to the root app and registers it with
// FORESIGHT_REGISTER_COMMAND(Fn). app/CMakeLists.txt globs cmd_*.cc into the executable, so a
// new subcommand is one new file. Callbacks throw foresight::Error for bad input; main() prints
// it and exits with status 1.
#ifndef FORESIGHT_APP_COMMAND_H_
#define FORESIGHT_APP_COMMAND_H_

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace foresight::app {

using AddCommandFn = void (*)(CLI::App& root);

struct CommandEntry {
  std::string name;  // for ordering only
  AddCommandFn add;
};

// Every registered subcommand, sorted by name.
std::vector<CommandEntry> Commands();

// Registers a subcommand; used through FORESIGHT_REGISTER_COMMAND.
bool RegisterCommand(const char* name, AddCommandFn add);

// Thrown by a callback that has done its work but must end the process with a given status
// (e.g. `foresight compare` on a regression, for CI gates); main() returns `code`.
struct ExitStatus {
  int code = 0;
};

// What `foresight` with no subcommand runs: the main job on its embedded default.
// Set by the command that owns the main job (cmd_default.cc).
using DefaultJobFn = int (*)();
bool RegisterDefaultJob(DefaultJobFn fn);
int RunDefaultJob();

}  // namespace foresight::app

#define FORESIGHT_REGISTER_COMMAND(fn) \
  static const bool fn##_registered = ::foresight::app::RegisterCommand(#fn, &fn)

#endif  // FORESIGHT_APP_COMMAND_H_

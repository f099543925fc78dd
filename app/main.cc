// foresight: simulation and benchmarking harness for asynchronous VLA inference.
#include <cstdio>
#include <exception>

#include "app/command.h"
#include "core/crash_report.h"
#include "core/error.h"
#include "core/interrupt.h"

int main(int argc, char** argv) {
  foresight::InstallCrashReport();
  CLI::App root{
      "foresight: closed-loop evaluation of asynchronous VLA inference in MuJoCo.\n"
      "With no subcommand, runs the main job on its embedded default."};
  root.require_subcommand(0, 1);
  for (const auto& cmd : foresight::app::Commands()) cmd.add(root);
  try {
    root.parse(argc, argv);
    if (root.get_subcommands().empty()) return foresight::app::RunDefaultJob();
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
  } catch (const foresight::app::ExitStatus& e) {
    return e.code;
  } catch (const foresight::Interrupted& e) {
    std::fprintf(stderr, "foresight: %s\n", e.what());
    return foresight::kInterruptedExitCode;
  } catch (const foresight::Error& e) {
    std::fprintf(stderr, "foresight: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foresight: unexpected error: %s\n", e.what());
    return 2;
  }
  return 0;
}

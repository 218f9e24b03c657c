#pragma once
// Shared main() body of the executables: parse, run the chosen subcommand's
// callback, and turn every failure into one line on stderr and exit 2 (an
// interruption: 128 + the signal, as a shell reports it; core/interrupt.h).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "core/error.h"
#include "core/interrupt.h"

namespace hairlod {

// Thrown by a command that has reported its outcome itself and ends with this status
// (batch: 1 when some heads failed).
struct ExitWith {
  int code;
};

inline int run_cli(CLI::App& app, int argc, char** argv) {
  install_interrupt_handlers();
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const ExitWith& e) {
    return e.code;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const Error& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << app.get_name() << ": error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace hairlod

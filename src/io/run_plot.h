#pragma once
// Charts are drawn by one matplotlib script (src/plot/plot.py, Debian's
// python3-matplotlib); C++ writes the data and calls it.
//   $HAIRLOD_PLOT_SCRIPT overrides the script, $HAIRLOD_PYTHON the interpreter
//   (default /usr/bin/python3, where Debian's matplotlib is).
#include <string>
#include <vector>

namespace hairlod {

// Runs `python plot.py SUBCOMMAND ARGS...`; throws Error if it fails.
void run_plot(const std::string& subcommand, const std::vector<std::string>& args);

}  // namespace hairlod

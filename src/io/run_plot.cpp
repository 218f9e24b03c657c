#include "io/run_plot.h"

#include <cstdlib>

#include "core/error.h"

namespace hairlod {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void run_plot(const std::string& subcommand, const std::vector<std::string>& args) {
  const char* script = std::getenv("HAIRLOD_PLOT_SCRIPT");
  const char* python = std::getenv("HAIRLOD_PYTHON");
  std::string cmd = quoted(python ? python : "/usr/bin/python3") + " " +
                    quoted(script ? script : HAIRLOD_PLOT_SCRIPT_DEFAULT) + " " + quoted(subcommand);
  for (const auto& a : args) cmd += " " + quoted(a);
  if (std::system(cmd.c_str()) != 0)
    throw Error("plotting failed (" + subcommand + "): needs /usr/bin/python3 with python3-matplotlib (make deps)");
}

}  // namespace hairlod

#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools variant`: a head as a user's file might bring it (turned, in another unit, with helpers).
void add_variant_command(CLI::App& app);

}  // namespace hairlod

#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "geometry/mesh_topology.h"
#include "io/import_mesh.h"

namespace hairlod {

// The inspection report: topology, bounds, units and frame of an imported head.
nlohmann::json inspection_json(const ImportRequest& request, const ImportResult& imported,
                               const MeshTopology& topology);

// `scalp_tools inspect HEAD [--json]`.
void add_inspect_command(CLI::App& app);

}  // namespace hairlod

#include "gl/read_manifest.h"

#include <cmath>
#include <fstream>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace hairlod {

ManifestFrame read_manifest_frame(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail(file, "cannot open the manifest");
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (m.is_discarded()) fail(file, "not JSON (a package's manifest.json is)");
  const auto bad = [&](const std::string& why) { fail(file, "no usable frame.head_from_file: " + why); };
  if (!m.is_object() || !m.contains("frame") || !m["frame"].is_object() || !m["frame"].contains("head_from_file"))
    bad("the key is missing");
  const nlohmann::json& rows = m["frame"]["head_from_file"];
  if (!rows.is_array() || (rows.size() != 3 && rows.size() != 4)) bad("expected 3 or 4 rows");
  ManifestFrame out;
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& row = rows[size_t(i)];
    if (!row.is_array() || (row.size() != 3 && row.size() != 4)) bad("expected rows of 3 or 4 numbers");
    for (int j = 0; j < 3; ++j) {
      if (!row[size_t(j)].is_number()) bad("a row holds something other than a number");
      out.head_from_file(i, j) = row[size_t(j)].get<double>();
    }
  }
  const double det = out.head_from_file.determinant();
  if (!out.head_from_file.allFinite() || !std::isfinite(det) || !(std::abs(det) > 0)) bad("the 3x3 is singular or not finite");
  if (m.contains("source") && m["source"].is_object() && m["source"].contains("units") && m["source"]["units"].is_string())
    out.units = parse_unit(m["source"]["units"].get<std::string>());
  return out;
}

}  // namespace hairlod

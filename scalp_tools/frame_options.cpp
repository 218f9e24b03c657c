#include "scalp_tools/frame_options.h"

#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "gl/read_manifest.h"

namespace hairlod {
namespace {

// head_from_file's 3x3 rotation (and unit, when a manifest names it) from a
// manifest.json or a list of 9 or 16 numbers; a scale in the matrix is taken out.
void read_frame_from(const std::string& value, ImportRequest& r) {
  std::vector<double> numbers;
  if (std::filesystem::is_regular_file(value)) {
    const ManifestFrame m = read_manifest_frame(value);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) numbers.push_back(m.head_from_file(i, j));
    if (m.units) r.units = m.units;
  } else {
    std::string text = value;
    for (char& c : text)
      if (c == ',' || c == ';' || c == '[' || c == ']') c = ' ';
    std::istringstream in(text);
    double x;
    while (in >> x) numbers.push_back(x);
    if (!in.eof()) throw Error("--frame-from '" + value + "': neither a file nor a list of numbers");
  }
  if (numbers.size() != 9 && numbers.size() != 16)
    throw Error("--frame-from: expected 9 (3x3) or 16 (4x4) numbers, row by row, got " + std::to_string(numbers.size()));
  const int stride = numbers.size() == 9 ? 3 : 4;
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = numbers[i * stride + j];
  const double scale = m.row(0).norm();
  if (!(scale > 0) || !std::isfinite(scale)) throw Error("--frame-from: the matrix's first row is zero or not finite");
  r.frame_source = FrameSource::matrix;
  r.rotation = m / scale;
}

nlohmann::json rows(const Eigen::Matrix4d& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) j.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
  return j;
}

}  // namespace

void add_frame_options(CLI::App& command, FrameOptions& options) {
  const auto axis_check = CLI::Validator(
      [](std::string& s) { return s == "auto" || parse_axis(s) ? std::string() : "expected auto, +X, -X, +Y, -Y, +Z or -Z"; },
      "AXIS");
  auto* up = command.add_option("--up", options.up,
                                "File axis from neck to crown (Z-up files: +Z); auto finds it from the head's shape")
                 ->check(axis_check)->capture_default_str();
  auto* front = command.add_option("--front", options.front, "File axis out of the face (Z-up files: -Y); auto as --up")
                    ->check(axis_check)->capture_default_str();
  command.add_option("--frame-from", options.frame_from,
                     "A head not aligned with the file's axes: head_from_file as 9 or 16 numbers row by row\n"
                     "(rows: the head's X, up and front in file coordinates), or a manifest.json to take it from")
      ->excludes(up)->excludes(front);
  command.add_option("--units", options.units,
                     "Length unit of the file; auto infers it from the head's breadth (~15 cm)")
      ->check(CLI::IsMember({"auto", "m", "dm", "cm", "mm", "in"}))->capture_default_str();
  command.add_option("--exclude-group", options.exclude_groups,
                     "Drop faces whose group, mesh or material name matches this glob (repeatable), e.g. 'Eye*'");
}

ImportRequest import_request(const std::string& path, const FrameOptions& options) {
  ImportRequest r;
  r.path = path;
  r.exclude_groups = options.exclude_groups;
  if (!options.frame_from.empty()) {
    read_frame_from(options.frame_from, r);  // a manifest also names the unit
  } else if (options.up != "auto" || options.front != "auto") {
    if (options.up == "auto" || options.front == "auto")
      throw Error("give both --up and --front (the file's axes), or neither (automatic orientation)");
    r.frame_source = FrameSource::axes;
    r.frame.up = *parse_axis(options.up);
    r.frame.front = *parse_axis(options.front);
  }
  if (options.units != "auto") r.units = parse_unit(options.units);  // given wins over a manifest's
  return r;
}

nlohmann::json frame_json(const ImportReport& report) {
  const FrameReport& f = report.frame;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = metres_per_unit(report.units) * f.rotation;
  nlohmann::json j = {{"up", "+Y"}, {"front", "+Z"}, {"source", frame_source_name(f.source)}, {"method", f.method},
                      {"head_from_file", rows(m)}};
  if (f.estimate) {
    const FrameEstimate& e = *f.estimate;
    j["confidence"] = e.confidence;
    j["evidence"] = {{"symmetry_misfit", e.symmetry_misfit}, {"symmetry_ratio", e.symmetry_ratio},
                     {"detail_front_S", e.detail_front}, {"detail_up_S", e.detail_up},
                     {"crown_end_margin", e.detail_margin}, {"vault_last_step_deg", e.vault_change_deg}};
  }
  return j;
}

}  // namespace hairlod

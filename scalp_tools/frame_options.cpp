#include "scalp_tools/frame_options.h"

namespace hairlod {

void add_frame_options(CLI::App& command, FrameOptions& options) {
  const auto axis_check = CLI::Validator(
      [](std::string& s) { return parse_axis(s) ? std::string() : "expected +X, -X, +Y, -Y, +Z or -Z"; },
      "AXIS");
  command.add_option("--up", options.up, "File axis from neck to crown (Z-up files: +Z)")
      ->check(axis_check)->capture_default_str();
  command.add_option("--front", options.front, "File axis out of the face (Z-up files: -Y)")
      ->check(axis_check)->capture_default_str();
  command.add_option("--units", options.units,
                     "Length unit of the file; auto infers it from the head's breadth (~15 cm)")
      ->check(CLI::IsMember({"auto", "m", "dm", "cm", "mm", "in"}))->capture_default_str();
}

ImportRequest import_request(const std::string& path, const FrameOptions& options) {
  ImportRequest r;
  r.path = path;
  r.frame.up = *parse_axis(options.up);
  r.frame.front = *parse_axis(options.front);
  if (options.units != "auto") r.units = parse_unit(options.units);
  return r;
}

}  // namespace hairlod

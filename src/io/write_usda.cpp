#include "io/write_usda.h"

#include <cstdio>
#include <string>

#include "core/error.h"

namespace hairlod {
namespace {

void append(std::string& out, float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", double(v));
  out += buf;
}

template <class List, class Each>
void append_list(std::string& out, const List& items, Each&& each) {
  out += '[';
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    each(items[i]);
  }
  out += ']';
}

std::string show_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

UsdaCurvesWriter::UsdaCurvesWriter(const std::filesystem::path& path, const UsdaCurves& c)
    : path_(path), curves_(c), file_(path) {
  for (const int n : c.points_per_strand) {
    if (n < 2) fail(path, "a USD linear curve needs 2 points or more, not " + std::to_string(n));
    points_ += size_t(n);
  }
  if (c.widths_m.size() != points_ || c.root_uv.size() != c.points_per_strand.size() || c.end_time_code < 0 ||
      !(c.time_codes_per_s > 0))
    fail(path, "USD curves: widths, root UVs or time codes do not match the strands");
  std::string out =
      "#usda 1.0\n(\n    defaultPrim = \"hair\"\n    metersPerUnit = 1\n    upAxis = \"Y\"\n"
      "    startTimeCode = 0\n    endTimeCode = " +
      std::to_string(c.end_time_code) + "\n    timeCodesPerSecond = " + show_number(c.time_codes_per_s) +
      "\n    doc = \"hairlod simulated hair\"\n)\n\n"
      "def BasisCurves \"hair\"\n{\n    uniform token type = \"linear\"\n    uniform token wrap = \"nonperiodic\"\n"
      "    int[] curveVertexCounts = ";
  append_list(out, c.points_per_strand, [&](int n) { out += std::to_string(n); });
  out += "\n    float[] widths = ";
  append_list(out, c.widths_m, [&](float w) { append(out, w); });
  out += " (\n        interpolation = \"vertex\"\n    )\n    texCoord2f[] primvars:groom_root_uv = ";
  append_list(out, c.root_uv, [&](const Eigen::Vector2f& uv) {
    out += '(', append(out, uv.x()), out += ", ", append(out, uv.y()), out += ')';
  });
  out += " (\n        interpolation = \"uniform\"\n    )\n    point3f[] points.timeSamples = {\n";
  file_.write(out);
}

void UsdaCurvesWriter::add_frame(int time_code, const std::vector<Eigen::Vector3f>& points) {
  if (points.size() != points_ || time_code <= last_code_ || time_code > curves_.end_time_code)
    fail(path_, "USD time code " + std::to_string(time_code) + ": " + std::to_string(points.size()) + " points (" +
                    std::to_string(points_) + " expected), after " + std::to_string(last_code_) + ", up to " +
                    std::to_string(curves_.end_time_code));
  last_code_ = time_code, ++written_;
  std::string out = "        " + std::to_string(time_code) + ": ";
  out.reserve(points.size() * 36 + 16);
  append_list(out, points, [&](const Eigen::Vector3f& p) {
    out += '(', append(out, p.x()), out += ", ", append(out, p.y()), out += ", ", append(out, p.z()), out += ')';
  });
  out += ",\n";
  file_.write(out);
}

void UsdaCurvesWriter::finish() {
  if (written_ == 0) fail(path_, "USD stage finished with no frame");
  file_.write("    }\n}\n");
  file_.commit();
}

}  // namespace hairlod

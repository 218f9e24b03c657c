#include "geometry/head_frame.h"

#include <Eigen/Geometry>
#include <cctype>

namespace hairlod {

std::optional<Axis> parse_axis(std::string_view text) {
  Axis a;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    a.sign = text[0] == '-' ? -1 : +1;
    text.remove_prefix(1);
  }
  if (text.size() != 1) return std::nullopt;
  const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  if (c < 'x' || c > 'z') return std::nullopt;
  a.index = c - 'x';
  return a;
}

std::string axis_name(Axis axis) {
  return std::string(axis.sign < 0 ? "-" : "+") + static_cast<char>('X' + axis.index);
}

std::optional<Eigen::Matrix3d> head_from_file(const HeadFrame& frame) {
  if (frame.up.index == frame.front.index) return std::nullopt;
  const Eigen::Vector3d up = frame.up.vector(), front = frame.front.vector();
  // Rows are the head axes written in file coordinates: X = Y x Z (right-handed).
  Eigen::Matrix3d r;
  r.row(0) = up.cross(front).transpose();
  r.row(1) = up.transpose();
  r.row(2) = front.transpose();
  return r;
}

std::optional<LengthUnit> parse_unit(std::string_view text) {
  for (LengthUnit u : kAllUnits)
    if (text == unit_name(u)) return u;
  return std::nullopt;
}

std::string unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return "m";
    case LengthUnit::dm: return "dm";
    case LengthUnit::cm: return "cm";
    case LengthUnit::mm: return "mm";
    case LengthUnit::in: return "in";
  }
  return "?";
}

double metres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return 1.0;
    case LengthUnit::dm: return 0.1;
    case LengthUnit::cm: return 0.01;
    case LengthUnit::mm: return 0.001;
    case LengthUnit::in: return 0.0254;
  }
  return 1.0;
}

}  // namespace hairlod

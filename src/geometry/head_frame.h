#pragma once
// The head frame: metres, +Y up, +Z front (glTF's convention). A file may
// come Z-up (3ds Max) or in centimetres; import maps it here once.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace hairlod {

// A signed coordinate axis of the file: index 0, 1, 2 for X, Y, Z.
struct Axis {
  int index = 1;
  int sign = +1;
  Eigen::Vector3d vector() const { return sign * Eigen::Vector3d::Unit(index); }
};

// "+Y", "-z", "x" ... ; nullopt for anything else.
std::optional<Axis> parse_axis(std::string_view text);
std::string axis_name(Axis axis);  // "+Y"

struct HeadFrame {
  Axis up{1, +1};     // the file's axis pointing from neck to crown
  Axis front{2, +1};  // the file's axis pointing out of the face
};

// Rotation taking file coordinates to head coordinates: head_from_file * up
// = +Y, head_from_file * front = +Z. Nullopt when up and front are not
// perpendicular.
std::optional<Eigen::Matrix3d> head_from_file(const HeadFrame& frame);

enum class LengthUnit { m, dm, cm, mm, in };
inline constexpr LengthUnit kAllUnits[] = {LengthUnit::m, LengthUnit::dm, LengthUnit::cm,
                                           LengthUnit::mm, LengthUnit::in};

std::optional<LengthUnit> parse_unit(std::string_view text);  // "m", "cm", ...
std::string unit_name(LengthUnit unit);
double metres_per_unit(LengthUnit unit);

}  // namespace hairlod

#pragma once
// A groom made elsewhere (io/read_groom.h) put on a package's head: its
// points taken into the head frame (metres, +Y up, +Z front: the unit and
// head_from_file rotation the package's manifest recorded for its head, so the
// groom lands on the head it was made for), each strand's root bound to the
// nearest point of the scalp (face and barycentric coordinates, as the
// package's own roots) or, off the scalp, of the head, and each strand
// resampled by arc length to the skeleton's mass count, its rest lengths from
// the curve. The strand is moved rigidly by its root's offset to the surface,
// so its shape is kept.
#include <vector>

#include "gl/read_package.h"
#include "io/read_hair.h"
#include "sim/physics/hair_state.h"

namespace hairlod {

struct GroomBinding {
  Eigen::Matrix3d head_from_file = Eigen::Matrix3d::Identity();  // rotation times the unit's metres
  int masses = 32;                  // per strand, after resampling
  double strand_mass_kg = 0.001;    // every mass weighs strand_mass_kg / masses
  double on_scalp_m = 0.003;        // a root this near the scalp is bound to it
  double on_head_m = 0.01;          // else, this near the head: bound to the head (or dropped)
  bool drop_off_scalp = false;      // drop the roots bound to the head, too
  int threads = 1;
};

// Where one strand's root went.
enum class RootPlace { scalp, head, off, too_short };

struct BoundGroom {
  HairState state;                      // head frame, v = 0, link_rest_m from the curve
  std::vector<int> source;              // per kept strand: its index in the file
  std::vector<int> face;                // per kept strand: face of the surface it is bound to
  std::vector<Eigen::Vector3d> barycentric;  // per kept strand, on that face
  std::vector<RootPlace> place;         // per strand of the file
  std::vector<double> root_to_scalp_m, root_to_head_m;  // per strand of the file, before binding
  int on_scalp = 0, on_head = 0, off = 0, too_short = 0, dropped = 0;  // dropped: off + too_short (+ on_head if asked)
};

// Throws Error naming the cause when no strand is kept, or when most roots are
// off the head (a groom in another unit or frame than its head: it names the
// distances and the options to set).
BoundGroom bind_groom(const HairStrands& groom, const Package& package, const GroomBinding& params);

// The head frame's rotation times the unit's metres, from a package's
// manifest.json (frame.head_from_file, its top-left 3 x 3: the transform its
// head was imported with), with the unit replaced by `units` when given (a
// groom in another unit than its head). Throws Error naming the file when it
// has none, or the unit when it is not one.
Eigen::Matrix3d head_from_file_of_package(const std::filesystem::path& package_dir, const std::string& units = "");

}  // namespace hairlod

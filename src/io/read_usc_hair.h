#pragma once
// Strands from USC-HairSalon's .data format (Hu et al. 2015's database):
// int32 strand count, then per strand int32 n and n float32 xyz points,
// little-endian, nothing after. Strands of 0 or 1 point (the database marks
// bald scalp samples so) are kept as read; the binding drops them.
#include <filesystem>

#include "io/read_hair.h"

namespace hairlod {

// Throws Error naming the file for a count that is negative or larger than
// the bytes left can hold (checked before anything is allocated), a size that
// is not the one its counts give, a point that is not finite, or no strands.
HairStrands read_usc_hair(const std::filesystem::path& path);

}  // namespace hairlod

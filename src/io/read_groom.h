#pragma once
// A groom (strands made elsewhere) from its file, by extension: .hair (Cem
// Yuksel's HAIR, io/read_hair.h) or .data (USC-HairSalon, io/read_usc_hair.h).
// PLY polylines are not read (a PLY groom: convert it to HAIR first).
#include <filesystem>

#include "io/read_hair.h"

namespace hairlod {

// Throws Error naming the file and the formats read for any other extension.
HairStrands read_groom(const std::filesystem::path& path);

}  // namespace hairlod

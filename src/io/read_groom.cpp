#include "io/read_groom.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "io/read_usc_hair.h"

namespace hairlod {

HairStrands read_groom(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".hair") return read_hair(path);
  if (ext == ".data") return read_usc_hair(path);
  fail(path, "not a groom format read here (\"" + ext + "\"): give a .hair (Cem Yuksel's HAIR) or .data (USC-HairSalon) file");
}

}  // namespace hairlod

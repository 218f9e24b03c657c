#include "io/write_obj.h"

#include <cstdio>
#include <sstream>

#include "io/atomic_write.h"

namespace hairlod {

std::string obj_text(const TriMesh& mesh, const std::string& header_comment) {
  std::string out;
  out.reserve(mesh.vertices.size() * 40 + mesh.faces.size() * 30);
  if (!header_comment.empty()) {
    std::istringstream lines(header_comment);
    for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  }
  char buf[128];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    out += buf;
  }
  const bool uv = !mesh.corner_uv.empty();
  for (const auto& t : mesh.corner_uv) {
    std::snprintf(buf, sizeof buf, "vt %.7g %.7g\n", t.x(), t.y());
    out += buf;
  }
  const bool parts = !mesh.face_part.empty();
  for (int part = parts ? 0 : -1; part < (parts ? static_cast<int>(mesh.parts.size()) : 0); ++part) {
    if (part >= 0) {
      out += "g " + mesh.parts[part].name + "\n";
    }
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
      if (part >= 0 && mesh.face_part[f] != part) continue;
      const auto& t = mesh.faces[f];
      if (uv)
        std::snprintf(buf, sizeof buf, "f %d/%zu %d/%zu %d/%zu\n", t[0] + 1, 3 * f + 1, t[1] + 1,
                      3 * f + 2, t[2] + 1, 3 * f + 3);
      else
        std::snprintf(buf, sizeof buf, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
      out += buf;
    }
  }
  return out;
}

void write_obj(const TriMesh& mesh, const std::filesystem::path& path,
               const std::string& header_comment) {
  write_file_atomically(path, obj_text(mesh, header_comment));
}

}  // namespace hairlod

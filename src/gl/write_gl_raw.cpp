#include "gl/write_gl_raw.h"

#include <algorithm>
#include <cstring>

#include "io/atomic_write.h"

namespace hairlod {
namespace {

const char* mode_name(GlMode m) {
  switch (m) {
    case GlMode::points: return "GL_POINTS";
    case GlMode::lines: return "GL_LINES";
    case GlMode::line_strip: return "GL_LINE_STRIP";
    case GlMode::triangles: return "GL_TRIANGLES";
  }
  return "?";
}

size_t append(std::string& bin, const void* data, size_t bytes) {
  while (bin.size() % 4) bin.push_back('\0');
  const size_t offset = bin.size();
  bin.append(static_cast<const char*>(data), bytes);
  return offset;
}

}  // namespace

bool use_16_bit_indices(const GlPrimitive& p) {
  return !p.indices.empty() && *std::max_element(p.indices.begin(), p.indices.end()) < 65535u;
}

nlohmann::json write_gl_raw(const std::filesystem::path& bin_path, const std::filesystem::path& layout_path,
                            const std::vector<GlPrimitive>& primitives) {
  std::string bin;
  nlohmann::json prims = nlohmann::json::array();
  for (const GlPrimitive& p : primitives) {
    const size_t vbytes = p.vertices.size() * sizeof(float);
    nlohmann::json attributes = nlohmann::json::array();
    int location = 0;
    for (const GlAttribute& a : p.attributes)
      attributes.push_back({{"name", a.name}, {"location", location++}, {"size", a.components}, {"type", "GL_FLOAT"},
                            {"type_enum", 0x1406}, {"normalized", false}, {"offset", a.offset}});
    nlohmann::json j = {{"name", p.name},
                        {"mode", mode_name(p.mode)},
                        {"mode_enum", static_cast<int>(p.mode)},
                        {"colour", {p.colour[0], p.colour[1], p.colour[2], p.colour[3]}},
                        {"vertices", {{"target", "GL_ARRAY_BUFFER"}, {"offset", append(bin, p.vertices.data(), vbytes)},
                                      {"size", vbytes}, {"stride", p.stride}, {"count", p.vertex_count()},
                                      {"attributes", attributes}}}};
    if (!p.indices.empty()) {
      const bool small = use_16_bit_indices(p);
      size_t offset = 0, bytes = 0;
      if (small) {
        std::vector<uint16_t> idx(p.indices.begin(), p.indices.end());
        bytes = idx.size() * 2;
        offset = append(bin, idx.data(), bytes);
      } else {
        bytes = p.indices.size() * 4;
        offset = append(bin, p.indices.data(), bytes);
      }
      j["indices"] = {{"target", "GL_ELEMENT_ARRAY_BUFFER"}, {"offset", offset}, {"size", bytes},
                      {"count", p.indices.size()}, {"type", small ? "GL_UNSIGNED_SHORT" : "GL_UNSIGNED_INT"},
                      {"type_enum", small ? 0x1403 : 0x1405}};
    }
    prims.push_back(j);
  }
  const nlohmann::json layout = {{"bin", bin_path.filename().string()}, {"byte_length", bin.size()}, {"primitives", prims}};
  write_file_atomically(bin_path, bin);
  write_file_atomically(layout_path, layout.dump(2) + "\n");
  return layout;
}

}  // namespace hairlod

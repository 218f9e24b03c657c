#include "gl/read_gl_raw.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/error.h"

namespace hairlod {
namespace {

constexpr size_t kMaxStride = 256;  // bytes a vertex: 16 attributes of 4 floats

// A non-negative whole number at key `k` of `j`, at most `cap`.
size_t whole(const nlohmann::json& j, const char* k, size_t cap, const std::filesystem::path& file, const std::string& where) {
  if (!j.is_object() || !j.contains(k) || !j[k].is_number_unsigned() || j[k].get<std::uint64_t>() > cap)
    fail(file, where + "." + k + " is missing or not a whole number up to " + std::to_string(cap));
  return static_cast<size_t>(j[k].get<std::uint64_t>());
}

}  // namespace

std::vector<GlPrimitive> parse_gl_raw(const nlohmann::json& layout, std::string_view bin, const std::filesystem::path& file) {
  if (!layout.is_object() || !layout.contains("primitives") || !layout["primitives"].is_array())
    fail(file, "not a raw GL layout: no primitives array");
  std::vector<GlPrimitive> out;
  for (const nlohmann::json& j : layout["primitives"]) {
    const std::string where = "primitive " + std::to_string(out.size());
    if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) fail(file, where + " has no name");
    GlPrimitive p;
    p.name = j["name"].get<std::string>();
    const size_t mode = whole(j, "mode_enum", 4, file, where);
    if (mode == 2) fail(file, where + ": mode_enum 2 (GL_LINE_LOOP) is not one the writer makes");
    p.mode = static_cast<GlMode>(mode);
    if (j.contains("colour") && j["colour"].is_array() && j["colour"].size() == 4)
      for (int c = 0; c < 4; ++c)
        if (j["colour"][size_t(c)].is_number()) p.colour[c] = j["colour"][size_t(c)].get<float>();
    if (!j.contains("vertices")) fail(file, where + " has no vertices");
    const nlohmann::json& v = j["vertices"];
    const size_t offset = whole(v, "offset", bin.size(), file, where + ".vertices");
    const size_t size = whole(v, "size", bin.size() - offset, file, where + ".vertices");
    p.stride = whole(v, "stride", kMaxStride, file, where + ".vertices");
    const size_t count = whole(v, "count", bin.size(), file, where + ".vertices");
    if (p.stride == 0 || p.stride % 4 || offset % 4) fail(file, where + ": the vertices' stride and offset must be whole floats");
    if (count * p.stride != size) fail(file, where + ": vertices.size is not count x stride");
    if (!v.contains("attributes") || !v["attributes"].is_array() || v["attributes"].empty())
      fail(file, where + " has no attributes");
    for (const nlohmann::json& a : v["attributes"]) {
      GlAttribute attr;
      if (!a.is_object() || !a.contains("name") || !a["name"].is_string()) fail(file, where + ": an attribute has no name");
      attr.name = a["name"].get<std::string>();
      attr.components = static_cast<int>(whole(a, "size", 4, file, where + "." + attr.name));
      attr.offset = whole(a, "offset", kMaxStride, file, where + "." + attr.name);
      if (attr.components < 1 || attr.offset % 4 || attr.offset + 4 * size_t(attr.components) > p.stride)
        fail(file, where + ": attribute " + attr.name + " does not lie inside the vertex");
      if (whole(a, "type_enum", 0xffff, file, where + "." + attr.name) != 0x1406)
        fail(file, where + ": attribute " + attr.name + " is not GL_FLOAT");
      p.attributes.push_back(attr);
    }
    p.vertices.resize(size / sizeof(float));
    if (size) std::memcpy(p.vertices.data(), bin.data() + offset, size);
    if (j.contains("indices")) {
      const nlohmann::json& ix = j["indices"];
      const size_t type = whole(ix, "type_enum", 0xffff, file, where + ".indices");
      if (type != 0x1403 && type != 0x1405) fail(file, where + ": indices must be GL_UNSIGNED_SHORT or GL_UNSIGNED_INT");
      const size_t bytes = type == 0x1403 ? 2 : 4;
      const size_t ioffset = whole(ix, "offset", bin.size(), file, where + ".indices");
      const size_t isize = whole(ix, "size", bin.size() - ioffset, file, where + ".indices");
      const size_t icount = whole(ix, "count", bin.size(), file, where + ".indices");
      if (ioffset % bytes || icount * bytes != isize) fail(file, where + ": indices.size is not count x the index size");
      p.indices.resize(icount);
      for (size_t i = 0; i < icount; ++i) {
        std::uint32_t x = 0;
        std::memcpy(&x, bin.data() + ioffset + i * bytes, bytes);  // little-endian, as written
        if (x >= count) fail(file, where + ": index " + std::to_string(x) + " is not below the vertex count " + std::to_string(count));
        p.indices[i] = x;
      }
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) fail(file, "holds no primitive");
  return out;
}

std::vector<GlPrimitive> read_gl_raw(const std::filesystem::path& layout_file) {
  std::ifstream in(layout_file);
  if (!in) fail(layout_file, "cannot open the layout");
  const nlohmann::json layout = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (layout.is_discarded()) fail(layout_file, "not JSON");
  if (!layout.is_object() || !layout.contains("bin") || !layout["bin"].is_string()) fail(layout_file, "names no bin file");
  const std::filesystem::path name = layout["bin"].get<std::string>();
  if (name.empty() || name != name.filename() || name == "." || name == "..")
    fail(layout_file, "bin must be a file name beside the layout, not a path: '" + name.string() + "'");
  const std::filesystem::path bin_file = layout_file.parent_path() / name;
  std::ifstream b(bin_file, std::ios::binary);
  if (!b) fail(bin_file, "cannot open (the layout names it)");
  const std::string bin((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  if (layout.contains("byte_length") && (!layout["byte_length"].is_number_unsigned() || layout["byte_length"].get<std::uint64_t>() != bin.size()))
    fail(bin_file, "is " + std::to_string(bin.size()) + " bytes, not the layout's byte_length (cut short or replaced)");
  return parse_gl_raw(layout, bin, layout_file);
}

}  // namespace hairlod

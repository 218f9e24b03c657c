#include "gl/read_glb.h"

#include "gl/tiny_gltf.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace hairlod {
namespace {

int components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

// Bytes of accessor `a`, checked to lie inside its buffer.
const unsigned char* accessor_data(const tinygltf::Model& m, const tinygltf::Accessor& a, size_t element_bytes,
                                   size_t& stride, const std::filesystem::path& path) {
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size())) fail(path, "accessor without a buffer view");
  const auto& view = m.bufferViews[a.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size())) fail(path, "buffer view without a buffer");
  const auto& buffer = m.buffers[view.buffer];
  stride = view.byteStride ? view.byteStride : element_bytes;
  // Every sum checked against the buffer's size, so no product or sum of a
  // file's numbers wraps around.
  const size_t size = buffer.data.size();
  if (view.byteOffset > size || view.byteLength > size - view.byteOffset || a.byteOffset > view.byteLength ||
      stride < element_bytes || stride > 1024)
    fail(path, "a buffer view is outside its buffer, or its stride is not the elements'");
  const size_t room = view.byteLength - a.byteOffset;  // bytes of the view from the accessor on
  if (a.count && (element_bytes > room || (a.count - 1) > (room - element_bytes) / stride))
    fail(path, "a buffer is missing or shorter than its accessors");
  return buffer.data.data() + view.byteOffset + a.byteOffset;
}

const tinygltf::Accessor& accessor(const tinygltf::Model& m, int index, const std::filesystem::path& path) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) fail(path, "an accessor index is out of range");
  return m.accessors[index];
}

}  // namespace

std::vector<GlPrimitive> read_glb(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(no_image_loader, nullptr);
  std::string err, warn;
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // From memory: the file callbacks of Debian's libtinygltf are not always set.
  if (!loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned>(bytes.size())))
    fail(path, "not a readable glTF binary: " + (err.empty() ? std::string("unknown error") : err.substr(0, err.find('\n'))));
  std::vector<GlPrimitive> out;
  for (const auto& mesh : model.meshes) {
    if (mesh.primitives.empty()) continue;
    const auto& prim = mesh.primitives[0];
    if (!prim.attributes.count("POSITION")) fail(path, "mesh '" + mesh.name + "' has no POSITION");
    // glTF's default mode is TRIANGLES (tinygltf says -1 when none is given).
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != 0 && mode != 1 && mode != 3 && mode != 4)
      fail(path, "mesh '" + mesh.name + "': primitive mode " + std::to_string(mode) +
                     " is not read (points, lines, line strip, triangles)");
    PrimitiveBuilder b(mesh.name, static_cast<GlMode>(mode));
    std::vector<std::pair<const unsigned char*, size_t>> columns;
    std::vector<int> widths;
    size_t count = accessor(model, prim.attributes.at("POSITION"), path).count;
    // POSITION first, then the rest in name order.
    std::vector<std::string> names = {"POSITION"};
    for (const auto& [name, index] : prim.attributes)
      if (name != "POSITION") names.push_back(name);
    for (const auto& name : names) {
      const auto& a = accessor(model, prim.attributes.at(name), path);
      if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(path, "attribute " + name + " is not float");
      if (a.count != count) fail(path, "attribute " + name + " has a different count");
      const int n = components(a.type);
      if (n == 0) fail(path, "attribute " + name + " is not a scalar or a 2-, 3- or 4-vector");
      size_t stride = 0;
      const unsigned char* data = accessor_data(model, a, n * sizeof(float), stride, path);
      b.attribute(name, n);
      columns.emplace_back(data, stride);
      widths.push_back(n);
    }
    GlPrimitive p = b.finish();
    p.vertices.reserve(count * p.stride / sizeof(float));
    for (size_t v = 0; v < count; ++v)
      for (size_t c = 0; c < columns.size(); ++c) {
        float f[4];
        std::memcpy(f, columns[c].first + v * columns[c].second, widths[c] * sizeof(float));
        p.vertices.insert(p.vertices.end(), f, f + widths[c]);
      }
    if (prim.indices >= 0) {
      const auto& a = accessor(model, prim.indices, path);
      if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        fail(path, "mesh '" + mesh.name + "': indices are neither 16- nor 32-bit unsigned");
      const size_t index_bytes = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4 : 2;
      size_t stride = 0;
      const unsigned char* data = accessor_data(model, a, index_bytes, stride, path);
      p.indices.resize(a.count);
      for (size_t i = 0; i < a.count; ++i) {
        uint32_t x = 0;
        std::memcpy(&x, data + i * stride, index_bytes);
        if (x >= count) fail(path, "index out of range in mesh '" + mesh.name + "'");
        p.indices[i] = x;
      }
    }
    if (prim.material >= 0 && prim.material < static_cast<int>(model.materials.size())) {
      const auto& c = model.materials[prim.material].pbrMetallicRoughness.baseColorFactor;
      for (int k = 0; k < 4 && k < static_cast<int>(c.size()); ++k) p.colour[k] = static_cast<float>(c[k]);
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) fail(path, "holds no mesh");
  return out;
}

}  // namespace hairlod

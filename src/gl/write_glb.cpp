#include "gl/write_glb.h"

#include "gl/tiny_gltf.h"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "gl/write_gl_raw.h"
#include "io/atomic_write.h"
#include "io/write_png.h"

namespace hairlod {
namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

int append(tinygltf::Buffer& buffer, const void* data, size_t bytes) {
  while (buffer.data.size() % 4) buffer.data.push_back(0);  // 4-byte alignment
  const size_t offset = buffer.data.size();
  buffer.data.resize(offset + bytes);
  std::memcpy(buffer.data.data() + offset, data, bytes);
  return static_cast<int>(offset);
}

int type_of(int components) {
  switch (components) {
    case 1: return TINYGLTF_TYPE_SCALAR;
    case 2: return TINYGLTF_TYPE_VEC2;
    case 3: return TINYGLTF_TYPE_VEC3;
    default: return TINYGLTF_TYPE_VEC4;
  }
}

void add_primitive(tinygltf::Model& model, const GlPrimitive& p) {
  tinygltf::Buffer& buffer = model.buffers[0];
  const size_t n = p.vertex_count();
  tinygltf::BufferView vview;
  vview.buffer = 0;
  vview.byteOffset = append(buffer, p.vertices.data(), p.vertices.size() * sizeof(float));
  vview.byteLength = p.vertices.size() * sizeof(float);
  vview.byteStride = p.stride;
  vview.target = kArrayBuffer;
  const int vview_index = static_cast<int>(model.bufferViews.size());
  model.bufferViews.push_back(vview);

  tinygltf::Primitive prim;
  prim.mode = static_cast<int>(p.mode);
  for (const GlAttribute& a : p.attributes) {
    tinygltf::Accessor acc;
    acc.bufferView = vview_index;
    acc.byteOffset = a.offset;
    acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    acc.count = n;
    acc.type = type_of(a.components);
    if (a.name == "POSITION") {  // required bounds
      acc.minValues.assign(3, 1e300);
      acc.maxValues.assign(3, -1e300);
      const size_t stride = p.stride / sizeof(float), first = a.offset / sizeof(float);
      for (size_t v = 0; v < n; ++v)
        for (int k = 0; k < 3; ++k) {
          const double x = p.vertices[v * stride + first + k];
          acc.minValues[k] = std::min(acc.minValues[k], x);
          acc.maxValues[k] = std::max(acc.maxValues[k], x);
        }
    }
    prim.attributes[a.name] = static_cast<int>(model.accessors.size());
    model.accessors.push_back(acc);
  }
  if (!p.indices.empty()) {
    tinygltf::BufferView iview;
    iview.buffer = 0;
    const bool small = use_16_bit_indices(p);
    if (small) {
      const std::vector<uint16_t> idx(p.indices.begin(), p.indices.end());
      iview.byteOffset = append(buffer, idx.data(), idx.size() * 2);
      iview.byteLength = idx.size() * 2;
    } else {
      iview.byteOffset = append(buffer, p.indices.data(), p.indices.size() * sizeof(uint32_t));
      iview.byteLength = p.indices.size() * sizeof(uint32_t);
    }
    iview.target = kElementArrayBuffer;
    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model.bufferViews.size());
    acc.componentType = small ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    acc.count = p.indices.size();
    acc.type = TINYGLTF_TYPE_SCALAR;
    model.bufferViews.push_back(iview);
    prim.indices = static_cast<int>(model.accessors.size());
    model.accessors.push_back(acc);
  }
  tinygltf::Material mat;
  mat.name = p.name;
  auto add_texture = [&](const RgbaImage& img) {
    const std::string png = png_bytes(img);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = append(buffer, png.data(), png.size());
    view.byteLength = png.size();
    tinygltf::Image image;
    image.name = p.name;
    image.mimeType = "image/png";
    image.bufferView = static_cast<int>(model.bufferViews.size());
    model.bufferViews.push_back(view);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model.images.size());
    texture.sampler = 0;
    model.images.push_back(image);
    model.textures.push_back(texture);
    return static_cast<int>(model.textures.size()) - 1;
  };
  if (p.base_colour_texture || p.normal_texture) {
    if (model.samplers.empty()) {
      tinygltf::Sampler sampler;
      sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
      sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
      sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
      model.samplers.push_back(sampler);
    }
    if (p.base_colour_texture) {
      mat.pbrMetallicRoughness.baseColorTexture.index = add_texture(*p.base_colour_texture);
      mat.alphaMode = "MASK";
      mat.alphaCutoff = 0.5;
      mat.doubleSided = true;
    }
    if (p.normal_texture) mat.normalTexture.index = add_texture(*p.normal_texture);
  }
  mat.pbrMetallicRoughness.baseColorFactor = {p.colour[0], p.colour[1], p.colour[2], p.colour[3]};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.8;
  prim.material = static_cast<int>(model.materials.size());
  model.materials.push_back(mat);

  tinygltf::Mesh mesh;
  mesh.name = p.name;
  mesh.primitives.push_back(prim);
  tinygltf::Node node;
  node.name = p.name;
  node.mesh = static_cast<int>(model.meshes.size());
  model.meshes.push_back(mesh);
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()));
  model.nodes.push_back(node);
}

}  // namespace

std::string glb_bytes(const std::vector<GlPrimitive>& primitives, const std::string& generator) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = generator;
  model.buffers.resize(1);
  model.scenes.resize(1);
  model.defaultScene = 0;
  for (const auto& p : primitives)
    if (p.vertex_count() > 0) add_primitive(model, p);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true)) throw Error("glTF: could not serialise the model");
  return out.str();
}

void write_glb(const std::filesystem::path& path, const std::vector<GlPrimitive>& primitives) {
  write_file_atomically(path, glb_bytes(primitives));
}

}  // namespace hairlod

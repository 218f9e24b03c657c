#include "io/import_mesh.h"

#include <Eigen/Geometry>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>

#include "core/error.h"
#include "geometry/detect_units.h"
#include "geometry/mesh_topology.h"
#include "geometry/weld_vertices.h"
#include "io/precheck_file.h"

namespace hairlod {
namespace {

// Collects what assimp warns about while one file loads (assimp's logger is
// global; import runs one file at a time).
class CollectingStream : public Assimp::LogStream {
 public:
  explicit CollectingStream(std::vector<std::string>& out) : out_(out) {}
  void write(const char* message) override {
    std::string m(message);
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
    // assimp prefixes "Warn,  T0: " or "Error, T0: "; keep the words only.
    for (const char* level : {"Warn,", "Error,", "Info,", "Debug,"})
      if (m.rfind(level, 0) == 0) m.erase(0, m.find(": ") == std::string::npos ? 0 : m.find(": ") + 2);
    out_.push_back(m);
  }

 private:
  std::vector<std::string>& out_;
};

class LogCapture {
 public:
  explicit LogCapture(std::vector<std::string>& out) {
    Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
    Assimp::DefaultLogger::get()->attachStream(new CollectingStream(out),
                                               Assimp::Logger::Warn | Assimp::Logger::Err);
  }
  ~LogCapture() { Assimp::DefaultLogger::kill(); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  return e;
}

// Appends every triangle of every mesh under `node`, with node transforms applied.
void flatten(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             TriMesh& out, ImportReport& report) {
  const Eigen::Matrix4d world = parent * to_eigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    const int part = static_cast<int>(out.parts.size());
    MeshPart p{mesh.mName.C_Str(), ""};
    if (mesh.mMaterialIndex < scene.mNumMaterials) {
      aiString name;
      if (scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
        p.material = name.C_Str();
    }
    out.parts.push_back(p);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& q = mesh.mVertices[v];
      out.vertices.push_back((world * Eigen::Vector4d(q.x, q.y, q.z, 1.0)).head<3>());
    }
    report.source_vertices += mesh.mNumVertices;
    const aiVector3D* uv = mesh.mTextureCoords[0];
    report.has_uvs |= uv != nullptr;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        ++report.skipped_primitives;
        continue;
      }
      for (int k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw Error("face " + std::to_string(f) + " of mesh '" + p.name + "' refers to vertex " +
                      std::to_string(face.mIndices[k]) + " of " + std::to_string(mesh.mNumVertices));
      out.faces.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                             base + face.mIndices[2]);
      out.face_part.push_back(part);
      for (int k = 0; k < 3; ++k)
        out.corner_uv.push_back(uv ? Eigen::Vector2f(uv[face.mIndices[k]].x, uv[face.mIndices[k]].y)
                                   : Eigen::Vector2f::Zero());
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    flatten(scene, *node.mChildren[c], world, out, report);
}

TriMesh read_with_assimp(const std::filesystem::path& path, ImportReport& report) {
  Assimp::Importer importer;
  const std::string ext = path.extension().string();
  if (ext.empty() || !importer.IsExtensionSupported(ext))
    fail(path, "unknown mesh format '" + ext + "' (no assimp importer reads it)");
  std::vector<std::string> log;
  const aiScene* scene = nullptr;
  // assimp mis-resolves some relative paths with '..' ("File read error"): give it a clean one.
  std::error_code ec;
  const std::filesystem::path clean = std::filesystem::weakly_canonical(path, ec);
  {
    LogCapture capture(log);
    scene = importer.ReadFile((ec ? path : clean).string(), aiProcess_Triangulate);
  }
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "the file could not be parsed";
    fail(path, "cannot read mesh: " + why);
  }
  // assimp names files by the clean path it was given: name them as the user did.
  const std::string clean_dir = ec ? "" : clean.parent_path().string() + "/";
  const std::string given_dir = path.has_parent_path() ? path.parent_path().string() + "/" : "";
  for (std::string m : log) {
    for (size_t at = clean_dir.empty() ? std::string::npos : m.find(clean_dir); at != std::string::npos;
         at = m.find(clean_dir, at + given_dir.size()))
      m.replace(at, clean_dir.size(), given_dir);
    report.warnings.push_back(path.string() + ": " + m);
  }
  TriMesh mesh;
  try {
    flatten(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), mesh, report);
  } catch (const Error& e) {
    fail(path, std::string("malformed mesh: ") + e.what());
  }
  report.source_faces = static_cast<long long>(mesh.faces.size());
  if (!report.has_uvs) mesh.corner_uv.clear();  // no texture coordinates anywhere: none at all
  return mesh;
}

}  // namespace

std::string frame_source_name(FrameSource source) {
  switch (source) {
    case FrameSource::automatic: return "automatic";
    case FrameSource::axes: return "axes";
    case FrameSource::matrix: return "matrix";
  }
  return "?";
}

namespace {

// The rotation from file axes to the head frame, by the request's source.
FrameReport find_frame(const ImportRequest& request, const TriMesh& mesh, const SkinSelection& skin) {
  FrameReport f;
  f.source = request.frame_source;
  const auto& path = request.path;
  if (request.frame_source == FrameSource::axes) {
    f.rotation = *head_from_file(request.frame);  // perpendicular: checked before the file was read
    f.method = "given: --up " + axis_name(request.frame.up) + " --front " + axis_name(request.frame.front);
  } else if (request.frame_source == FrameSource::matrix) {
    const Eigen::Matrix3d& r = request.rotation;
    if (!r.allFinite() || (r * r.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || r.determinant() < 0)
      throw Error("--frame-from: the matrix's 3x3 part is not a rotation (orthonormal rows, determinant +1)");
    f.rotation = r;
    f.method = "given: --frame-from";
  } else {
    try {
      f.estimate = estimate_head_frame(mesh, skin.skin_faces);
    } catch (const Error& e) {
      std::string why = e.what();
      if (!skin.left_out.empty())  // the wrong piece may have been taken for the skin
        why += "; the skin was taken to be the largest of " + std::to_string(skin.left_out.size() + 1) +
               " pieces (" + std::to_string(skin.skin_faces.size()) + " faces): if that is a pedestal, a floor or " +
               "clothing, drop it with --exclude-group";
      if (!request.fall_back_to_file_axes) fail(path, why);
      f.method = "the file's axes (+Y up, +Z front): " + why;
      return f;
    }
    f.rotation = f.estimate->head_from_file;
    f.method = f.estimate->method;
  }
  return f;
}

}  // namespace

ImportResult import_mesh(const ImportRequest& request) {
  const auto& path = request.path;
  if (request.frame_source == FrameSource::axes && !head_from_file(request.frame))
    throw Error("--up " + axis_name(request.frame.up) + " and --front " + axis_name(request.frame.front) +
                " must be perpendicular axes");

  ImportResult result;
  ImportReport& report = result.report;
  report.warnings = precheck_mesh_file(path);
  TriMesh raw = read_with_assimp(path, report);
  if (raw.faces.empty()) {
    const std::string hint = ends_with_newline(path) ? "" : "; its last line is cut short, so it may be truncated";
    if (raw.vertices.empty()) fail(path, "the file holds no geometry" + hint);
    fail(path, "no faces: " + std::to_string(raw.vertices.size()) +
                   " vertices but no triangles (a point cloud or lines are not a head surface)" + hint);
  }
  for (size_t i = 0; i < raw.vertices.size(); ++i)
    if (!raw.vertices[i].allFinite())
      fail(path, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
  if (!request.exclude_groups.empty()) {
    const std::vector<char> excluded = faces_matching_groups(raw, request.exclude_groups);
    std::vector<int> kept;
    for (int f = 0; f < static_cast<int>(raw.faces.size()); ++f)
      if (!excluded[f]) kept.push_back(f);
    report.excluded_faces = static_cast<long long>(raw.faces.size() - kept.size());
    if (kept.empty()) fail(path, "--exclude-group leaves no face");
    raw = submesh(raw, kept);
  }

  WeldResult welded = weld_vertices(raw);
  report.merged_vertices = welded.merged_vertices;
  report.degenerate_faces = welded.degenerate_faces;
  TriMesh& mesh = result.mesh = std::move(welded.mesh);
  if (mesh.faces.empty()) fail(path, "every face is degenerate (zero area)");
  result.skin = select_skin(mesh);

  report.frame = find_frame(request, mesh, result.skin);
  if (report.frame.source == FrameSource::automatic && !report.frame.estimate)
    report.warnings.push_back(path.string() + ": orientation not found, " + report.frame.method);
  for (auto& v : mesh.vertices) v = report.frame.rotation * v;
  if (request.units) {
    report.units = *request.units;
  } else {
    const UnitGuess guess = detect_units(submesh(mesh, result.skin.skin_faces));
    report.units = guess.unit;
    report.units_detected = true;
    report.head_breadth_m = guess.head_breadth_m;
    if (guess.misfit > std::log(1.6))
      report.warnings.push_back(path.string() + ": measured head breadth " +
                                std::to_string(guess.head_breadth) +
                                " file units fits no unit well; pass --units");
  }
  const double scale = metres_per_unit(report.units);
  for (auto& v : mesh.vertices) v *= scale;
  for (auto& p : result.skin.left_out) p.area *= scale * scale;
  return result;
}

bool mesh_extension_supported(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return !ext.empty() && Assimp::Importer().IsExtensionSupported(ext);
}

}  // namespace hairlod

#pragma once
// The package format, shared by its writer (scalp_tools/package.cpp) and its
// readers: the files of a package folder, and the names of its primitives
// and their attributes. Readers pick primitives by these names, never by
// position.
//   head.glb          glTF 2.0 binary: "head" and "scalp" TRIANGLES (POSITION,
//                     NORMAL), "roots" POINTS (POSITION, NORMAL, TANGENT,
//                     _FACE into the scalp's triangles, _BARYCENTRIC in it)
//   head.bin + head_layout.json   the same buffers raw, for glBufferData
//   manifest.json     what made the package, its figures and parameters
namespace hairlod::package_format {

inline constexpr const char* kGlbFile = "head.glb";
inline constexpr const char* kRawFile = "head.bin";
inline constexpr const char* kRawLayoutFile = "head_layout.json";
inline constexpr const char* kManifestFile = "manifest.json";

inline constexpr const char* kHead = "head";
inline constexpr const char* kScalp = "scalp";
inline constexpr const char* kRoots = "roots";

inline constexpr const char* kPosition = "POSITION";
inline constexpr const char* kNormal = "NORMAL";
inline constexpr const char* kTangent = "TANGENT";
inline constexpr const char* kFace = "_FACE";
inline constexpr const char* kBarycentric = "_BARYCENTRIC";

}  // namespace hairlod::package_format

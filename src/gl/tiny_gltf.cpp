// tinygltf's implementation, once (see gl/tiny_gltf.h).
#define TINYGLTF_IMPLEMENTATION
#include "gl/tiny_gltf.h"

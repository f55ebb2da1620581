// The one translation unit that compiles tinygltf's library code (see model/CMakeLists.txt).
#define TINYGLTF_IMPLEMENTATION
#include "tinygltf.h"

#pragma once

// tinygltf (Debian's libtinygltf-dev), configured once for every file that includes it. Images
// are neither decoded nor encoded (a texture is a file path or bytes handed on as they are; Qt's
// QImage converts where needed), and external images are never opened.
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#ifndef TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
#include <tiny_gltf.h>

// tinygltf's implementation for the WebAssembly build (Debian ships it compiled for the host only);
// cmake/wasm.cmake sets its options.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <fstream>  // (its writer names std::ofstream even without its file code)

#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

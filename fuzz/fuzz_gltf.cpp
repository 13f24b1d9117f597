// glTF 2.0, JSON or binary (the reader tells them apart by the magic), in memory: no file is ever read.
#include "fuzz_mesh_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  partscope::fuzz::parseAndBuild(data, size, partscope::MeshFormat::Glb);
  return 0;
}

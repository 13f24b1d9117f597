// libFuzzer target: the STL reader, with exact welding and with a tolerance (hash grid).
#include "fuzz_mesh_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  partscope::fuzz::parseAndBuild(data, size, partscope::MeshFormat::Stl, 0.0);
  partscope::fuzz::parseAndBuild(data, size, partscope::MeshFormat::Stl, 0.01);
  return 0;
}

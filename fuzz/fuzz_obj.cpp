// libFuzzer target: the OBJ reader (see fuzz_mesh_common.h).
#include "fuzz_mesh_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  partscope::fuzz::parseAndBuild(data, size, partscope::MeshFormat::Obj);
  return 0;
}

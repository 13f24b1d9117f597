// TEMPORARY placeholder until the Obj reader/writer lands.
#include "mesh/mesh_io.h"
#include "util/errors.h"
namespace partscope {
PolygonSoup parseObj(std::string_view, const std::string& fileName) { throw IoError(fileName, "Obj not implemented yet"); }
namespace detail {
void writeObj(std::ostream&, const Mesh&, const MeshWriteOptions&) { throw IoError("", "Obj not implemented yet"); }
}
}

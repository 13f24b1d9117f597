// TEMPORARY placeholder until the Ply reader/writer lands.
#include "mesh/mesh_io.h"
#include "util/errors.h"
namespace partscope {
PolygonSoup parsePly(std::string_view, const std::string& fileName) { throw IoError(fileName, "Ply not implemented yet"); }
namespace detail {
void writePly(std::ostream&, const Mesh&, const MeshWriteOptions&) { throw IoError("", "Ply not implemented yet"); }
}
}

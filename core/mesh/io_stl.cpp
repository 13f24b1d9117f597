// TEMPORARY placeholder until the Stl reader/writer lands.
#include "mesh/mesh_io.h"
#include "util/errors.h"
namespace partscope {
PolygonSoup parseStl(std::string_view, const std::string& fileName, double) { throw IoError(fileName, "Stl not implemented yet"); }
namespace detail {
void writeStl(std::ostream&, const Mesh&, const MeshWriteOptions&) { throw IoError("", "Stl not implemented yet"); }
}
}

#include "mesh/mesh_io.h"

#include <algorithm>
#include <cerrno>
#include <memory>
#include <cctype>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope {

namespace detail {
// Writers live next to their parsers (io_off.cpp, io_obj.cpp, io_ply.cpp, io_stl.cpp).
void writeOff(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options);
void writeObj(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options);
void writePly(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options);
void writeStl(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options);
void writeGltf(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options, bool binary);

void checkClaimedCount(std::uint64_t count, std::size_t bytesLeft, std::size_t minBytesPerElement,
                       std::string_view what, const std::string& fileName) {
  if (minBytesPerElement == 0) minBytesPerElement = 1;
  if (count > bytesLeft / minBytesPerElement + 1)
    throw IoError(fileName, "header claims " + std::to_string(count) + " " + std::string(what) + " but only " +
                                std::to_string(bytesLeft) + " bytes follow (truncated or corrupt file)");
}
}  // namespace detail

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

MeshFormat meshFormatFromPath(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".gltf") return MeshFormat::Gltf;
  if (ext == ".glb") return MeshFormat::Glb;
  throw IoError(path.string(), "unknown mesh format '" + ext + "' (expected .off, .obj, .ply, .stl, .gltf or .glb)");
}

std::string_view meshFormatName(MeshFormat format) {
  switch (format) {
    case MeshFormat::Off:
      return "off";
    case MeshFormat::Obj:
      return "obj";
    case MeshFormat::Ply:
      return "ply";
    case MeshFormat::Stl:
      return "stl";
    case MeshFormat::Gltf:
      return "gltf";
    case MeshFormat::Glb:
      return "glb";
  }
  return "?";
}

PolygonSoup parseMeshBuffer(std::string_view data, MeshFormat format, const std::string& fileName,
                            const MeshReadOptions& options) {
  switch (format) {
    case MeshFormat::Off:
      return parseOff(data, fileName);
    case MeshFormat::Obj:
      return parseObj(data, fileName);
    case MeshFormat::Ply:
      return parsePly(data, fileName);
    case MeshFormat::Stl:
      return parseStl(data, fileName, options.stlWeldTolerance);
    case MeshFormat::Gltf:
    case MeshFormat::Glb:
      return parseGltf(data, fileName, options.externalFilesFolder.empty() ? nullptr : &options.externalFilesFolder);
  }
  throw IoError(fileName, "unknown format");
}

namespace {
// The bytes of a file, read whole into an uninitialised buffer with POSIX read(): no zero-fill
// and no stream layer (121 ms -> ~40 ms CPU for a 30 MB binary PLY in bench_read, the same as a
// memory map). Not mmap: a file truncated by another process while mapped would fault (SIGBUS),
// and a reader must never crash.
class FileBytes {
 public:
  explicit FileBytes(const std::filesystem::path& path) {
#if defined(__unix__) || defined(__APPLE__)
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) {
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd >= 0) {
        struct stat st {};
        if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
          const auto want = static_cast<std::size_t>(st.st_size);
          m_buffer.reset(new char[want > 0 ? want : 1]);
          std::size_t got = 0;
          while (got < want) {
            const ssize_t n = ::read(fd, m_buffer.get() + got, want - got);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;  // shrank while reading: parse what is there (reported as truncated)
            got += static_cast<std::size_t>(n);
          }
          m_size = got;
          m_ok = true;
        }
        ::close(fd);
        if (m_ok) return;
      }
    }
#endif
    m_copy = readFileToString(path);  // throws IoError naming the file
  }
  std::string_view view() const { return m_ok ? std::string_view(m_buffer.get(), m_size) : std::string_view(m_copy); }

 private:
  std::unique_ptr<char[]> m_buffer;
  std::size_t m_size = 0;
  bool m_ok = false;
  std::string m_copy;
};
}  // namespace

MeshFile readMeshFile(const std::filesystem::path& path, const MeshReadOptions& options) {
  const MeshFormat format = meshFormatFromPath(path);
  PolygonSoup soup;
  {
    const FileBytes bytes(path);
    MeshReadOptions o = options;
    if (o.externalFilesFolder.empty()) o.externalFilesFolder = std::filesystem::absolute(path).parent_path();
    soup = parseMeshBuffer(bytes.view(), format, path.string(), o);
  }
  MeshFile file;
  file.format = format;
  try {
    file.mesh = Mesh::fromPolygons(soup, path.stem().string());
  } catch (const InvalidInput& e) {
    throw IoError(path.string(), e.what());
  }
  // Guard the contract: one triangle per fan piece, in file order.
  std::size_t expected = 0;
  for (std::size_t p = 0; p < soup.numPolygons(); ++p)
    expected += soup.polygonOffsets[p + 1] - soup.polygonOffsets[p] - 2;
  if (static_cast<std::size_t>(file.mesh.numFaces()) != expected)
    throw IoError(path.string(), "internal: face count " + std::to_string(file.mesh.numFaces()) +
                                     " differs from the file's " + std::to_string(expected));
  file.polygonLabels = std::move(soup.polygonLabels);
  file.labelNames = std::move(soup.labelNames);
  file.polygonColours = std::move(soup.polygonColours);
  file.vertexColours = std::move(soup.vertexColours);
  file.vertexLabels = std::move(soup.vertexLabels);
  return file;
}

Mesh readMesh(const std::filesystem::path& path, const MeshReadOptions& options) {
  return readMeshFile(path, options).mesh;
}

namespace {
void writeFormat(std::ostream& out, const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  switch (format) {
    case MeshFormat::Off:
      detail::writeOff(out, mesh, options);
      return;
    case MeshFormat::Obj:
      detail::writeObj(out, mesh, options);
      return;
    case MeshFormat::Ply:
      detail::writePly(out, mesh, options);
      return;
    case MeshFormat::Stl:
      detail::writeStl(out, mesh, options);
      return;
    case MeshFormat::Gltf:
    case MeshFormat::Glb:
      detail::writeGltf(out, mesh, options, format == MeshFormat::Glb);
      return;
  }
}
void checkWriteOptions(const Mesh& mesh, const MeshWriteOptions& options, const std::string& where) {
  const auto m = static_cast<std::size_t>(mesh.numFaces());
  if (options.faceLabels && options.faceLabels->size() != m)
    throw IoError(where, "labels have " + std::to_string(options.faceLabels->size()) + " entries for " +
                             std::to_string(m) + " faces");
  if (options.faceColours && options.faceColours->size() != m)
    throw IoError(where, "colours have " + std::to_string(options.faceColours->size()) + " entries for " +
                             std::to_string(m) + " faces");
}
}  // namespace

void writeMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshWriteOptions& options) {
  const MeshFormat format = options.format ? *options.format : meshFormatFromPath(path);
  checkWriteOptions(mesh, options, path.string());
  writeFileAtomically(
      path, [&](std::ostream& out) { writeFormat(out, mesh, format, options); }, true);
}

std::string writeMeshToString(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  checkWriteOptions(mesh, options, "<memory>");
  std::ostringstream out(std::ios::binary);
  writeFormat(out, mesh, format, options);
  return out.str();
}

}  // namespace partscope

// PLY reader/writer: ASCII, binary_little_endian and binary_big_endian.
//
// The reader takes elements and properties in any order (face properties before the index list
// are common, Open4D#22), accepts both `vertex_indices` and `vertex_index`, every scalar type of
// the PLY spec under both spellings (uchar/uint8, ...), and skips unknown properties and elements
// (edge, material, ...) in ASCII and binary bodies alike. Per-face `label` (alias `segment`) and
// red/green/blue, and per-vertex red/green/blue and an integer `label` are kept. Element counts are checked against the
// bytes that follow before anything is reserved; every value read is bounds checked, so a
// malformed file is an IoError naming the line (header, ASCII body) or byte offset (binary body).
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>

#include "mesh/mesh_io.h"
#include "mesh/number_format.h"
#include "mesh/text_scanner.h"

namespace partscope {
using detail::appendInt;
using detail::appendNumber;

namespace {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 1;
}
bool isFloatType(PlyType t) { return t == PlyType::Float32 || t == PlyType::Float64; }

bool typeFromName(std::string_view n, PlyType& t) {
  if (n == "char" || n == "int8")
    t = PlyType::Int8;
  else if (n == "uchar" || n == "uint8")
    t = PlyType::UInt8;
  else if (n == "short" || n == "int16")
    t = PlyType::Int16;
  else if (n == "ushort" || n == "uint16")
    t = PlyType::UInt16;
  else if (n == "int" || n == "int32")
    t = PlyType::Int32;
  else if (n == "uint" || n == "uint32")
    t = PlyType::UInt32;
  else if (n == "float" || n == "float32")
    t = PlyType::Float32;
  else if (n == "double" || n == "float64")
    t = PlyType::Float64;
  else
    return false;
  return true;
}

// What a property is used for; everything else is skipped.
enum class Role : std::uint8_t { Other, X, Y, Z, Red, Green, Blue, Indices, Label };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // scalar type, or the item type of a list
  bool isList = false;
  PlyType countType = PlyType::UInt8;  // list count type
  Role role = Role::Other;
};

enum class ElementKind : std::uint8_t { Other, Vertex, Face };

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  ElementKind kind = ElementKind::Other;
  std::size_t line = 0;  // header line, for messages
};

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

// Range of the integer types, for ASCII values and list counts.
bool inTypeRange(PlyType t, std::int64_t v) {
  switch (t) {
    case PlyType::Int8:
      return v >= -128 && v <= 127;
    case PlyType::UInt8:
      return v >= 0 && v <= 255;
    case PlyType::Int16:
      return v >= -32768 && v <= 32767;
    case PlyType::UInt16:
      return v >= 0 && v <= 65535;
    case PlyType::Int32:
      return v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max();
    case PlyType::UInt32:
      return v >= 0 && v <= std::numeric_limits<std::uint32_t>::max();
    default:
      return true;
  }
}

std::uint8_t colourByte(double v, bool isFloat) {
  // Float colours are 0..1 by convention (MeshLab writes uchar, some tools write float).
  const double c = isFloat ? v * 255.0 + 0.5 : v;
  if (!(c > 0.0)) return 0;  // also NaN (a binary float colour can be anything)
  if (c >= 255.0) return 255;
  return static_cast<std::uint8_t>(c);
}

// A face or vertex label fits an int and is -1 (none) or more; otherwise why not, naming where it is.
bool labelInRange(std::int64_t l) { return l >= -1 && l <= std::numeric_limits<int>::max(); }
std::string labelProblem(const std::string& where, std::int64_t l) {
  return where + " has label " + std::to_string(l) + " (labels are -1 or more)";
}

// Bounds-checked reads from a binary body; errors name the byte offset.
class ByteReader {
 public:
  ByteReader(std::string_view data, std::size_t pos, bool bigEndian, const std::string& file)
      : m_data(data), m_pos(pos), m_big(bigEndian), m_file(file) {}

  [[noreturn]] void fail(const std::string& problem, std::size_t at) const {
    throw IoError(m_file, problem, -1, static_cast<std::int64_t>(at));
  }
  std::size_t position() const { return m_pos; }
  std::size_t left() const { return m_data.size() - m_pos; }
  // A label of a face or vertex (`what` for a value that is no integer, `where` for one out of range).
  int readLabel(PlyType t, const char* what, const std::string& where) {
    const std::size_t at = m_pos;
    const std::int64_t l = readInt(t, what);
    if (!labelInRange(l)) fail(labelProblem(where, l), at);
    return static_cast<int>(l);
  }

  void need(std::size_t n, const char* what) const {
    if (m_data.size() - m_pos < n)
      fail(std::string("file ends inside ") + what + " (" + std::to_string(n) + " bytes needed, " +
               std::to_string(m_data.size() - m_pos) + " left)",
           m_pos);
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    m_pos += n;
  }

  template <typename U>
  U rawUnsigned() {
    U u;
    std::memcpy(&u, m_data.data() + m_pos, sizeof(U));
    m_pos += sizeof(U);
    if constexpr (sizeof(U) > 1) {
      if (m_big != (std::endian::native == std::endian::big)) u = byteswap(u);
    }
    return u;
  }

  // Reads a value of type t (bounds checked) as a double.
  double readDouble(PlyType t, const char* what) {
    need(typeSize(t), what);
    if (t == PlyType::Float32) return std::bit_cast<float>(rawUnsigned<std::uint32_t>());
    if (t == PlyType::Float64) return std::bit_cast<double>(rawUnsigned<std::uint64_t>());
    return static_cast<double>(rawInteger(t));
  }
  // Reads an integer value; float types must hold an integral value.
  std::int64_t readInt(PlyType t, const char* what) {
    const std::size_t at = m_pos;
    if (t != PlyType::Float32 && t != PlyType::Float64) {
      need(typeSize(t), what);
      return rawInteger(t);
    }
    const double v = readDouble(t, what);
    if (!(std::abs(v) < 9.0e15) || v != std::floor(v))
      fail(std::string(what) + " is not an integer (" + std::to_string(v) + ")", at);
    return static_cast<std::int64_t>(v);
  }

 private:
  // An integer type's value at the cursor (the caller checked the bounds). Pre: t is an integer type.
  std::int64_t rawInteger(PlyType t) {
    switch (t) {
      case PlyType::Int8:
        return static_cast<std::int8_t>(rawUnsigned<std::uint8_t>());
      case PlyType::UInt8:
        return rawUnsigned<std::uint8_t>();
      case PlyType::Int16:
        return static_cast<std::int16_t>(rawUnsigned<std::uint16_t>());
      case PlyType::UInt16:
        return rawUnsigned<std::uint16_t>();
      case PlyType::Int32:
        return static_cast<std::int32_t>(rawUnsigned<std::uint32_t>());
      case PlyType::UInt32:
        return rawUnsigned<std::uint32_t>();
      case PlyType::Float32:
      case PlyType::Float64:
        break;
    }
    return 0;
  }

  template <typename U>
  static U byteswap(U u) {
    if constexpr (sizeof(U) == 2)
      return static_cast<U>(__builtin_bswap16(u));
    else if constexpr (sizeof(U) == 4)
      return __builtin_bswap32(u);
    else
      return __builtin_bswap64(u);
  }
  std::string_view m_data;
  std::size_t m_pos;
  bool m_big;
  const std::string& m_file;
};

// Receives the values of the vertex and face elements, whatever the body encoding.
struct SoupBuilder {
  PolygonSoup soup;
  std::uint64_t numVertices = 0;
  bool hasFaceLabels = false, hasFaceColours = false, hasVertexColours = false, hasVertexLabels = false;
};

// Token on the current header line, or empty when the line has no more.
std::string_view headerToken(TextScanner& s) { return s.moreOnLine() ? s.rawToken() : std::string_view{}; }

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t bodyStart = 0;
  std::vector<std::string> comments;  // the text of each comment line, in order
};

PlyHeader parseHeader(TextScanner& s, std::string_view data) {
  PlyHeader h;
  if (data.substr(0, 3) != "ply") s.fail("not a PLY file (missing 'ply' magic)");
  s.setPosition(3);
  if (s.moreOnLine()) s.fail("unexpected text after 'ply' magic");
  s.skipLine();
  bool haveFormat = false;
  for (;;) {
    if (s.atEnd()) s.fail("file ends inside the header (no end_header)");
    const std::string_view kw = headerToken(s);
    if (kw.empty()) {  // blank header line
      s.skipLine();
      continue;
    }
    if (kw == "comment" || kw == "obj_info") {
      if (kw == "comment" && s.moreOnLine()) h.comments.emplace_back(s.restOfLine());
      s.skipLine();
      continue;
    }
    if (kw == "format") {
      const std::string_view f = headerToken(s);
      const std::string_view version = headerToken(s);
      if (f == "ascii")
        h.format = PlyFormat::Ascii;
      else if (f == "binary_little_endian")
        h.format = PlyFormat::BinaryLittle;
      else if (f == "binary_big_endian")
        h.format = PlyFormat::BinaryBig;
      else
        s.fail("unknown PLY format '" + std::string(f.substr(0, 40)) + "'");
      if (version.empty() || version[0] != '1')
        s.fail("unsupported PLY version '" + std::string(version.substr(0, 20)) + "'");
      if (haveFormat) s.fail("second format line");
      haveFormat = true;
    } else if (kw == "element") {
      PlyElement e;
      e.line = s.line();
      e.name = std::string(headerToken(s));
      const std::string_view count = headerToken(s);
      if (e.name.empty() || count.empty()) s.fail("element line needs a name and a count");
      const std::int64_t c = s.parseInt(count, "element count");
      if (c < 0) s.fail("negative count for element '" + e.name + "'");
      e.count = static_cast<std::uint64_t>(c);
      for (const PlyElement& o : h.elements)
        if (o.name == e.name) s.fail("element '" + e.name + "' declared twice");
      if (e.name == "vertex")
        e.kind = ElementKind::Vertex;
      else if (e.name == "face")
        e.kind = ElementKind::Face;
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) s.fail("property before any element");
      PlyProperty p;
      std::string_view type = headerToken(s);
      if (type == "list") {
        p.isList = true;
        if (!typeFromName(headerToken(s), p.countType)) s.fail("unknown list count type");
        type = headerToken(s);
      }
      if (!typeFromName(type, p.type)) s.fail("unknown property type '" + std::string(type.substr(0, 40)) + "'");
      p.name = std::string(headerToken(s));
      if (p.name.empty()) s.fail("property without a name");
      PlyElement& e = h.elements.back();
      for (const PlyProperty& o : e.properties)
        if (o.name == p.name) s.fail("property '" + p.name + "' declared twice in element '" + e.name + "'");
      const std::string& n = p.name;
      if (e.kind == ElementKind::Vertex && !p.isList) {
        if (n == "x")
          p.role = Role::X;
        else if (n == "y")
          p.role = Role::Y;
        else if (n == "z")
          p.role = Role::Z;
        else if (n == "red" || n == "diffuse_red")
          p.role = Role::Red;
        else if (n == "green" || n == "diffuse_green")
          p.role = Role::Green;
        else if (n == "blue" || n == "diffuse_blue")
          p.role = Role::Blue;
        else if (n == "label" && !isFloatType(p.type))
          p.role = Role::Label;  // per-vertex labels (ScanNet's labels.ply, point annotation tools)
      } else if (e.kind == ElementKind::Face) {
        if (p.isList && (n == "vertex_indices" || n == "vertex_index")) {
          p.role = Role::Indices;
        } else if (!p.isList) {
          if (n == "label" || n == "segment")
            p.role = Role::Label;
          else if (n == "red" || n == "diffuse_red")
            p.role = Role::Red;
          else if (n == "green" || n == "diffuse_green")
            p.role = Role::Green;
          else if (n == "blue" || n == "diffuse_blue")
            p.role = Role::Blue;
        }
      }
      // One property per role in an element, the first one declared (vertex_indices and vertex_index, label and
      // segment, red and diffuse_red name the same thing): the others are read and skipped.
      for (const PlyProperty& o : e.properties)
        if (p.role != Role::Other && o.role == p.role) p.role = Role::Other;
      e.properties.push_back(std::move(p));
    } else if (kw == "end_header") {
      if (s.moreOnLine()) s.fail("unexpected text after end_header");
      s.skipLine();
      h.bodyStart = s.position();
      break;
    } else {
      s.fail("unknown PLY header line '" + std::string(kw.substr(0, 40)) + "'");
    }
    if (s.moreOnLine()) s.fail("unexpected text at the end of a header line");
    s.skipLine();
  }
  if (!haveFormat) s.fail("PLY header has no format line");
  return h;
}

// Checks the header's elements (required properties, counts that fit the file) and reserves.
// pointsOnly: a point cloud (no face element) is read as its vertices.
void prepare(const PlyHeader& h, std::string_view data, const std::string& file, SoupBuilder& b,
             bool pointsOnly = false) {
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  const std::size_t left = data.size() - h.bodyStart;
  const bool binary = h.format != PlyFormat::Ascii;
  for (const PlyElement& e : h.elements) {
    // Smallest encoding of one record: binary = fixed bytes + list counts; ASCII = one character
    // and one separator per value. A property-less element still gets 1 byte so a huge count
    // cannot spin the body loop.
    std::size_t minBytes = 0;
    for (const PlyProperty& p : e.properties) minBytes += binary ? typeSize(p.isList ? p.countType : p.type) : 2;
    detail::checkClaimedCount(e.count, left, std::max<std::size_t>(minBytes, 1), "'" + e.name + "' elements", file);
    if (e.kind == ElementKind::Vertex) vertex = &e;
    if (e.kind == ElementKind::Face) face = &e;
  }
  if (!vertex) throw IoError(file, "PLY file has no vertex element");
  if (!face && !pointsOnly) throw IoError(file, "PLY file has no face element (a point cloud is not a mesh)");
  bool x = false, y = false, z = false;
  int vColours = 0, fColours = 0;
  for (const PlyProperty& p : vertex->properties) {
    x = x || p.role == Role::X;
    y = y || p.role == Role::Y;
    z = z || p.role == Role::Z;
    vColours += p.role == Role::Red || p.role == Role::Green || p.role == Role::Blue;
    b.hasVertexLabels = b.hasVertexLabels || p.role == Role::Label;
  }
  if (!x || !y || !z)
    throw IoError(file, "vertex element lacks an x, y or z property", static_cast<std::int64_t>(vertex->line));
  bool indices = false;
  if (face)
    for (const PlyProperty& p : face->properties) {
      indices = indices || p.role == Role::Indices;
      b.hasFaceLabels = b.hasFaceLabels || p.role == Role::Label;
      fColours += p.role == Role::Red || p.role == Role::Green || p.role == Role::Blue;
    }
  if (face && !indices)
    throw IoError(file, "face element has no vertex_indices list", static_cast<std::int64_t>(face->line));
  const std::uint64_t faceCount = face ? face->count : 0;
  if (vertex->count > std::numeric_limits<std::uint32_t>::max() ||
      faceCount > std::numeric_limits<std::uint32_t>::max() / 4)
    throw IoError(file, "too many elements for PartScope's 32-bit indices");
  b.hasVertexColours = vColours == 3;
  b.hasFaceColours = fColours == 3;
  b.numVertices = vertex->count;
  const auto nv = static_cast<std::size_t>(vertex->count);
  const auto nf = static_cast<std::size_t>(faceCount);
  b.soup.positions.resize(nv * 3);
  b.soup.polygonOffsets.reserve(nf + 1);
  b.soup.polygonIndices.reserve(nf * 3);
  if (b.hasFaceLabels) b.soup.polygonLabels.reserve(nf);
  if (b.hasFaceColours) b.soup.polygonColours.reserve(nf);
  if (b.hasVertexColours) b.soup.vertexColours.resize(nv, Rgb{0, 0, 0});
  if (b.hasVertexLabels) b.soup.vertexLabels.resize(nv, -1);
}

std::string faceWhere(std::uint64_t f) { return "face " + std::to_string(f); }

void parseBinaryBody(const PlyHeader& h, std::string_view data, const std::string& file, SoupBuilder& b) {
  ByteReader r(data, h.bodyStart, h.format == PlyFormat::BinaryBig, file);
  PolygonSoup& soup = b.soup;
  for (const PlyElement& e : h.elements) {
    if (e.kind == ElementKind::Vertex) {
      for (std::uint64_t v = 0; v < e.count; ++v) {
        double* pos = soup.positions.data() + v * 3;
        for (const PlyProperty& p : e.properties) {
          if (p.isList) {
            const std::size_t at = r.position();
            const std::int64_t n = r.readInt(p.countType, "a vertex list count");
            if (n < 0) r.fail("negative list count", at);
            r.skip(static_cast<std::size_t>(n) * typeSize(p.type), "a vertex list");
            continue;
          }
          switch (p.role) {
            case Role::X:
            case Role::Y:
            case Role::Z: {
              const std::size_t at = r.position();
              const double c = r.readDouble(p.type, "vertex coordinates");
              if (!std::isfinite(c)) r.fail("vertex " + std::to_string(v) + " has a non-finite coordinate", at);
              pos[static_cast<int>(p.role) - static_cast<int>(Role::X)] = c;
              break;
            }
            case Role::Red:
            case Role::Green:
            case Role::Blue: {
              const double c = r.readDouble(p.type, "a vertex colour");
              if (b.hasVertexColours)
                soup.vertexColours[v][static_cast<int>(p.role) - static_cast<int>(Role::Red)] =
                    colourByte(c, isFloatType(p.type));
              break;
            }
            case Role::Label: {
              soup.vertexLabels[v] = r.readLabel(p.type, "a vertex label", "vertex " + std::to_string(v));
              break;
            }
            default:
              r.skip(typeSize(p.type), "a vertex property");
          }
        }
      }
    } else if (e.kind == ElementKind::Face) {
      for (std::uint64_t f = 0; f < e.count; ++f) {
        Rgb colour{0, 0, 0};
        for (const PlyProperty& p : e.properties) {
          const std::size_t at = r.position();
          if (p.isList) {
            const std::int64_t n = r.readInt(p.countType, "a face list count");
            if (p.role != Role::Indices) {
              if (n < 0) r.fail("negative list count", at);
              r.skip(static_cast<std::size_t>(n) * typeSize(p.type), "a face list");
              continue;
            }
            if (n < 3) r.fail(faceWhere(f) + " has " + std::to_string(n) + " corners (at least 3 needed)", at);
            const std::size_t item = typeSize(p.type);
            r.need(static_cast<std::size_t>(n) * item, "a face's index list");
            for (std::int64_t i = 0; i < n; ++i) {
              const std::size_t iat = r.position();
              const std::int64_t idx = r.readInt(p.type, "a vertex index");
              if (idx < 0 || static_cast<std::uint64_t>(idx) >= b.numVertices)
                r.fail(faceWhere(f) + " refers to vertex " + std::to_string(idx) + " (there are " +
                           std::to_string(b.numVertices) + ")",
                       iat);
              soup.polygonIndices.push_back(static_cast<std::uint32_t>(idx));
            }
            soup.closePolygon();
            continue;
          }
          switch (p.role) {
            case Role::Label: {
              soup.polygonLabels.push_back(r.readLabel(p.type, "a face label", faceWhere(f)));
              break;
            }
            case Role::Red:
            case Role::Green:
            case Role::Blue:
              colour[static_cast<int>(p.role) - static_cast<int>(Role::Red)] =
                  colourByte(r.readDouble(p.type, "a face colour"), isFloatType(p.type));
              break;
            default:
              r.skip(typeSize(p.type), "a face property");
          }
        }
        if (b.hasFaceColours) soup.polygonColours.push_back(colour);
      }
    } else {
      // Unknown element: fixed-size records are skipped in one step, lists item by item.
      bool fixed = true;
      std::size_t recordBytes = 0;
      for (const PlyProperty& p : e.properties) {
        fixed = fixed && !p.isList;
        recordBytes += typeSize(p.type);
      }
      if (fixed) {
        if (recordBytes && e.count > r.left() / recordBytes)
          r.fail("file ends inside element '" + e.name + "'", r.position());
        r.skip(static_cast<std::size_t>(e.count) * recordBytes, "an element");
        continue;
      }
      for (std::uint64_t i = 0; i < e.count; ++i)
        for (const PlyProperty& p : e.properties) {
          if (p.isList) {
            const std::size_t at = r.position();
            const std::int64_t n = r.readInt(p.countType, "a list count");
            if (n < 0) r.fail("negative list count", at);
            if (static_cast<std::uint64_t>(n) > r.left()) r.fail("list longer than the file", at);
            r.skip(static_cast<std::size_t>(n) * typeSize(p.type), "a list");
          } else {
            r.skip(typeSize(p.type), "a property");
          }
        }
    }
  }
}

// ASCII body: values are whitespace separated; records normally one per line (not required).
class AsciiBody {
 public:
  AsciiBody(TextScanner& s) : m_s(s) {}
  std::string_view next(const char* what) {
    const std::string_view t = m_s.token();
    if (t.empty()) m_s.fail(std::string("file ends while reading ") + what);
    return t;
  }
  double readDouble(PlyType t, const char* what) {
    const std::string_view tok = next(what);
    if (!isFloatType(t)) return static_cast<double>(intValue(tok, t, what));
    return m_s.parseDouble(tok, what);
  }
  std::int64_t readInt(PlyType t, const char* what) { return intValue(next(what), t, what); }
  int readLabel(PlyType t, const char* what, const std::string& where) {  // as ByteReader's
    const std::int64_t l = readInt(t, what);
    if (!labelInRange(l)) fail(labelProblem(where, l));
    return static_cast<int>(l);
  }
  [[noreturn]] void fail(const std::string& problem) const { m_s.fail(problem); }

 private:
  std::int64_t intValue(std::string_view tok, PlyType t, const char* what) {
    std::int64_t v = 0;
    const char* b = tok.data();
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) {
      // Some writers print integral values of int properties as "3.0".
      const double d = m_s.parseDouble(tok, what);
      if (!(std::abs(d) < 9.0e15) || d != std::floor(d))
        m_s.fail(std::string(what) + " is not an integer ('" + std::string(tok.substr(0, 40)) + "')");
      v = static_cast<std::int64_t>(d);
    }
    if (!inTypeRange(t, v)) m_s.fail(std::string(what) + " " + std::to_string(v) + " is out of range for its type");
    return v;
  }
  TextScanner& m_s;
};

void parseAsciiBody(const PlyHeader& h, TextScanner& s, SoupBuilder& b) {
  AsciiBody r(s);
  PolygonSoup& soup = b.soup;
  for (const PlyElement& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Rgb colour{0, 0, 0};
      for (const PlyProperty& p : e.properties) {
        if (p.isList) {
          const std::int64_t n = r.readInt(p.countType, "a list count");
          if (e.kind == ElementKind::Face && p.role == Role::Indices) {
            if (n < 3) r.fail(faceWhere(i) + " has " + std::to_string(n) + " corners (at least 3 needed)");
            for (std::int64_t k = 0; k < n; ++k) {
              const std::int64_t idx = r.readInt(p.type, "a vertex index");
              if (idx < 0 || static_cast<std::uint64_t>(idx) >= b.numVertices)
                r.fail(faceWhere(i) + " refers to vertex " + std::to_string(idx) + " (there are " +
                       std::to_string(b.numVertices) + ")");
              soup.polygonIndices.push_back(static_cast<std::uint32_t>(idx));
            }
            soup.closePolygon();
          } else {
            if (n < 0) r.fail("negative list count");
            if (static_cast<std::uint64_t>(n) > s.data().size() - s.position()) r.fail("list longer than the file");
            for (std::int64_t k = 0; k < n; ++k) r.next("a list item");
          }
          continue;
        }
        if (e.kind == ElementKind::Vertex) {
          switch (p.role) {
            case Role::X:
            case Role::Y:
            case Role::Z:
              soup.positions[i * 3 + static_cast<std::size_t>(static_cast<int>(p.role) - static_cast<int>(Role::X))] =
                  r.readDouble(p.type, "a vertex coordinate");
              continue;
            case Role::Red:
            case Role::Green:
            case Role::Blue: {
              const double c = r.readDouble(p.type, "a vertex colour");
              if (b.hasVertexColours)
                soup.vertexColours[i][static_cast<int>(p.role) - static_cast<int>(Role::Red)] =
                    colourByte(c, isFloatType(p.type));
              continue;
            }
            case Role::Label: {
              soup.vertexLabels[i] = r.readLabel(p.type, "a vertex label", "vertex " + std::to_string(i));
              continue;
            }
            default:
              break;
          }
        } else if (e.kind == ElementKind::Face) {
          switch (p.role) {
            case Role::Label: {
              soup.polygonLabels.push_back(r.readLabel(p.type, "a face label", faceWhere(i)));
              continue;
            }
            case Role::Red:
            case Role::Green:
            case Role::Blue:
              colour[static_cast<int>(p.role) - static_cast<int>(Role::Red)] =
                  colourByte(r.readDouble(p.type, "a face colour"), isFloatType(p.type));
              continue;
            default:
              break;
          }
        }
        r.next("a property value");  // unused scalar: skipped, not validated
      }
      if (e.kind == ElementKind::Face && b.hasFaceColours) soup.polygonColours.push_back(colour);
    }
  }
}

// Little-endian append helpers for the binary writer.
template <typename T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

bool plyHeaderHasFaceLabels(std::string_view data) {
  const std::string name = "PLY header";
  try {
    TextScanner s(data, name, '\0');
    const PlyHeader h = parseHeader(s, data);
    for (const PlyElement& e : h.elements)
      if (e.kind == ElementKind::Face)
        for (const PlyProperty& p : e.properties)
          if (p.role == Role::Label) return true;
  } catch (const Error&) {
  }
  return false;
}

namespace {
PolygonSoup parsePlyBody(std::string_view data, const std::string& fileName, bool pointsOnly,
                         std::vector<std::string>* comments) {
  TextScanner s(data, fileName, '\0');
  const PlyHeader h = parseHeader(s, data);
  SoupBuilder b;
  prepare(h, data, fileName, b, pointsOnly);
  if (h.format == PlyFormat::Ascii)
    parseAsciiBody(h, s, b);
  else
    parseBinaryBody(h, data, fileName, b);
  if (comments) *comments = h.comments;
  return std::move(b.soup);
}
}  // namespace

PolygonSoup parsePly(std::string_view data, const std::string& fileName) {
  return parsePlyBody(data, fileName, false, nullptr);
}

PolygonSoup parsePlyPoints(std::string_view data, const std::string& fileName, std::vector<std::string>* comments) {
  return parsePlyBody(data, fileName, true, comments);
}

namespace detail {
void writePly(std::ostream& out, const Mesh& mesh, const MeshWriteOptions& options) {
  const auto& V = mesh.vertices();
  const auto& F = mesh.faces();
  const auto m = static_cast<std::size_t>(mesh.numFaces());
  const bool labels = options.faceLabels && options.faceLabels->size() == m;
  const bool colours = options.faceColours && options.faceColours->size() == m;
  const bool vertexLabels =
      options.vertexLabels && options.vertexLabels->size() == static_cast<std::size_t>(mesh.numVertices());
  std::string text = "ply\nformat ";
  text += options.binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  text += "comment written by PartScope\n";
  text += "element vertex " + std::to_string(mesh.numVertices()) + "\n";
  // Doubles so that a round trip is exact (PartScope's meshes are double precision).
  text += "property double x\nproperty double y\nproperty double z\n";
  if (vertexLabels) text += "property int label\n";
  text += "element face " + std::to_string(m) + "\n";
  text += "property list uchar int vertex_indices\n";
  if (labels) text += "property int label\n";
  if (colours) text += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  text += "end_header\n";
  out.write(text.data(), static_cast<std::streamsize>(text.size()));

  // The body is built in chunks: one stream write per ~1 MB instead of one per value.
  std::string buf;
  buf.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (force || buf.size() > (1u << 20) - 256) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const auto label = [&] { return static_cast<std::int32_t>((*options.vertexLabels)[static_cast<std::size_t>(v)]); };
    if (options.binary) {
      for (int k = 0; k < 3; ++k) put(buf, V(v, k));
      if (vertexLabels) put(buf, label());
    } else {
      for (int k = 0; k < 3; ++k) {
        if (k) buf += ' ';
        appendNumber(buf, V(v, k), options.precision);
      }
      if (vertexLabels) buf += ' ' + std::to_string(label());
      buf += '\n';
    }
    flush(false);
  }
  for (std::size_t f = 0; f < m; ++f) {
    const auto fi = static_cast<Eigen::Index>(f);
    if (options.binary) {
      put(buf, std::uint8_t{3});
      for (int k = 0; k < 3; ++k) put(buf, static_cast<std::int32_t>(F(fi, k)));
      if (labels) put(buf, static_cast<std::int32_t>((*options.faceLabels)[f]));
      if (colours)
        for (int k = 0; k < 3; ++k) put(buf, (*options.faceColours)[f][static_cast<std::size_t>(k)]);
    } else {
      buf += '3';
      for (int k = 0; k < 3; ++k) {
        buf += ' ';
        appendInt(buf, F(fi, k));
      }
      if (labels) {
        buf += ' ';
        appendInt(buf, (*options.faceLabels)[f]);
      }
      if (colours)
        for (int k = 0; k < 3; ++k) {
          buf += ' ';
          appendInt(buf, (*options.faceColours)[f][static_cast<std::size_t>(k)]);
        }
      buf += '\n';
    }
    flush(false);
  }
  flush(true);
}
}  // namespace detail

}  // namespace partscope

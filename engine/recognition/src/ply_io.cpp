#include "superion/recognition/ply_io.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace superion::recognition {

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool scalar_from_name(const std::string& name, Scalar& s) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::int8},     {"int8", Scalar::int8},       {"uchar", Scalar::uint8},  {"uint8", Scalar::uint8},
      {"short", Scalar::int16},   {"int16", Scalar::int16},     {"ushort", Scalar::uint16}, {"uint16", Scalar::uint16},
      {"int", Scalar::int32},     {"int32", Scalar::int32},     {"uint", Scalar::uint32},  {"uint32", Scalar::uint32},
      {"float", Scalar::float32}, {"float32", Scalar::float32}, {"double", Scalar::float64}, {"float64", Scalar::float64}};
  for (const auto& [n, v] : kNames) {
    if (name == n) {
      s = v;
      return true;
    }
  }
  return false;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::uint8;
  Scalar type = Scalar::float32;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

// Reads values from the body, ascii or binary little-endian, never past the end.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, std::size_t offset, bool binary) : bytes_(bytes), pos_(offset), binary_(binary) {}

  bool read(Scalar type, double& value) {
    return binary_ ? read_binary(type, value) : read_ascii(value);
  }

 private:
  template <class T>
  bool take(double& value) {
    if (bytes_.size() - pos_ < sizeof(T)) return false;
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));  // the host is little-endian (x86, arm64)
    pos_ += sizeof(T);
    value = static_cast<double>(v);
    return true;
  }
  bool read_binary(Scalar type, double& value) {
    switch (type) {
      case Scalar::int8: return take<std::int8_t>(value);
      case Scalar::uint8: return take<std::uint8_t>(value);
      case Scalar::int16: return take<std::int16_t>(value);
      case Scalar::uint16: return take<std::uint16_t>(value);
      case Scalar::int32: return take<std::int32_t>(value);
      case Scalar::uint32: return take<std::uint32_t>(value);
      case Scalar::float32: return take<float>(value);
      case Scalar::float64: return take<double>(value);
    }
    return false;
  }
  bool read_ascii(double& value) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_])) != 0) ++pos_;
    if (pos_ >= bytes_.size()) return false;
    // strtod needs a terminated token; copy it (tokens are short).
    std::size_t end = pos_;
    while (end < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[end])) == 0) ++end;
    if (end - pos_ > 64) return false;
    char token[65];
    std::memcpy(token, bytes_.data() + pos_, end - pos_);
    token[end - pos_] = '\0';
    char* stop = nullptr;
    value = std::strtod(token, &stop);
    if (stop == token || *stop != '\0') return false;
    pos_ = end;
    return true;
  }

  const std::string& bytes_;
  std::size_t pos_;
  bool binary_;
};

constexpr std::size_t kMaxElements = 100'000'000;

}  // namespace

Result<Mesh> parse_ply(const std::string& bytes) {
  const std::size_t header_end = bytes.find("end_header");
  if (bytes.compare(0, 3, "ply") != 0 || header_end == std::string::npos) {
    return Result<Mesh>::error("not a PLY file (no 'ply' magic or no end_header)");
  }
  std::size_t body = bytes.find('\n', header_end);
  if (body == std::string::npos) return Result<Mesh>::error("PLY header is not terminated by a newline");
  ++body;

  std::istringstream header(bytes.substr(0, header_end));
  std::string line;
  bool binary = false;
  bool have_format = false;
  std::vector<Element> elements;
  int line_no = 0;
  while (std::getline(header, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty() || keyword == "ply" || keyword == "comment" || keyword == "obj_info") continue;
    const std::string where = "PLY header line " + std::to_string(line_no) + ": ";
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format == "ascii") {
        binary = false;
      } else if (format == "binary_little_endian") {
        binary = true;
      } else {
        return Result<Mesh>::error(where + "unsupported format '" + format + "' (ascii or binary_little_endian)");
      }
      have_format = true;
    } else if (keyword == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (e.name.empty() || count < 0 || static_cast<unsigned long long>(count) > kMaxElements) {
        return Result<Mesh>::error(where + "bad element declaration '" + line + "'");
      }
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) return Result<Mesh>::error(where + "property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type;
        std::string item_type;
        words >> count_type >> item_type >> p.name;
        p.is_list = true;
        if (!scalar_from_name(count_type, p.count_type) || !scalar_from_name(item_type, p.type)) {
          return Result<Mesh>::error(where + "unknown list types in '" + line + "'");
        }
      } else {
        words >> p.name;
        if (!scalar_from_name(type, p.type)) return Result<Mesh>::error(where + "unknown property type '" + type + "'");
      }
      if (p.name.empty()) return Result<Mesh>::error(where + "property without a name");
      elements.back().properties.push_back(p);
    } else {
      return Result<Mesh>::error(where + "unknown keyword '" + keyword + "'");
    }
  }
  if (!have_format) return Result<Mesh>::error("PLY header has no format line");

  Mesh mesh;
  BodyReader reader(bytes, body, binary);
  std::size_t vertex_count = 0;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1};
    // An element without properties stores nothing; one with properties takes at least a byte
    // (binary) or a character (ascii) per item: refuse absurd counts before allocating or looping.
    if (e.properties.empty() && !is_vertex) continue;
    if (e.count > bytes.size() - body) {
      return Result<Mesh>::error("PLY body ends early: too short for " + std::to_string(e.count) + " '" + e.name +
                                 "' elements");
    }
    if (is_vertex) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const auto& name = e.properties[k].name;
        if (name == "x") xyz[0] = static_cast<int>(k);
        if (name == "y") xyz[1] = static_cast<int>(k);
        if (name == "z") xyz[2] = static_cast<int>(k);
      }
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) return Result<Mesh>::error("PLY vertex element lacks x, y or z");
      mesh.vertices.reserve(e.count);
      vertex_count = e.count;
    }
    for (std::size_t i = 0; i < e.count; ++i) {
      Eigen::Vector3f v = Eigen::Vector3f::Zero();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.is_list) {
          double value = 0.0;
          if (!reader.read(p.type, value)) {
            return Result<Mesh>::error("PLY body ends early or is malformed in element '" + e.name + "' #" +
                                       std::to_string(i));
          }
          for (int axis = 0; axis < 3; ++axis) {
            if (!is_vertex || xyz[axis] != static_cast<int>(k)) continue;
            // A double beyond float's range would make the cast undefined (and the model useless).
            if (!(std::abs(value) <= double(std::numeric_limits<float>::max()))) {
              return Result<Mesh>::error("PLY vertex #" + std::to_string(i) + " has a coordinate that is not a finite float");
            }
            v[axis] = static_cast<float>(value);
          }
          continue;
        }
        double count_value = 0.0;
        // Written so that NaN (a float count type) fails too: the cast below would be undefined.
        if (!reader.read(p.count_type, count_value) || !(count_value >= 0.0 && count_value <= 1000.0)) {
          return Result<Mesh>::error("PLY list in element '" + e.name + "' #" + std::to_string(i) + " is malformed");
        }
        const auto count = static_cast<int>(count_value);
        std::vector<int> ids(static_cast<std::size_t>(count));
        for (int j = 0; j < count; ++j) {
          double id = 0.0;
          if (!reader.read(p.type, id)) return Result<Mesh>::error("PLY body ends early in a face list");
          // Out of int's range (or NaN) is no vertex; the cast would be undefined.
          ids[static_cast<std::size_t>(j)] = id >= 0.0 && id <= 2147483647.0 ? static_cast<int>(id) : -1;
        }
        if (!is_face || (p.name != "vertex_indices" && p.name != "vertex_index")) continue;
        for (int id : ids) {
          if (id < 0 || static_cast<std::size_t>(id) >= vertex_count) {
            return Result<Mesh>::error("PLY face #" + std::to_string(i) + " refers to vertex " + std::to_string(id) +
                                       " of " + std::to_string(vertex_count));
          }
        }
        for (int j = 1; j + 1 < count; ++j) {
          mesh.triangles.emplace_back(ids[0], ids[static_cast<std::size_t>(j)], ids[static_cast<std::size_t>(j + 1)]);
        }
      }
      if (is_vertex) {
        if (!v.allFinite()) return Result<Mesh>::error("PLY vertex #" + std::to_string(i) + " is not finite");
        mesh.vertices.push_back(v);
      }
    }
  }
  if (mesh.vertices.empty()) return Result<Mesh>::error("PLY file has no vertices");
  return mesh;
}

Result<Mesh> read_ply(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<Mesh>::error("cannot open " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Result<Mesh> mesh = parse_ply(buffer.str());
  if (!mesh) return Result<Mesh>::error(path.string() + ": " + mesh.error());
  return mesh;
}

Status write_ply(const std::filesystem::path& path, const Mesh& mesh, const std::string& comment) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Status::error("cannot write " + path.string());
  out << "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) out << "comment " << comment << "\n";
  out << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (!mesh.triangles.empty()) out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\n";
  out << "end_header\n";
  for (const auto& v : mesh.vertices) out.write(reinterpret_cast<const char*>(v.data()), 3 * sizeof(float));
  for (const auto& f : mesh.triangles) {
    const std::uint8_t n = 3;
    out.write(reinterpret_cast<const char*>(&n), 1);
    out.write(reinterpret_cast<const char*>(f.data()), 3 * sizeof(int));
  }
  out.close();
  if (!out) return Status::error("error while writing " + path.string());
  return Status::ok();
}

}  // namespace superion::recognition

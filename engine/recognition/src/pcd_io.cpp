#include "superion/recognition/pcd_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace superion::recognition {

namespace {

constexpr std::size_t kMaxPoints = 200'000'000;

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // in a binary record
};

struct Header {
  std::vector<Field> fields;
  std::size_t width = 0;
  std::size_t height = 1;
  std::size_t points = 0;
  std::string data;
  std::size_t body = 0;  // offset of the data in the file
  bool has_points = false;
};

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  std::string s;
  while (in >> s) w.push_back(s);
  return w;
}

bool to_size(const std::string& s, std::size_t& out) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || s[0] == '-') return false;
  out = static_cast<std::size_t>(v);
  return true;
}

Result<Header> parse_header(const std::string& bytes) {
  Header h;
  std::size_t pos = 0;
  std::vector<std::string> sizes;
  std::vector<std::string> types;
  std::vector<std::string> counts;
  int line_no = 0;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.size() > 4096) return Result<Header>::error("PCD header line " + std::to_string(line_no) + " is too long: not a PCD file");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = words_of(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string& key = w[0];
    const std::string where = "PCD header line " + std::to_string(line_no) + " (" + key + "): ";
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      for (std::size_t i = 1; i < w.size(); ++i) h.fields.push_back({w[i]});
    } else if (key == "SIZE") {
      sizes.assign(w.begin() + 1, w.end());
    } else if (key == "TYPE") {
      types.assign(w.begin() + 1, w.end());
    } else if (key == "COUNT") {
      counts.assign(w.begin() + 1, w.end());
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      std::size_t v = 0;
      if (w.size() != 2 || !to_size(w[1], v) || v > kMaxPoints) return Result<Header>::error(where + "expected a count");
      (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = v;
      if (key == "POINTS") h.has_points = true;
    } else if (key == "DATA") {
      if (w.size() != 2) return Result<Header>::error(where + "expected ascii, binary or binary_compressed");
      h.data = w[1];
      h.body = pos;
      break;
    } else {
      return Result<Header>::error(where + "unknown keyword: not a PCD file");
    }
  }
  if (h.data.empty()) return Result<Header>::error("no DATA line: not a PCD file");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    return Result<Header>::error("PCD DATA '" + h.data + "' is not ascii, binary or binary_compressed");
  }
  if (h.fields.empty()) return Result<Header>::error("PCD header has no FIELDS");
  if (counts.empty()) counts.assign(h.fields.size(), "1");
  if (sizes.size() != h.fields.size() || types.size() != h.fields.size() || counts.size() != h.fields.size()) {
    return Result<Header>::error("PCD header: FIELDS, SIZE, TYPE and COUNT have different lengths");
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    Field& f = h.fields[i];
    std::size_t size = 0;
    std::size_t count = 0;
    if (!to_size(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8) || types[i].size() != 1 ||
        (types[i][0] != 'F' && types[i][0] != 'I' && types[i][0] != 'U') || !to_size(counts[i], count) || count < 1 ||
        count > 100000) {
      return Result<Header>::error("PCD field '" + f.name + "' has a bad SIZE, TYPE or COUNT");
    }
    f.size = static_cast<int>(size);
    f.type = types[i][0];
    f.count = static_cast<int>(count);
    f.offset = offset;
    offset += size * count;
  }
  if (!h.has_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points) {
    return Result<Header>::error("PCD header: WIDTH x HEIGHT = " + std::to_string(h.width * h.height) +
                                 " differs from POINTS = " + std::to_string(h.points));
  }
  return h;
}

double read_value(const unsigned char* p, const Field& f) {
  if (f.type == 'F' && f.size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  if (f.type == 'F' && f.size == 8) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, p, static_cast<std::size_t>(f.size));  // little-endian host
  if (f.type == 'U') return static_cast<double>(u);
  const int bits = 8 * f.size;
  const std::int64_t s = bits == 64 ? static_cast<std::int64_t>(u)
                                    : static_cast<std::int64_t>(u << (64 - bits)) >> (64 - bits);
  return static_cast<double>(s);
}

}  // namespace

bool lzf_decompress(const unsigned char* in, std::size_t in_size, unsigned char* out, std::size_t out_size) {
  const unsigned char* ip = in;
  const unsigned char* const in_end = in + in_size;
  unsigned char* op = out;
  unsigned char* const out_end = out + out_size;
  while (ip < in_end) {
    std::size_t ctrl = *ip++;
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (static_cast<std::size_t>(in_end - ip) < len || static_cast<std::size_t>(out_end - op) < len) return false;
      std::memcpy(op, ip, len);
      op += len;
      ip += len;
      continue;
    }
    std::size_t len = ctrl >> 5;  // a back reference
    std::size_t back = (ctrl & 0x1f) << 8;
    if (len == 7) {
      if (ip >= in_end) return false;
      len += *ip++;
    }
    if (ip >= in_end) return false;
    back += *ip++;
    len += 2;
    if (static_cast<std::size_t>(op - out) < back + 1 || static_cast<std::size_t>(out_end - op) < len) return false;
    const unsigned char* ref = op - back - 1;
    for (std::size_t k = 0; k < len; ++k) *op++ = *ref++;  // may overlap: byte by byte
  }
  return op == out_end;
}

Result<PcdPoints> parse_pcd(const std::string& bytes) {
  using R = Result<PcdPoints>;
  const Result<Header> parsed = parse_header(bytes);
  if (!parsed) return R::error(parsed.error());
  const Header& h = parsed.value();
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      if (h.fields[i].name == std::string(1, static_cast<char>('x' + a))) xyz[a] = static_cast<int>(i);
    }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) return R::error("the PCD file has no x, y, z fields");

  PcdPoints out;
  out.width = h.width;
  out.height = h.height;
  const std::size_t n = h.points;
  std::size_t record = 0;
  for (const auto& f : h.fields) record += static_cast<std::size_t>(f.size * f.count);
  const auto* body = reinterpret_cast<const unsigned char*>(bytes.data()) + h.body;
  const std::size_t available = bytes.size() - std::min(bytes.size(), h.body);

  if (h.data == "ascii") {
    std::size_t values_per_point = 0;
    for (const auto& f : h.fields) values_per_point += static_cast<std::size_t>(f.count);
    // Every value takes a character and a separator: refuse counts the data cannot hold before
    // allocating for them (a few header bytes could otherwise ask for gigabytes).
    if (n * values_per_point > available / 2 + 1) {
      return R::error("PCD ascii data ends early: " + std::to_string(available) + " bytes for " + std::to_string(n) +
                      " points of " + std::to_string(values_per_point) + " values");
    }
    out.points.reserve(n);
    std::size_t pos = h.body;
    std::vector<double> values(values_per_point);
    std::size_t first_value[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      for (int i = 0; i < xyz[a]; ++i) first_value[a] += static_cast<std::size_t>(h.fields[static_cast<std::size_t>(i)].count);
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (auto& v : values) {
        while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos])) != 0) ++pos;
        std::size_t end = pos;
        while (end < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[end])) == 0) ++end;
        if (end == pos || end - pos > 64) return R::error("PCD ascii data ends early or is malformed at point " + std::to_string(k));
        const std::string token = bytes.substr(pos, end - pos);
        char* stop = nullptr;
        v = std::strtod(token.c_str(), &stop);
        if (*stop != '\0') return R::error("PCD ascii data: '" + token + "' is not a number (point " + std::to_string(k) + ")");
        pos = end;
      }
      out.points.emplace_back(static_cast<float>(values[first_value[0]]), static_cast<float>(values[first_value[1]]),
                              static_cast<float>(values[first_value[2]]));
    }
    return out;
  }

  // Binary layouts: point records one after another, or (compressed) one field after another.
  std::vector<unsigned char> unpacked;
  const unsigned char* data = body;
  if (h.data == "binary_compressed") {
    if (available < 8) return R::error("PCD binary_compressed data is truncated (no sizes)");
    std::uint32_t compressed = 0;
    std::uint32_t uncompressed = 0;
    std::memcpy(&compressed, body, 4);
    std::memcpy(&uncompressed, body + 4, 4);
    if (compressed > available - 8) return R::error("PCD binary_compressed data is truncated");
    // LZF expands at most 88-fold (3 bytes: a back reference of 264); refuse more before allocating.
    if (std::uint64_t{uncompressed} > std::uint64_t{compressed} * 88 + 32) {
      return R::error("PCD binary_compressed: " + std::to_string(compressed) + " bytes cannot hold " +
                      std::to_string(uncompressed) + " uncompressed");
    }
    if (uncompressed != record * n) {
      return R::error("PCD binary_compressed: " + std::to_string(uncompressed) + " bytes uncompressed, " +
                      std::to_string(record * n) + " expected");
    }
    unpacked.resize(uncompressed);
    if (uncompressed > 0 && !lzf_decompress(body + 8, compressed, unpacked.data(), uncompressed)) {
      return R::error("PCD binary_compressed data does not decompress");
    }
    data = unpacked.data();
  } else if (available < record * n) {
    return R::error("PCD binary data is truncated: " + std::to_string(available) + " bytes for " + std::to_string(n) +
                    " points of " + std::to_string(record));
  }
  const bool by_field = h.data == "binary_compressed";
  out.points.resize(n);
  for (int a = 0; a < 3; ++a) {
    const Field& f = h.fields[static_cast<std::size_t>(xyz[a])];
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned char* p = by_field ? data + f.offset * n + k * static_cast<std::size_t>(f.size * f.count)
                                        : data + k * record + f.offset;
      out.points[k][a] = static_cast<float>(read_value(p, f));
    }
  }
  return out;
}

Result<PcdPoints> read_pcd(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<PcdPoints>::error("cannot open " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Result<PcdPoints> r = parse_pcd(buffer.str());
  if (!r) return Result<PcdPoints>::error(path.string() + ": " + r.error());
  return r;
}

Status write_pcd(const std::filesystem::path& path, const PcdPoints& cloud) {
  if (cloud.points.size() != cloud.width * cloud.height) return Status::error("PCD: width x height differs from the points");
  std::ofstream out(path, std::ios::binary);
  if (!out) return Status::error("cannot write " + path.string());
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      << "WIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
      << cloud.points.size() << "\nDATA binary\n";
  for (const auto& p : cloud.points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
  out.close();
  if (!out) return Status::error("error while writing " + path.string());
  return Status::ok();
}

}  // namespace superion::recognition

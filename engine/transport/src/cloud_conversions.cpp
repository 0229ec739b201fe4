#include "superion/transport/cloud_conversions.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#include "superion/transport/validation.h"

namespace superion::transport {
namespace {

constexpr bool kHostBigEndian = std::endian::native == std::endian::big;

msg::PointCloud2 make_layout(std::uint32_t width, std::uint32_t height, bool with_rgb,
                             std::uint32_t point_step, const msg::Header& header) {
  msg::PointCloud2 m;
  m.header = header;
  m.width = width;
  m.height = height;
  m.fields = {{"x", 0, msg::PointField::kFloat32, 1},
              {"y", 4, msg::PointField::kFloat32, 1},
              {"z", 8, msg::PointField::kFloat32, 1}};
  if (with_rgb) m.fields.push_back({"rgb", 16, msg::PointField::kFloat32, 1});
  m.is_bigendian = kHostBigEndian;
  m.point_step = point_step;
  m.row_step = width * point_step;
  m.data.assign(std::size_t{m.row_step} * height, 0);
  return m;
}

// Reads one scalar field value as double, in host byte order.
class FieldReader {
 public:
  FieldReader(const msg::PointField& f, bool swap) : offset_(f.offset), type_(f.datatype), swap_(swap) {}

  [[nodiscard]] double read(const std::uint8_t* point) const {
    std::uint8_t b[8];
    const int n = datatype_size(type_);
    std::memcpy(b, point + offset_, n);
    if (swap_) std::reverse(b, b + n);
    switch (type_) {
      case msg::PointField::kInt8: return static_cast<std::int8_t>(b[0]);
      case msg::PointField::kUint8: return b[0];
      case msg::PointField::kInt16: return load<std::int16_t>(b);
      case msg::PointField::kUint16: return load<std::uint16_t>(b);
      case msg::PointField::kInt32: return load<std::int32_t>(b);
      case msg::PointField::kUint32: return load<std::uint32_t>(b);
      case msg::PointField::kFloat32: return load<float>(b);
      default: return load<double>(b);
    }
  }
  // The raw 32 bits of a 4-byte field (packed colour), in host order.
  [[nodiscard]] std::uint32_t read_bits32(const std::uint8_t* point) const {
    std::uint8_t b[4];
    std::memcpy(b, point + offset_, 4);
    if (swap_) std::reverse(b, b + 4);
    return load<std::uint32_t>(b);
  }

 private:
  template <class V>
  static V load(const std::uint8_t* b) {
    V v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  std::uint32_t offset_;
  std::uint8_t type_;
  bool swap_;
};

const msg::PointField* find_field(const msg::PointCloud2& m, const char* name) {
  for (const auto& f : m.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

struct XyzReaders {
  FieldReader x, y, z;
};

Result<XyzReaders> xyz_readers(const msg::PointCloud2& m) {
  if (Status s = validate(m); !s) return Result<XyzReaders>::error("from_cloud_msg: " + s.message());
  const bool swap = m.is_bigendian != kHostBigEndian;
  const msg::PointField* f[3] = {find_field(m, "x"), find_field(m, "y"), find_field(m, "z")};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (f[i] == nullptr) {
      return Result<XyzReaders>::error(std::string{"from_cloud_msg: no field '"} + names[i] + "'");
    }
    if (f[i]->datatype != msg::PointField::kFloat32 && f[i]->datatype != msg::PointField::kFloat64) {
      return Result<XyzReaders>::error(std::string{"from_cloud_msg: field '"} + names[i] +
                                       "' is not FLOAT32 or FLOAT64");
    }
  }
  return XyzReaders{{*f[0], swap}, {*f[1], swap}, {*f[2], swap}};
}

// The width and height written for a cloud: its own when they account for its points, else
// (points resized directly, width not updated) an unorganized cloud of all its points, so that
// the data buffer always holds every point copied into it.
template <class PointT>
std::pair<std::uint32_t, std::uint32_t> shape_of(const pcl::PointCloud<PointT>& cloud) {
  if (std::size_t{cloud.width} * cloud.height == cloud.size()) return {cloud.width, cloud.height};
  return {static_cast<std::uint32_t>(cloud.size()), 1U};
}

// Copies x, y, z of every point (and whatever extra(p, q) reads) into cloud, keeping the shape;
// is_dense is recomputed from the points.
template <class PointT, class Extra>
void fill_cloud(const msg::PointCloud2& m, const XyzReaders& r, pcl::PointCloud<PointT>& cloud,
                Extra extra) {
  cloud.header.frame_id = m.header.frame_id;
  // PCL stamps are unsigned microseconds: a stamp before the epoch becomes 0.
  cloud.header.stamp = m.header.stamp.sec < 0
                           ? 0
                           : static_cast<std::uint64_t>(m.header.stamp.sec) * 1000000ULL +
                                 m.header.stamp.nanosec / 1000U;
  cloud.resize(std::size_t{m.width} * m.height);
  cloud.width = m.width;
  cloud.height = m.height;
  bool dense = true;
  // No points when the width is 0, whatever the height says: a message of width 0 and height 2^31
  // (valid: its rows are empty) must not cost 2^31 empty rows (found by fuzzing).
  const std::uint32_t rows = m.width == 0 ? 0 : m.height;
  for (std::uint32_t row = 0; row < rows; ++row) {
    const std::uint8_t* base = m.data.data() + std::size_t{row} * m.row_step;
    for (std::uint32_t col = 0; col < m.width; ++col) {
      const std::uint8_t* p = base + std::size_t{col} * m.point_step;
      auto& q = cloud[std::size_t{row} * m.width + col];
      q.x = static_cast<float>(r.x.read(p));
      q.y = static_cast<float>(r.y.read(p));
      q.z = static_cast<float>(r.z.read(p));
      extra(p, q);
      dense = dense && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
    }
  }
  cloud.is_dense = dense;
}

}  // namespace

msg::PointCloud2 to_cloud_msg(const pcl::PointCloud<pcl::PointXYZ>& cloud, const msg::Header& header) {
  const auto [width, height] = shape_of(cloud);
  msg::PointCloud2 m = make_layout(width, height, false, 16, header);
  m.is_dense = cloud.is_dense;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::memcpy(m.data.data() + i * 16, cloud[i].data, 12);
  }
  return m;
}

msg::PointCloud2 to_cloud_msg(const pcl::PointCloud<pcl::PointXYZRGB>& cloud,
                              const msg::Header& header) {
  const auto [width, height] = shape_of(cloud);
  msg::PointCloud2 m = make_layout(width, height, true, 32, header);
  m.is_dense = cloud.is_dense;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::uint8_t* p = m.data.data() + i * 32;
    std::memcpy(p, cloud[i].data, 12);
    const std::uint32_t rgba = cloud[i].rgba;
    std::memcpy(p + 16, &rgba, 4);
  }
  return m;
}

Status from_cloud_msg(const msg::PointCloud2& m, pcl::PointCloud<pcl::PointXYZ>& cloud) {
  auto readers = xyz_readers(m);
  if (!readers) return readers.status();
  fill_cloud(m, readers.value(), cloud, [](const std::uint8_t*, pcl::PointXYZ&) {});
  return Status::ok();
}

Status from_cloud_msg(const msg::PointCloud2& m, pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  auto readers = xyz_readers(m);
  if (!readers) return readers.status();
  const msg::PointField* colour = find_field(m, "rgb");
  if (colour == nullptr) colour = find_field(m, "rgba");
  if (colour == nullptr) return Status::error("from_cloud_msg: no field 'rgb' or 'rgba'");
  if (datatype_size(colour->datatype) != 4 || colour->datatype == msg::PointField::kInt32) {
    return Status::error("from_cloud_msg: field '" + colour->name + "' is not FLOAT32 or UINT32");
  }
  const FieldReader c{*colour, m.is_bigendian != kHostBigEndian};
  fill_cloud(m, readers.value(), cloud,
             [&c](const std::uint8_t* p, pcl::PointXYZRGB& q) { q.rgba = c.read_bits32(p); });
  return Status::ok();
}

}  // namespace superion::transport

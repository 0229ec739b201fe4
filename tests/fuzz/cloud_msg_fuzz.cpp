// sensor_msgs/PointCloud2 -> pcl::PointCloud (from_cloud_msg, XYZ and XYZRGB): any field layout,
// either byte order, organised or not. Input: the CDR of a PointCloud2 (from_cdr, as a reader or
// a bag hands it over). Property: a converted cloud has width x height points.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "fuzz_support.h"
#include "superion/transport/cdr.h"
#include "superion/transport/cloud_conversions.h"

using namespace superion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto message = transport::from_cdr<msg::PointCloud2>(fuzz::bytes(data, size));
  if (!message) return 0;
  const msg::PointCloud2& m = message.value();
  pcl::PointCloud<pcl::PointXYZ> xyz;
  if (transport::from_cloud_msg(m, xyz)) {
    fuzz::require(xyz.size() == std::size_t{m.width} * m.height && xyz.width == m.width && xyz.height == m.height,
                  "an XYZ cloud has width x height points");
  }
  pcl::PointCloud<pcl::PointXYZRGB> xyzrgb;
  if (transport::from_cloud_msg(m, xyzrgb)) {
    fuzz::require(xyzrgb.size() == std::size_t{m.width} * m.height, "an XYZRGB cloud has width x height points");
  }
  return 0;
}

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "superion/drivers/cloud_source.h"
#include "superion/drivers/playlist.h"
#include "superion/recognition/cloud_io.h"

namespace superion::drivers {
namespace {

class CloudFolderSource final : public CloudSource {
 public:
  CloudFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> files, double rate_hz, bool loop)
      : folder_(std::move(folder)), files_(std::move(files)), playlist_(files_.size(), loop), pacer_(rate_hz) {}

  Result<CloudFrame> next() override {
    const auto at = playlist_.next();
    if (!at) return Result<CloudFrame>::error(describe() + ": end of input");
    pacer_.wait();
    const auto& file = files_[*at];
    auto cloud = recognition::load_cloud(file);
    if (!cloud) return Result<CloudFrame>::error(describe() + ": " + file.filename().string() + ": " + cloud.error());
    const auto& c = *cloud.value();
    const bool any_finite = std::any_of(c.begin(), c.end(), [](const pcl::PointXYZ& p) {
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    });
    if (!any_finite) return Result<CloudFrame>::error(describe() + ": " + file.filename().string() + ": no finite point");
    return CloudFrame{cloud.value(), wall_now_ns(), seq_++, file.filename().string()};
  }
  [[nodiscard]] bool finished() const override { return playlist_.finished(); }
  [[nodiscard]] std::string describe() const override { return "cloud folder '" + folder_.string() + "'"; }

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  Playlist playlist_;
  Pacer pacer_;
  std::uint64_t seq_ = 0;
};

}  // namespace

Result<std::unique_ptr<CloudSource>> open_cloud_folder(const std::filesystem::path& folder, double rate_hz, bool loop) {
  using R = Result<std::unique_ptr<CloudSource>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return R::error("cloud folder '" + folder.string() + "': not a folder");
  if (!(rate_hz > 0)) return R::error("cloud folder: rate_hz must be positive");
  auto files = files_with_extension(folder, std::array<std::string_view, 2>{".pcd", ".ply"});
  if (files.empty()) return R::error("cloud folder '" + folder.string() + "': no .pcd or .ply files");
  return std::unique_ptr<CloudSource>{std::make_unique<CloudFolderSource>(folder, std::move(files), rate_hz, loop)};
}

}  // namespace superion::drivers

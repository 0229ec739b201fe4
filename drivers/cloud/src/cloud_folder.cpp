#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "pacer.h"
#include "superion/drivers/cloud_source.h"
#include "superion/recognition/cloud_io.h"

namespace superion::drivers {
namespace {

class CloudFolderSource final : public CloudSource {
 public:
  CloudFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> files, double rate_hz, bool loop)
      : folder_(std::move(folder)), files_(std::move(files)), pacer_(rate_hz), loop_(loop) {}

  Result<CloudFrame> next() override {
    if (finished_) return Result<CloudFrame>::error(describe() + ": end of input");
    if (index_ >= files_.size()) {
      if (!loop_) {
        finished_ = true;
        return Result<CloudFrame>::error(describe() + ": end of input");
      }
      index_ = 0;
    }
    pacer_.wait();
    const auto& file = files_[index_++];
    auto cloud = recognition::load_cloud(file);
    if (!cloud) return Result<CloudFrame>::error(describe() + ": " + file.filename().string() + ": " + cloud.error());
    const auto& c = *cloud.value();
    const bool any_finite = std::any_of(c.begin(), c.end(), [](const pcl::PointXYZ& p) {
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    });
    if (!any_finite) return Result<CloudFrame>::error(describe() + ": " + file.filename().string() + ": no finite point");
    return CloudFrame{cloud.value(), wall_now_ns(), seq_++, file.filename().string()};
  }
  [[nodiscard]] bool finished() const override { return finished_; }
  [[nodiscard]] std::string describe() const override { return "cloud folder '" + folder_.string() + "'"; }

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  Pacer pacer_;
  bool loop_;
  bool finished_ = false;
  std::size_t index_ = 0;
  std::uint64_t seq_ = 0;
};

}  // namespace

Result<std::unique_ptr<CloudSource>> open_cloud_folder(const std::filesystem::path& folder, double rate_hz, bool loop) {
  using R = Result<std::unique_ptr<CloudSource>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return R::error("cloud folder '" + folder.string() + "': not a folder");
  if (!(rate_hz > 0)) return R::error("cloud folder: rate_hz must be positive");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext == ".pcd" || ext == ".ply") files.push_back(e.path());
  }
  if (files.empty()) return R::error("cloud folder '" + folder.string() + "': no .pcd or .ply files");
  std::sort(files.begin(), files.end());
  return std::unique_ptr<CloudSource>{std::make_unique<CloudFolderSource>(folder, std::move(files), rate_hz, loop)};
}

}  // namespace superion::drivers

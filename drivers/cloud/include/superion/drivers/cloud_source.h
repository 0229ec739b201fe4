#pragma once
// Point-cloud input behind one small interface, like FrameSource for images: a folder of PCD/PLY
// files played at a rate, or a stereo pair turned into an organised cloud (stereo.h). A cloud that
// cannot be read (missing, corrupt, no finite point) is an error value naming the file; the
// caller decides whether to go on. PCL stays out of this header (InputCloud is declared only).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "superion/common/result.h"
#include "superion/recognition/types.h"

namespace superion::drivers {

struct CloudFrame {
  std::shared_ptr<recognition::InputCloud> cloud;  // sensor frame; organised when the source is
  std::int64_t stamp_ns = 0;                       // capture time, ns since the epoch
  std::uint64_t seq = 0;
  std::string name;                                // the file or frame it came from, for logs
};

class CloudSource {
 public:
  virtual ~CloudSource() = default;
  // Blocks until the next cloud is due and returns it. At the end of a finite source returns an
  // error and finished() becomes true.
  virtual Result<CloudFrame> next() = 0;
  [[nodiscard]] virtual bool finished() const = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
};

// Every .pcd/.ply file of the folder in name order, at rate_hz (engine/recognition's readers).
Result<std::unique_ptr<CloudSource>> open_cloud_folder(const std::filesystem::path& folder, double rate_hz,
                                                       bool loop = false);

}  // namespace superion::drivers

#pragma once
// What every folder source of the drivers shares (images, clouds, stereo pairs): the files of a
// folder with given extensions in name order, the position in that list (played once or in a
// loop), and the pacing at a rate.
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace superion::drivers {

// Capture time, ns since the epoch.
inline std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Case-insensitive extension test; `extensions` are lower case with the dot (".png").
template <class Extensions>
bool has_extension(const std::filesystem::path& p, const Extensions& extensions) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(std::begin(extensions), std::end(extensions), ext) != std::end(extensions);
}

inline constexpr std::array<std::string_view, 8> kImageExtensions = {".png", ".jpg", ".jpeg", ".bmp",
                                                                     ".tif", ".tiff", ".pgm", ".ppm"};

// The files of `folder` with one of the extensions, sorted by name (empty when there are none or
// the folder cannot be read).
template <class Extensions>
std::vector<std::filesystem::path> files_with_extension(const std::filesystem::path& folder, const Extensions& extensions) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (has_extension(e.path(), extensions)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The position in a list of `size` items, played once or in a loop.
class Playlist {
 public:
  Playlist(std::size_t size, bool loop) : size_(size), loop_(loop) {}
  // The index of the next item; nothing at the end of a list played once (finished() from then on).
  std::optional<std::size_t> next() {
    if (finished_ || size_ == 0) {
      finished_ = true;
      return std::nullopt;
    }
    if (index_ >= size_) {
      if (!loop_) {
        finished_ = true;
        return std::nullopt;
      }
      index_ = 0;
    }
    return index_++;
  }
  [[nodiscard]] bool finished() const { return finished_; }

 private:
  std::size_t size_;
  bool loop_;
  std::size_t index_ = 0;
  bool finished_ = false;
};

// Sleeps until the next item of a paced source is due; a source that fell behind does not burst
// to catch up. rate_hz 0: no pacing.
class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Pacer(double rate_hz)
      : period_(rate_hz > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz))
                            : Clock::duration::zero()) {}
  void wait() {
    if (period_ == Clock::duration::zero()) return;
    const auto now = Clock::now();
    if (next_ < now - period_) next_ = now;
    std::this_thread::sleep_until(next_);
    next_ += period_;
  }

 private:
  Clock::duration period_;
  Clock::time_point next_ = Clock::now();
};

}  // namespace superion::drivers

#include "track_protocols.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <sstream>

namespace superion::eval {

std::vector<std::size_t> tre_start_frames(const Truth& truth, std::size_t first, std::size_t frames, int runs) {
  std::vector<std::size_t> starts;
  const std::size_t end = std::min(first + frames, truth.size());
  for (int k = 0; k < runs; ++k) {
    std::size_t start = first + (std::size_t(k) * frames) / 10;
    while (start < end && !truth[start]) ++start;
    if (start >= end) continue;
    if (!starts.empty() && starts.back() >= start) continue;
    starts.push_back(start);
  }
  return starts;
}

std::vector<SrePerturbation> sre_perturbations() {
  std::vector<SrePerturbation> runs;
  for (double dx : {-0.1, 0.1}) {
    for (double dy : {-0.1, 0.1}) {
      for (double scale : {0.9, 1.1}) runs.push_back({dx, dy, scale});
    }
  }
  return runs;
}

cv::Rect2d perturb(const cv::Rect2d& box, const SrePerturbation& p) {
  const double cx = box.x + box.width / 2 + p.dx * box.width;
  const double cy = box.y + box.height / 2 + p.dy * box.height;
  const double w = box.width * p.scale;
  const double h = box.height * p.scale;
  return {cx - w / 2, cy - h / 2, w, h};
}

std::vector<std::string> degrade_names() {
  return {"noise", "blur", "dark", "jpeg", "half", "gray", "occlude", "reverse", "fast"};
}

bool reorders_frames(std::string_view kind) { return kind == "reverse" || kind == "fast"; }

Result<Degradation> Degradation::parse(std::string_view spec) {
  Degradation d;
  const std::vector<std::string> known = degrade_names();
  std::stringstream ss{std::string(spec)};
  std::string kind;
  while (std::getline(ss, kind, ',')) {
    if (kind.empty() || kind == "none") continue;
    if (std::find(known.begin(), known.end(), kind) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      return Result<Degradation>::error("unknown degradation '" + kind + "' (known: " + list + ")");
    }
    d.kinds_.push_back(kind);
  }
  return d;
}

std::string Degradation::spec() const {
  std::string out;
  for (const std::string& k : kinds_) out += (out.empty() ? "" : ",") + k;
  return out;
}

namespace {

cv::Size half_size(const cv::Size& s) { return {std::max(1, s.width / 2), std::max(1, s.height / 2)}; }

// `box` in a frame of size `from` resized to `to`.
cv::Rect2d resized_box(const cv::Rect2d& box, const cv::Size& from, const cv::Size& to) {
  const double sx = double(to.width) / double(from.width);
  const double sy = double(to.height) / double(from.height);
  return {box.x * sx, box.y * sy, box.width * sx, box.height * sy};
}

cv::Mat occluded(const cv::Mat& frame, const cv::Rect2d& box) {
  const cv::Rect2d grown = perturb(box, {0.0, 0.0, 1.2});  // 20 % larger about its centre
  const cv::Rect cover = cv::Rect(grown) & cv::Rect(0, 0, frame.cols, frame.rows);
  if (cover.empty()) return frame;
  // Drawn from one seed: the same texture for a box of the same size in every frame and run, an
  // object of no colour in front of the target (its pattern changes when the box does).
  cv::Mat texture(cover.size(), CV_8UC1);
  cv::RNG rng(0x0cc1ULL);
  rng.fill(texture, cv::RNG::UNIFORM, 60, 160);
  cv::GaussianBlur(texture, texture, {5, 5}, 0.0);
  cv::Mat same_type;
  if (frame.channels() == 1) {
    same_type = texture;
  } else {
    cv::cvtColor(texture, same_type, frame.channels() == 4 ? cv::COLOR_GRAY2BGRA : cv::COLOR_GRAY2BGR);
  }
  if (frame.depth() != CV_8U) same_type.convertTo(same_type, frame.depth(), frame.depth() == CV_16U ? 256.0 : 1.0);
  cv::Mat out = frame.clone();
  same_type.copyTo(out(cover));
  return out;
}

}  // namespace

cv::Mat Degradation::apply(const cv::Mat& frame, std::size_t index, const std::optional<cv::Rect2d>& truth,
                           std::size_t since_start) const {
  cv::Mat out = frame;
  std::optional<cv::Rect2d> box = truth;  // in the coordinates of `out`
  for (const std::string& kind : kinds_) {
    if (reorders_frames(kind)) continue;  // the order, not the pixels (order())
    cv::Mat next;
    if (kind == "noise") {
      cv::Mat noise(out.size(), CV_32FC(out.channels()));
      cv::RNG rng(0x5eedULL + index);
      rng.fill(noise, cv::RNG::NORMAL, 0.0, 10.0);
      cv::Mat f;
      out.convertTo(f, CV_32F);
      f += noise;
      f.convertTo(next, out.type());  // saturating
    } else if (kind == "blur") {
      cv::GaussianBlur(out, next, {5, 5}, 0.0);
    } else if (kind == "dark") {
      out.convertTo(next, -1, 0.5);
    } else if (kind == "jpeg") {
      cv::Mat eight = out;
      if (eight.depth() != CV_8U) out.convertTo(eight, CV_8U, out.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
      if (eight.channels() == 4) cv::cvtColor(eight, eight, cv::COLOR_BGRA2BGR);
      std::vector<uchar> bytes;
      cv::imencode(".jpg", eight, bytes, {cv::IMWRITE_JPEG_QUALITY, 20});
      next = cv::imdecode(bytes, eight.channels() == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    } else if (kind == "half") {
      const cv::Size h = half_size(out.size());
      if (box) box = resized_box(*box, out.size(), h);
      cv::resize(out, next, h, 0.0, 0.0, cv::INTER_AREA);
    } else if (kind == "occlude") {
      const std::size_t phase = since_start % 40;
      next = box && phase >= 20 && phase < 28 ? occluded(out, *box) : out;
    } else if (kind == "gray") {
      // The grey level in every channel: what a grey sequence decodes to as colour (most of OTB's).
      if (out.channels() >= 3) {
        cv::Mat grey;
        cv::cvtColor(out, grey, out.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
        cv::cvtColor(grey, next, out.channels() == 4 ? cv::COLOR_GRAY2BGRA : cv::COLOR_GRAY2BGR);
      } else {
        next = out;
      }
    }
    out = next;
  }
  return out;
}

cv::Size Degradation::size(const cv::Size& original) const {
  cv::Size s = original;
  for (const std::string& kind : kinds_) {
    if (kind == "half") s = half_size(s);
  }
  return s;
}

std::vector<std::size_t> Degradation::order(std::size_t count) const {
  std::vector<std::size_t> frames(count);
  for (std::size_t i = 0; i < count; ++i) frames[i] = i;
  for (const std::string& kind : kinds_) {
    if (kind == "reverse") {
      std::reverse(frames.begin(), frames.end());
    } else if (kind == "fast") {
      std::vector<std::size_t> every_second;
      for (std::size_t i = 0; i < frames.size(); i += 2) every_second.push_back(frames[i]);
      frames = std::move(every_second);
    }
  }
  return frames;
}

std::optional<cv::Rect2d> Degradation::box(const std::optional<cv::Rect2d>& box, const cv::Size& original) const {
  if (!box) return std::nullopt;
  cv::Rect2d b = *box;
  cv::Size s = original;
  for (const std::string& kind : kinds_) {
    if (kind != "half") continue;
    const cv::Size h = half_size(s);
    b = resized_box(b, s, h);
    s = h;
  }
  return b;
}

}  // namespace superion::eval

#include "track_protocols.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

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
  return {"noise", "blur",  "dark", "jpeg",   "half", "double", "gray", "occlude",
          "reverse", "fast", "edge", "zoom", "rotate", "spin", "roll"};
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

// The frame size after a resizing kind ("half", "double"); `s` itself for any other kind.
cv::Size resized_size(std::string_view kind, const cv::Size& s) {
  if (kind == "half") return {std::max(1, s.width / 2), std::max(1, s.height / 2)};
  if (kind == "double") return {2 * s.width, 2 * s.height};
  return s;
}

bool resizes(std::string_view kind) { return kind == "half" || kind == "double"; }

bool turns_view(std::string_view kind) { return kind == "rotate" || kind == "spin" || kind == "roll"; }

// The centre of `b` (edge coordinates) in pixel-centre coordinates.
cv::Point2d centre_of(const cv::Rect2d& b) { return {b.x + 0.5 * b.width - 0.5, b.y + 0.5 * b.height - 0.5}; }

// `box` in a frame of size `from` resized to `to`.
cv::Rect2d resized_box(const cv::Rect2d& box, const cv::Size& from, const cv::Size& to) {
  const double sx = double(to.width) / double(from.width);
  const double sy = double(to.height) / double(from.height);
  return {box.x * sx, box.y * sy, box.width * sx, box.height * sy};
}

// `box` in the coordinates of `window`, cut to it; nullopt when nothing of it is left.
std::optional<cv::Rect2d> in_window(const cv::Rect2d& box, const cv::Rect& window) {
  const cv::Rect2d inside = cv::Rect2d(box.x - window.x, box.y - window.y, box.width, box.height) &
                            cv::Rect2d(0.0, 0.0, window.width, window.height);
  if (inside.width <= 0.0 || inside.height <= 0.0) return std::nullopt;
  return inside;
}

// The window of "edge" over frames of `size` whose ground truth is `boxes` (see Degradation::fit).
cv::Rect edge_window(const Truth& boxes, const cv::Size& size, const cv::Rect2d& start) {
  const double cx0 = start.x + start.width / 2, cy0 = start.y + start.height / 2;
  double left = cx0, right = cx0, top = cy0, bottom = cy0;  // the furthest centres
  for (const std::optional<cv::Rect2d>& b : boxes) {
    if (!b) continue;
    const double cx = b->x + b->width / 2, cy = b->y + b->height / 2;
    left = std::min(left, cx);
    right = std::max(right, cx);
    top = std::min(top, cy);
    bottom = std::max(bottom, cy);
  }
  // Travel towards each side, in sizes of the start box; ties go to the first of left, right, top, bottom.
  const double travel[4] = {(cx0 - left) / start.width, (right - cx0) / start.width, (cy0 - top) / start.height,
                            (bottom - cy0) / start.height};
  const int side = int(std::max_element(travel, travel + 4) - travel);
  int x0 = 0, y0 = 0, x1 = size.width, y1 = size.height;
  if (side == 0) x0 = int(std::floor(std::min(left, start.x)));
  if (side == 1) x1 = int(std::ceil(std::max(right, start.x + start.width)));
  if (side == 2) y0 = int(std::floor(std::min(top, start.y)));
  if (side == 3) y1 = int(std::ceil(std::max(bottom, start.y + start.height)));
  x0 = std::clamp(x0, 0, size.width - 1);
  y0 = std::clamp(y0, 0, size.height - 1);
  return cv::Rect(cv::Point(x0, y0), cv::Point(std::clamp(x1, x0 + 1, size.width), std::clamp(y1, y0 + 1, size.height)));
}

// The crop of a zoom on played frame `index` of `frames` over a frame of `size`: its top-left
// corner and its size as a fraction of the frame's (Degradation::fit).
struct Crop {
  cv::Point2d origin;
  double scale = 1.0;
};

Crop zoom_crop(const cv::Point2d& about, double end, std::size_t frames, std::size_t index, const cv::Size& size) {
  const double t = frames > 1 ? double(std::min(index, frames - 1)) / double(frames - 1) : 0.0;
  const double s = 1.0 - (1.0 - end) * t;
  const double w = size.width * s, h = size.height * s;
  return {{std::clamp(about.x - w / 2, 0.0, size.width - w), std::clamp(about.y - h / 2, 0.0, size.height - h)}, s};
}

cv::Rect2d zoomed(const cv::Rect2d& b, const Crop& c) {
  return {(b.x - c.origin.x) / c.scale, (b.y - c.origin.y) / c.scale, b.width / c.scale, b.height / c.scale};
}

// The turn of played frame `index`: the frame's pixel-centre coordinates p go to
// about + R(a) (p - about), clockwise on screen, a = end (index - first) / (last - first) between the
// turn's first and last frames, 0 before them and `end` after (0 throughout when last <= first).
cv::Matx23d turn_map(const cv::Point2d& about, double end, std::size_t first, std::size_t last, std::size_t index) {
  const double a = last > first ? end * double(std::clamp(index, first, last) - first) / double(last - first) : 0.0;
  const double c = std::cos(a), s = std::sin(a);
  return {c, -s, about.x - c * about.x + s * about.y, s, c, about.y - s * about.x - c * about.y};
}

// The turn of played frame `index` for `t`: about its fixed point, or (spin, roll) about that
// frame's point.
cv::Matx23d turn_map(const Degradation::Turn& t, std::size_t index) {
  const cv::Point2d about = t.centres.empty() ? t.about : t.centres[std::min(index, t.centres.size() - 1)];
  return turn_map(about, t.end, t.first, t.last, index);
}

// The upright bounding box of `b` (edge coordinates) turned by `m` (pixel-centre coordinates).
cv::Rect2d turned(const cv::Rect2d& b, const cv::Matx23d& m) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const cv::Point2d& p : {b.tl(), cv::Point2d{b.x + b.width, b.y}, b.br(), cv::Point2d{b.x, b.y + b.height}}) {
    // Edge to pixel-centre coordinates and back: the map acts on pixel centres.
    const double x = m(0, 0) * (p.x - 0.5) + m(0, 1) * (p.y - 0.5) + m(0, 2) + 0.5;
    const double y = m(1, 0) * (p.x - 0.5) + m(1, 1) * (p.y - 0.5) + m(1, 2) + 0.5;
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// The middle of the range of the boxes' centres (edge coordinates) over frames of `size`.
cv::Point2d middle_of_centres(const Truth& boxes, const cv::Size& size) {
  double left = size.width, right = 0.0, top = size.height, bottom = 0.0;
  for (const std::optional<cv::Rect2d>& b : boxes) {
    if (!b) continue;
    left = std::min(left, b->x + b->width / 2);
    right = std::max(right, b->x + b->width / 2);
    top = std::min(top, b->y + b->height / 2);
    bottom = std::max(bottom, b->y + b->height / 2);
  }
  return {0.5 * (left + right), 0.5 * (top + bottom)};
}

bool inside(const cv::Rect2d& b, const cv::Size& size) {
  constexpr double kSlack = 1e-6;
  return b.x >= -kSlack && b.y >= -kSlack && b.x + b.width <= size.width + kSlack && b.y + b.height <= size.height + kSlack;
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
  std::size_t edges = 0, zooms = 0, turns = 0;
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
    } else if (resizes(kind)) {
      // Area averaging to halve; to double, bilinear (what a camera of twice the resolution would
      // see of the same scene, without the detail it would add).
      const cv::Size h = resized_size(kind, out.size());
      if (box) box = resized_box(*box, out.size(), h);
      cv::resize(out, next, h, 0.0, 0.0, kind == "half" ? cv::INTER_AREA : cv::INTER_LINEAR);
    } else if (kind == "occlude") {
      const std::size_t phase = since_start % 40;
      next = box && phase >= 20 && phase < 28 ? occluded(out, *box) : out;
    } else if (kind == "edge") {
      const cv::Rect& w = window(edges++);
      if (box) box = in_window(*box, w);
      next = out(w & cv::Rect(0, 0, out.cols, out.rows)).clone();
    } else if (kind == "zoom") {
      const Zoom& z = zoom(zooms++);
      const Crop c = zoom_crop(z.about, z.end, z.frames, index, out.size());
      if (box) box = zoomed(*box, c);
      // Destination pixel u samples the source at s u + origin + (s - 1) / 2 (pixel centres).
      const double s = c.scale;
      const cv::Matx23d to_frame(1.0 / s, 0.0, -(c.origin.x + 0.5 * (s - 1.0)) / s, 0.0, 1.0 / s,
                                 -(c.origin.y + 0.5 * (s - 1.0)) / s);
      cv::warpAffine(out, next, to_frame, out.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    } else if (turns_view(kind)) {
      const cv::Matx23d m = turn_map(turn(turns++), index);
      if (box) box = turned(*box, m);
      cv::warpAffine(out, next, m, out.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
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
  std::size_t edges = 0;
  for (const std::string& kind : kinds_) {
    s = resized_size(kind, s);
    if (kind == "edge") s = window(edges++).size();
  }
  return s;
}

const cv::Rect& Degradation::window(std::size_t edge) const {
  if (edge >= windows_.size()) throw std::logic_error("degradation " + spec() + ": fit() it to the sequence first");
  return windows_[edge];
}

const Degradation::Zoom& Degradation::zoom(std::size_t k) const {
  if (k >= zooms_.size()) throw std::logic_error("degradation " + spec() + ": fit() it to the sequence first");
  return zooms_[k];
}

const Degradation::Turn& Degradation::turn(std::size_t k) const {
  if (k >= turns_.size()) throw std::logic_error("degradation " + spec() + ": fit() it to the sequence first");
  return turns_[k];
}

Status Degradation::fit(const Truth& played, const cv::Size& original) {
  windows_.clear();
  zooms_.clear();
  turns_.clear();
  const bool needs_fit = std::any_of(kinds_.begin(), kinds_.end(), [](const std::string& k) {
    return k == "edge" || k == "zoom" || turns_view(k);
  });
  if (!needs_fit) return Status::ok();
  std::size_t start = 0;
  while (start < played.size() && !played[start]) ++start;
  if (start >= played.size()) return Status::error("edge, zoom, rotate, spin, roll: no ground-truth box to fit to");
  // Walk the chain with the truth in each step's coordinates.
  Truth boxes = played;
  cv::Size s = original;
  for (const std::string& kind : kinds_) {
    if (resizes(kind)) {
      const cv::Size h = resized_size(kind, s);
      for (std::optional<cv::Rect2d>& b : boxes) {
        if (b) b = resized_box(*b, s, h);
      }
      s = h;
    } else if (kind == "edge") {
      if (!boxes[start]) return Status::error("edge: the first box leaves no part in the window");
      const cv::Rect w = edge_window(boxes, s, *boxes[start]);
      for (std::optional<cv::Rect2d>& b : boxes) {
        if (b) b = in_window(*b, w);
      }
      windows_.push_back(w);
      s = w.size();
    } else if (kind == "zoom") {
      Zoom z{middle_of_centres(boxes, s), 1.0, boxes.size()};
      for (int percent = 50; percent < 100; ++percent) {  // the strongest zoom that keeps every box in view
        bool all_inside = true;
        for (std::size_t k = 0; k < boxes.size() && all_inside; ++k) {
          if (boxes[k]) all_inside = inside(zoomed(*boxes[k], zoom_crop(z.about, percent / 100.0, z.frames, k, s)), s);
        }
        if (all_inside) {
          z.end = percent / 100.0;
          break;
        }
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        if (boxes[k]) boxes[k] = zoomed(*boxes[k], zoom_crop(z.about, z.end, z.frames, k, s));
      }
      zooms_.push_back(z);
    } else if (kind == "rotate") {
      // About the middle of the centres, in pixel-centre coordinates.
      Turn t{middle_of_centres(boxes, s) - cv::Point2d{0.5, 0.5}, 10.0 * CV_PI / 180.0, 0, boxes.size() - 1, {}};
      const cv::Rect2d view{0.0, 0.0, double(s.width), double(s.height)};
      for (int degrees = 90; degrees > 10; --degrees) {  // the largest turn that keeps every target in view
        bool in_view = true;
        for (std::size_t k = 0; k < boxes.size() && in_view; ++k) {
          if (!boxes[k]) continue;
          const cv::Rect2d b = turned(*boxes[k], turn_map(t.about, degrees * CV_PI / 180.0, t.first, t.last, k));
          const cv::Point2d c{b.x + 0.5 * b.width, b.y + 0.5 * b.height};
          in_view = view.contains(c) && (b & view).area() >= 0.5 * b.area();
        }
        if (in_view) {
          t.end = degrees * CV_PI / 180.0;
          break;
        }
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        if (boxes[k]) boxes[k] = turned(*boxes[k], turn_map(t, k));
      }
      turns_.push_back(t);
    } else if (kind == "spin" || kind == "roll") {
      // A full turn about the target: each frame's point is its box's centre, the last one seen
      // for a frame without a box (the first box's before it). Spin turns over the whole copy,
      // roll over its middle third only.
      if (!boxes[start]) return Status::error(kind + ": the first box is out of view");
      const std::size_t n = boxes.size();
      Turn t{{}, 2.0 * CV_PI, kind == "spin" ? 0 : n / 3, kind == "spin" ? n - 1 : (2 * n) / 3, {}};
      cv::Point2d about = centre_of(*boxes[start]);
      t.centres.resize(boxes.size());
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        if (boxes[k]) about = centre_of(*boxes[k]);
        t.centres[k] = about;
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        if (boxes[k]) boxes[k] = turned(*boxes[k], turn_map(t, k));
      }
      turns_.push_back(t);
    }
  }
  return Status::ok();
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

std::optional<cv::Rect2d> Degradation::box(const std::optional<cv::Rect2d>& box, const cv::Size& original,
                                            std::size_t index) const {
  if (!box) return std::nullopt;
  std::optional<cv::Rect2d> b = box;
  cv::Size s = original;
  std::size_t edges = 0, zooms = 0, turns = 0;
  for (const std::string& kind : kinds_) {
    if (resizes(kind)) {
      const cv::Size h = resized_size(kind, s);
      b = resized_box(*b, s, h);
      s = h;
    } else if (kind == "edge") {
      const cv::Rect& w = window(edges++);
      b = in_window(*b, w);
      if (!b) return std::nullopt;  // wholly out of view: absent, as OTB marks it
      s = w.size();
    } else if (kind == "zoom") {
      const Zoom& z = zoom(zooms++);
      b = in_window(zoomed(*b, zoom_crop(z.about, z.end, z.frames, index, s)), cv::Rect({0, 0}, s));
      if (!b) return std::nullopt;
    } else if (turns_view(kind)) {
      b = in_window(turned(*b, turn_map(turn(turns++), index)), cv::Rect({0, 0}, s));
      if (!b) return std::nullopt;
    }
  }
  return b;
}

}  // namespace superion::eval

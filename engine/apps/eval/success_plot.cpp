#include "success_plot.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

namespace superion::eval {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string format_auc(double v) {
  char text[16];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

Result<std::vector<double>> read_curve(const json::Value* v, const std::string& what) {
  if (v == nullptr) return Result<std::vector<double>>::error(what + " is missing");
  if (!v->is_array() || v->items().size() < 2) return Result<std::vector<double>>::error(what + " is not an array of 2 or more numbers");
  std::vector<double> curve;
  for (const json::Value& item : v->items()) {
    if (!item.is_number() || !(item.as_number() >= 0.0 && item.as_number() <= 1.0)) {
      return Result<std::vector<double>>::error(what + " has a value that is not a number in [0, 1]");
    }
    curve.push_back(item.as_number());
  }
  return curve;
}

Status add_run(const json::Value& run, std::string_view protocol, std::vector<PlotPanel>& panels) {
  if (!run.is_object()) return Status::error("a run is not a JSON object");
  const json::Value* sequence = run.find("sequence");
  const json::Value* tracker = run.find("tracker");
  if (sequence == nullptr || !sequence->is_string()) return Status::error("a run has no \"sequence\" string");
  if (tracker == nullptr || !tracker->is_string()) return Status::error("a run has no \"tracker\" string");
  const std::string name = "run '" + tracker->as_string() + "' on '" + sequence->as_string() + "'";
  const json::Value* source = &run;
  std::string curve_key = "success_curve", auc_key = "success_auc";
  if (protocol != "ope") {
    source = run.find(protocol);
    if (source == nullptr || !source->is_object()) {
      return Status::error(name + " has no \"" + std::string(protocol) + "\" object (run the evaluator with --" +
                           std::string(protocol) + ")");
    }
    auc_key = "mean_auc";
  }
  Result<std::vector<double>> curve = read_curve(source->find(curve_key), name + ": \"" + curve_key + "\"");
  if (!curve) {
    return Status::error(curve.error() + (protocol == "ope" ? " (JSON from an older superion-eval?)" : ""));
  }
  const json::Value* auc = source->find(auc_key);
  if (auc == nullptr || !auc->is_number()) return Status::error(name + ": \"" + auc_key + "\" is missing or not a number");

  std::string title = sequence->as_string();
  if (const json::Value* degrade = run.find("degrade"); degrade != nullptr && degrade->is_string() && !degrade->as_string().empty()) {
    title += " (" + degrade->as_string() + ")";
  }
  auto panel = std::find_if(panels.begin(), panels.end(), [&](const PlotPanel& p) { return p.sequence == title; });
  if (panel == panels.end()) {
    panels.push_back(PlotPanel{title, {}});
    panel = panels.end() - 1;
  }
  panel->curves.push_back(PlotCurve{tracker->as_string(), std::move(curve).value(), auc->as_number()});
  return Status::ok();
}

// Tableau 10 (BGR): distinct on white and in grey print.
const std::vector<cv::Scalar>& palette() {
  static const std::vector<cv::Scalar> colours{
      {180, 119, 31}, {14, 127, 255}, {44, 160, 44},   {40, 39, 214},  {189, 103, 148},
      {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  return colours;
}

// A polyline, solid or dashed (the dash pattern runs on along the whole line).
void draw_polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, int thickness, bool dashed) {
  constexpr int kShift = 4;  // sub-pixel coordinates for cv::line
  auto fixed = [](const cv::Point2d& p) { return cv::Point(int(std::lround(p.x * (1 << kShift))), int(std::lround(p.y * (1 << kShift)))); };
  if (!dashed) {
    for (std::size_t i = 1; i < pts.size(); ++i) cv::line(img, fixed(pts[i - 1]), fixed(pts[i]), colour, thickness, cv::LINE_AA, kShift);
    return;
  }
  constexpr double kOn = 9.0, kOff = 6.0;
  double phase = 0.0;  // distance into the current on+off period
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], d = pts[i] - pts[i - 1];
    const double length = std::hypot(d.x, d.y);
    double s = 0.0;
    while (s < length) {
      const bool on = phase < kOn;
      const double step = std::min(length - s, on ? kOn - phase : kOn + kOff - phase);
      if (on) cv::line(img, fixed(a + d * (s / length)), fixed(a + d * ((s + step) / length)), colour, thickness, cv::LINE_AA, kShift);
      s += step;
      phase += step;
      if (phase >= kOn + kOff) phase = 0.0;
    }
  }
}

void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale, const cv::Scalar& colour, int thickness = 1) {
  cv::putText(img, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
}

void draw_panel(cv::Mat& img, const PlotPanel& panel, const PlotLayout& layout,
                const std::map<std::string, cv::Scalar>& colours) {
  const int w = img.cols, h = img.rows;
  const cv::Scalar black{0, 0, 0}, grid{225, 225, 225}, dark{90, 90, 90};
  constexpr int kLegendWidth = 220;
  const cv::Rect area{70, 44, std::max(50, w - 70 - kLegendWidth - 20), std::max(50, h - 44 - 62)};
  auto to_px = [&](double x, double y) {
    return cv::Point2d{area.x + x * area.width, area.y + (1.0 - y) * area.height};
  };

  const std::string title = "Success plots of " + upper(layout.protocol) + " - " + panel.sequence;
  double title_scale = 0.6;
  while (title_scale > 0.35 && text_size(title, title_scale).width > w - 20) title_scale -= 0.05;
  put_text(img, title, {std::max(10, area.x + area.width / 2 - text_size(title, title_scale).width / 2), 28}, title_scale, black, 1);

  // Grid every 0.1, tick labels every 0.2.
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    cv::line(img, to_px(v, 0.0), to_px(v, 1.0), grid, 1);
    cv::line(img, to_px(0.0, v), to_px(1.0, v), grid, 1);
    if (i % 2 != 0) continue;
    char label[8];
    std::snprintf(label, sizeof label, i == 0 ? "0" : i == 10 ? "1" : "%.1f", v);
    const cv::Size ts = text_size(label, 0.42);
    const cv::Point2d bx = to_px(v, 0.0), ly = to_px(0.0, v);
    put_text(img, label, {int(bx.x) - ts.width / 2, int(bx.y) + ts.height + 8}, 0.42, dark);
    put_text(img, label, {int(ly.x) - ts.width - 7, int(ly.y) + ts.height / 2}, 0.42, dark);
  }
  cv::rectangle(img, area, black, 1);

  // Axis labels; the vertical one is drawn on its own image, rotated.
  const std::string xlabel = "overlap threshold", ylabel = "success rate";
  const cv::Size xs = text_size(xlabel, 0.5);
  put_text(img, xlabel, {area.x + area.width / 2 - xs.width / 2, area.y + area.height + 46}, 0.5, black);
  const cv::Size ys = text_size(ylabel, 0.5);
  cv::Mat label(ys.height + 8, ys.width + 4, img.type(), cv::Scalar::all(255));
  put_text(label, ylabel, {2, ys.height + 2}, 0.5, black);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect at{12, std::max(0, area.y + area.height / 2 - label.rows / 2), label.cols, label.rows};
  if ((at & cv::Rect{0, 0, w, h}) == at) label.copyTo(img(at));

  // Curves in legend order (AUC, best first); a curve equal to one already drawn is dashed so that
  // both stay visible.
  std::vector<const PlotCurve*> order;
  for (const PlotCurve& c : panel.curves) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [](const PlotCurve* a, const PlotCurve* b) { return a->auc > b->auc; });
  std::vector<bool> dashed(order.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (order[j]->success.size() != order[i]->success.size()) continue;
      double diff = 0.0;
      for (std::size_t k = 0; k < order[i]->success.size(); ++k) diff = std::max(diff, std::abs(order[i]->success[k] - order[j]->success[k]));
      if (diff < 0.02 && !dashed[j]) dashed[i] = true;
    }
  }
  // Curves are drawn on a copy of the axes (a few pixels more, so that a curve along an edge keeps
  // its full width), then pasted: clipped to the axes.
  const cv::Rect clip = cv::Rect{area.x - 3, area.y - 3, area.width + 6, area.height + 6} & cv::Rect{0, 0, w, h};
  cv::Mat plot_region = img(clip);
  cv::Mat clipped = plot_region.clone();
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::vector<double>& s = order[i]->success;
    std::vector<cv::Point2d> pts;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const cv::Point2d p = to_px(double(k) / double(s.size() - 1), s[k]);
      pts.push_back(p - cv::Point2d(clip.x, clip.y));
    }
    draw_polyline(clipped, pts, colours.at(order[i]->tracker), 2, dashed[i]);
  }
  clipped.copyTo(plot_region);  // over the frame drawn above

  // Legend beside the axes.
  const int lx = area.x + area.width + 16;
  int ly = area.y + 4;
  double legend_scale = 0.45;
  for (const PlotCurve* c : order) {
    while (legend_scale > 0.3 && text_size(c->tracker + " [0.000]", legend_scale).width > kLegendWidth - 44) legend_scale -= 0.025;
  }
  const int row = std::max(16, int(std::lround(46 * legend_scale)));
  cv::rectangle(img, cv::Rect{lx - 6, ly - 4, kLegendWidth - 4, int(order.size()) * row + 10}, grid, 1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int y = ly + int(i) * row + row / 2 + 2;
    draw_polyline(img, {cv::Point2d(lx, y), cv::Point2d(lx + 30, y)}, colours.at(order[i]->tracker), 2, dashed[i]);
    put_text(img, order[i]->tracker + " [" + format_auc(order[i]->auc) + "]", {lx + 38, y + 5}, legend_scale, black);
  }
}

}  // namespace

Status add_plot_runs(const json::Value& document, std::string_view protocol, std::vector<PlotPanel>& panels) {
  if (protocol != "ope" && protocol != "tre" && protocol != "sre") {
    return Status::error("unknown protocol '" + std::string(protocol) + "' (ope, tre, sre)");
  }
  std::vector<const json::Value*> runs;
  if (document.is_array()) {
    for (const json::Value& item : document.items()) runs.push_back(&item);
  } else if (document.is_object()) {
    if (const json::Value* list = document.find("runs"); list != nullptr) {
      if (!list->is_array()) return Status::error("\"runs\" is not an array");
      for (const json::Value& item : list->items()) runs.push_back(&item);
    } else {
      runs.push_back(&document);
    }
  } else {
    return Status::error("not a JSON object or array");
  }
  if (runs.empty()) return Status::error("no runs");
  for (const json::Value* run : runs) {
    if (Status s = add_run(*run, protocol, panels); !s) return s;
  }
  return Status::ok();
}

cv::Size plot_size(std::size_t panels, const PlotLayout& layout) {
  const std::size_t n = std::max<std::size_t>(panels, 1);
  const std::size_t columns = std::min<std::size_t>(n, std::size_t(std::max(layout.columns, 1)));
  const std::size_t rows = (n + columns - 1) / columns;
  return {int(columns) * layout.panel_width, int(rows) * layout.panel_height};
}

cv::Mat draw_success_plot(const std::vector<PlotPanel>& panels, const PlotLayout& layout) {
  const cv::Size size = plot_size(panels.size(), layout);
  cv::Mat img(size, CV_8UC3, cv::Scalar::all(255));
  // One colour per tracker, the same in every panel (order of first appearance).
  std::map<std::string, cv::Scalar> colours;
  std::size_t next = 0;
  for (const PlotPanel& p : panels) {
    for (const PlotCurve& c : p.curves) {
      if (colours.count(c.tracker) == 0) colours[c.tracker] = palette()[next++ % palette().size()];
    }
  }
  const int columns = size.width / layout.panel_width;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const cv::Rect cell{int(i % std::size_t(columns)) * layout.panel_width, int(i / std::size_t(columns)) * layout.panel_height,
                        layout.panel_width, layout.panel_height};
    cv::Mat view = img(cell);
    draw_panel(view, panels[i], layout, colours);
  }
  return img;
}

}  // namespace superion::eval

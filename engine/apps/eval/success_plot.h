#pragma once
// The OTB success plot (Wu, Lim, Yang, CVPR 2013, fig. 3 style) of `superion-eval plot-success`:
// one panel per sequence, one curve per tracker (success rate against the overlap threshold),
// legend "tracker [AUC]" sorted by AUC, beside the axes so that it never covers a curve. Drawn
// with OpenCV only.
#include <opencv2/core.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "json_value.h"
#include "superion/common/result.h"

namespace superion::eval {

struct PlotCurve {
  std::string tracker;
  std::vector<double> success;  // at thresholds i / (n - 1), i = 0 .. n-1
  double auc = 0.0;
};

struct PlotPanel {
  std::string sequence;  // panel title, e.g. "otb_crossing" or "otb_crossing (noise)"
  std::vector<PlotCurve> curves;
};

struct PlotLayout {
  int panel_width = 760;
  int panel_height = 480;
  int columns = 2;               // panels per row (fewer when there are fewer panels)
  std::string protocol = "ope";  // shown in the titles: "Success plots of OPE - ..."
};

// Adds the runs of one `superion-eval track --json` document (one run object, or an object with
// "runs") to `panels`, merging by sequence (and degradation). protocol: "ope" (success_curve,
// success_auc), "tre" or "sre" (the "tre" / "sre" object's success_curve and mean_auc). An error
// naming what is missing or malformed.
Status add_plot_runs(const json::Value& document, std::string_view protocol, std::vector<PlotPanel>& panels);

// The image: columns x rows panels of panel_width x panel_height pixels (8-bit BGR).
cv::Size plot_size(std::size_t panels, const PlotLayout& layout);
cv::Mat draw_success_plot(const std::vector<PlotPanel>& panels, const PlotLayout& layout);

}  // namespace superion::eval

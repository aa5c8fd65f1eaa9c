// Box plots (PNG, cairo) of one quantity per planner, like the paper's Figs. 32 and 33:
// the box spans the quartiles, the thick line is the median, the thin line runs from the
// minimum to the maximum.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace homotopath::bench {

struct BoxSeries {
  std::string label;
  std::vector<double> values;  ///< empty: drawn as "no data"
};

struct BoxPlot {
  std::string title;
  std::string y_label;
  bool log_scale = false;
  std::optional<double> reference;  ///< a dashed horizontal line (e.g. the optimum)
  std::string reference_label;
  std::vector<BoxSeries> series;
};

/// Writes the plot to `png_path`; returns false when cairo cannot write the file.
bool write_box_plot(const BoxPlot& plot, const std::string& png_path);

/// The q-quantile (0..1) of `values` by linear interpolation; values need not be sorted.
double quantile(std::vector<double> values, double q);

}  // namespace homotopath::bench

/// @file
/// SVG plots drawn by gnuplot (Debian's gnuplot-nox), driven through a pipe. The data go inline in the
/// script, the SVG is written to a temporary file beside the destination and renamed when complete.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "output.hpp"

namespace flexarm::cli {

struct Series {
  std::string title;
  std::vector<double> x, y;  ///< a NaN in x starts a new polyline (as in the stroboscopic views)
  std::string style = "lines";
  std::string dash;  ///< e.g. "dt 2"; empty for a solid line
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  ///< same scale on x and y (pictures of the arm)
  std::string key = "top left";  ///< gnuplot's key position; "off" for none
  bool log_x = false;            ///< a logarithmic x axis (frequency responses)
};

/// The gnuplot program: $FLEXARM_GNUPLOT if set, else `gnuplot` found on PATH; empty if absent.
std::string find_gnuplot();

/// One or more panels stacked vertically in one picture.
using Figure = std::vector<Plot>;

/// The script that draws `figure` into `svg_path`. Series longer than `max_points` are thinned evenly.
std::string gnuplot_script(const Figure& figure, const std::string& svg_path, std::size_t max_points = 2500);

/// Draws `figure` as SVG into a temporary file beside `path`, returned uncommitted: commit() it once every
/// other output of the command is ready too. @throws Failure if gnuplot is absent or fails.
std::unique_ptr<AtomicFile> render_svg(const Figure& figure, const std::string& path);

}  // namespace flexarm::cli

#pragma once
// A series cut to the plot's axes: the runs of a polyline of data points (NaN where a value
// does not exist) that lie inside a rectangle of the data plane, each segment that crosses the
// rectangle's edge cut where it crosses it (Liang-Barsky), so that no line leaves the frame of
// the axes when the author chose a range narrower than the data.

#include <vector>

#include <Eigen/Core>

namespace kinviz::render {

/// A rectangle of the data plane: [xlo, xhi] x [ylo, yhi].
struct DataRect {
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
};

/// The runs of the polyline (x[k], y[k]) inside `r` (the edges and points within 1e-9 of a
/// side's length beyond them count as inside, so data the axes cover is never cut): a point
/// inside is kept as it is, a segment that crosses an edge ends or starts at the crossing, a
/// non-finite value ends a run. Runs of fewer than two points are left out. Needs x.size() ==
/// y.size().
std::vector<std::vector<Eigen::Vector2d>> clipSeries(const std::vector<double>& x,
                                                     const std::vector<double>& y,
                                                     const DataRect& r);

}  // namespace kinviz::render

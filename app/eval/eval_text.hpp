#pragma once
// The number layout of `kinviz eval`'s text: fixed six decimals in columns twelve wide, vectors
// in parentheses, matrices as aligned blocks under one label, and no negative zero (a value
// that prints as zero prints as 0.000000, whatever its sign).

#include <Eigen/Core>
#include <ostream>
#include <string>

namespace kinviz {

/// How `kinviz eval` prints numbers: angles and rates in rad or in degrees (--angles deg).
struct TextStyle {
  bool degrees = false;
};

/// One number, "%12.6f" ("-0.000000" written "0.000000"; "nan" for NaN).
std::string textNumber(double v);

/// One number as "%.6f" without padding (no negative zero either).
std::string textShort(double v);

/// "(x y z)" of textNumber.
std::string textVec(const Eigen::Vector3d& v);

/// `label` padded to `width` columns (at least one space after it).
std::string textLabel(const std::string& label, std::size_t width);

/// The rows of M, each "(a b c ...)", the first after `label` and the others under it: every
/// row starts at column `width` (the label padded as textLabel).
void appendTextBlock(std::ostream& os, const std::string& label, const Eigen::MatrixXd& M,
                     std::size_t width);

}  // namespace kinviz

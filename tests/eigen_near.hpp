#pragma once
// EXPECT_EIGEN_NEAR(a, b, tol): element-wise |a - b| <= tol; on failure prints both matrices
// and their difference.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>

namespace kinviz::testing {

template <typename A, typename B>
::testing::AssertionResult eigenNear(const char* a_expr, const char* b_expr, const char*,
                                     const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                     double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure()
           << a_expr << " is " << a.rows() << "x" << a.cols() << " but " << b_expr << " is "
           << b.rows() << "x" << b.cols();
  }
  const auto diff = (a.template cast<double>() - b.template cast<double>()).eval();
  const double err = diff.cwiseAbs().maxCoeff();
  if (err <= tol && diff.allFinite()) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(17);
  os << "max |" << a_expr << " - " << b_expr << "| = " << err << " > " << tol << "\n"
     << a_expr << " =\n"
     << a << "\n"
     << b_expr << " =\n"
     << b << "\ndifference =\n"
     << diff;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace kinviz::testing

#define EXPECT_EIGEN_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::kinviz::testing::eigenNear, a, b, tol)
#define ASSERT_EIGEN_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::kinviz::testing::eigenNear, a, b, tol)

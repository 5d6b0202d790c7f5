#pragma once
// Included (after the suite) by a test executable that re-runs a QP suite with the generic (Eigen) kernels
// instead of the AVX2 + FMA ones: WALK_QP_KERNELS is set during static initialisation, before
// the first solve reads it, and a test checks that the generic kernels are the ones in use.
#include <cstdlib>

#include <gtest/gtest.h>

#include <walk/core/qp/qp_solver.hpp>

namespace walk::test {
inline const int kForceGenericKernels = (setenv("WALK_QP_KERNELS", "generic", 1), 0);

TEST(QpKernels, GenericKernelsAreInUse) {
  EXPECT_EQ(kForceGenericKernels, 0);
  EXPECT_STREQ(ActiveSetQpSolver::kernels(), "generic");
}
}  // namespace walk::test

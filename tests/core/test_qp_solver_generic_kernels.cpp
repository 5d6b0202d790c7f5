// The whole QP solver suite (test_qp_solver.cpp) again with the generic (Eigen) kernels instead
// of the AVX2 + FMA ones, so that machines with AVX2 also test the path of those without it.
// WALK_QP_KERNELS is set during static initialisation, before the first solve reads it.
#include <cstdlib>

namespace {
const int kForceGenericKernels = (setenv("WALK_QP_KERNELS", "generic", 1), 0);
}  // namespace

#include "core/test_qp_solver.cpp"

namespace walk {
namespace {
TEST(QpKernels, GenericKernelsAreInUse) {
  EXPECT_EQ(kForceGenericKernels, 0);
  EXPECT_STREQ(ActiveSetQpSolver::kernels(), "generic");
}
}  // namespace
}  // namespace walk

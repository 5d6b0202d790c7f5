// The QP no-allocation suite (test_qp_no_allocation.cpp) again with the generic (Eigen)
// kernels instead of the AVX2 + FMA ones. WALK_QP_KERNELS is set during static initialisation,
// before the first solve reads it.
#include <cstdlib>

namespace {
const int kForceGenericKernels = (setenv("WALK_QP_KERNELS", "generic", 1), 0);
}  // namespace

#include "core/test_qp_no_allocation.cpp"

namespace walk {
namespace {
TEST(QpKernels, GenericKernelsAreInUse) {
  EXPECT_EQ(kForceGenericKernels, 0);
  EXPECT_STREQ(ActiveSetQpSolver::kernels(), "generic");
}
}  // namespace
}  // namespace walk

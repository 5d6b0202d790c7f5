// The QP no-allocation suite (test_qp_no_allocation.cpp) again with the generic (Eigen)
// kernels instead of the AVX2 + FMA ones.
#include "core/test_qp_no_allocation.cpp"
#include "core/qp_generic_kernels.hpp"  // after the suite: it may need macros before Eigen

// The whole QP solver suite (test_qp_solver.cpp) again with the generic (Eigen) kernels instead
// of the AVX2 + FMA ones, so that machines with AVX2 also test the path of those without it.
#include "core/test_qp_solver.cpp"
#include "core/qp_generic_kernels.hpp"  // after the suite: it may need macros before Eigen

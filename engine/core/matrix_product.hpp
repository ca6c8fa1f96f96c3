#pragma once
// C = A * B for the eq. 7 dual's grid sums, with AVX2 where the CPU has it and the same bits as
// Eigen's product everywhere.
//
// Why not let the compiler do it: Debian builds for the x86-64 baseline (SSE2), where Eigen's
// matrix-product kernel does two doubles per instruction and is half of a reacher dual solve.
// Building the whole project for AVX2 and FMA (ES_SIMD=x86-64-v3) halves the solve but changes
// every number (FMA rounds differently) and needs a CPU that has them; compiling one file with
// AVX for Eigen breaks the program (its templates are shared between files). This kernel is
// plain C++ on GCC vector types, compiled twice (AVX2 without FMA, and nothing: then Eigen is
// called), chosen once at run time, and it adds the products in Eigen's own order, so that a
// solve gives the same numbers on every x86-64 CPU and in the tests' recorded values.
//
// Eigen's order on SSE2 (Eigen 3.4's gebp kernel, mr = 4, nr = 4), reproduced here and checked
// bit for bit against Eigen by tests/engine/core/matrix_product_test.cpp: every C(r, c) is
// 0 + A(r, 0) B(0, c) + A(r, 1) B(1, c) + ... in order of k, except the rows of a last pair
// (rows % 4 >= 2: the one-packet path), which sum the even and the odd k of each block of 8
// separately and add the two before the k past the last whole block. Products that Eigen does
// not give to that kernel (a row or a column vector, or rows + cols + depth < 20, which Eigen
// computes coefficient-wise) and depths above kMaxDepth (where Eigen may split the depth by
// cache size) are given to Eigen.
#include "engine/core/types.hpp"

namespace es {

// A strided read-only view: element (r, c) at data[r * row_stride + c * col_stride].
struct MatrixView {
  const double* data = nullptr;
  Eigen::Index rows = 0, cols = 0, row_stride = 1, col_stride = 0;

  template <typename Derived>
  static MatrixView of(const Eigen::DenseBase<Derived>& m) {
    return {m.derived().data(), m.rows(), m.cols(), m.derived().rowStride(), m.derived().colStride()};
  }
};

enum class ProductKernel {
  eigen,  // Eigen's product
  avx2,   // the AVX2 kernel (only where the CPU has AVX2)
  fastest,
};

// The deepest product the AVX2 kernel takes (deeper ones go to Eigen).
inline constexpr Eigen::Index kMaxDepth = 128;

bool cpu_has_avx2();
// Whether `fastest` may use the AVX2 kernel (default true). Off, every product is Eigen's: the
// benchmark times the dual both ways in one run. Process-wide; the numbers do not change.
void allow_avx2_products(bool allow);
// "avx2" where `fastest` uses the AVX2 kernel on this CPU, else "eigen": what bench reports.
const char* product_kernel_name();
// Whether `fastest` would use the AVX2 kernel for this shape.
bool avx2_product_applies(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth);

// C = A * B; C must be A.rows x B.cols and must not overlap A or B.
void matrix_product(const MatrixView& A, const MatrixView& B, Eigen::Ref<Mat> C,
                    ProductKernel kernel = ProductKernel::fastest);

}  // namespace es

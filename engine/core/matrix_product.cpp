#include "engine/core/matrix_product.hpp"

#include <atomic>
#include <stdexcept>
#include <vector>

namespace es {
namespace {

using Index = Eigen::Index;

// Eigen's product on the same view, in the form the dual wrote it before (dst.noalias() = A * B,
// with A mapped as the transpose it was when its rows are contiguous), so that the fallback is
// bit for bit the old code.
void eigen_product(const MatrixView& A, const MatrixView& B, Eigen::Ref<Mat> C) {
  using Strided = Eigen::Map<const Mat, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using RowMap = Eigen::Map<const RowMajor, 0, Eigen::OuterStride<>>;
  using ColMap = Eigen::Map<const Mat, 0, Eigen::OuterStride<>>;
  auto with_rhs = [&](const auto& a) {
    if (B.row_stride == 1) {
      C.noalias() = a * ColMap(B.data, B.rows, B.cols, Eigen::OuterStride<>(B.col_stride));
    } else if (B.col_stride == 1) {
      C.noalias() = a * RowMap(B.data, B.rows, B.cols, Eigen::OuterStride<>(B.row_stride));
    } else {
      C.noalias() = a * Strided(B.data, B.rows, B.cols,
                                Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(B.col_stride, B.row_stride));
    }
  };
  if (A.row_stride == 1) {
    with_rhs(ColMap(A.data, A.rows, A.cols, Eigen::OuterStride<>(A.col_stride)));
  } else if (A.col_stride == 1) {
    with_rhs(RowMap(A.data, A.rows, A.cols, Eigen::OuterStride<>(A.row_stride)));
  } else {
    with_rhs(
        Strided(A.data, A.rows, A.cols, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(A.col_stride, A.row_stride)));
  }
}

// Not where the build itself targets AVX2 or FMA: Eigen's own kernel then uses them (x86-64-v3),
// and the compiler could fuse this kernel's multiply-adds.
#if defined(__x86_64__) && !defined(__AVX2__) && !defined(__FMA__)
#define ES_AVX2_KERNEL 1

double at(const MatrixView& m, Index r, Index c) {
  return m.data[r * m.row_stride + c * m.col_stride];
}

using v4d = double __attribute__((vector_size(32)));
using v2d = double __attribute__((vector_size(16)));

__attribute__((target("avx2"))) inline v4d load4(const double* p) {
  v4d v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
// Not zero4 + x, which adds 0 to x first (an instruction, and -0 turned to +0).
__attribute__((target("avx2"))) inline v4d broadcast4(double x) {
  return v4d{x, x, x, x};
}
__attribute__((target("avx2"))) inline void store4(double* p, v4d v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// Without "fma" in the target the compiler cannot contract a * b + c: every product and sum is
// rounded on its own, as in Eigen's SSE2 kernel.
__attribute__((target("avx2"))) void product_avx2(const MatrixView& A, const MatrixView& B, double* C, Index ldc,
                                                  std::vector<double>& pack_a, std::vector<double>& pack_b) {
  const Index m = A.rows, n = B.cols, depth = A.cols;
  const Index row_panels = m / 4, col_panels = n / 4;
  // A in panels of 4 rows (k-major inside a panel), B in panels of 4 columns: the loads of the
  // inner loop are then contiguous whatever the views' strides.
  pack_a.resize(static_cast<std::size_t>(row_panels * depth * 4));
  pack_b.resize(static_cast<std::size_t>(col_panels * depth * 4));
  for (Index p = 0; p < row_panels; ++p) {
    double* dst = pack_a.data() + p * depth * 4;
    for (Index k = 0; k < depth; ++k) {
      for (Index t = 0; t < 4; ++t) dst[k * 4 + t] = at(A, p * 4 + t, k);
    }
  }
  for (Index q = 0; q < col_panels; ++q) {
    double* dst = pack_b.data() + q * depth * 4;
    for (Index k = 0; k < depth; ++k) {
      for (Index t = 0; t < 4; ++t) dst[k * 4 + t] = at(B, k, q * 4 + t);
    }
  }
  const v4d zero4 = {0.0, 0.0, 0.0, 0.0};

  // Rows in whole panels: every element summed in order of k (Eigen's 2pX4 and 2pX1 paths).
  for (Index q = 0; q < col_panels; ++q) {
    const double* b = pack_b.data() + q * depth * 4;
    Index p = 0;
    for (; p + 2 <= row_panels; p += 2) {
      const double* a0 = pack_a.data() + p * depth * 4;
      const double* a1 = a0 + depth * 4;
      v4d c00 = zero4, c01 = zero4, c02 = zero4, c03 = zero4, c10 = zero4, c11 = zero4, c12 = zero4, c13 = zero4;
      for (Index k = 0; k < depth; ++k) {
        const v4d x0 = load4(a0 + k * 4), x1 = load4(a1 + k * 4);
        const v4d y0 = broadcast4(b[k * 4 + 0]), y1 = broadcast4(b[k * 4 + 1]);
        const v4d y2 = broadcast4(b[k * 4 + 2]), y3 = broadcast4(b[k * 4 + 3]);
        c00 += x0 * y0, c01 += x0 * y1, c02 += x0 * y2, c03 += x0 * y3;
        c10 += x1 * y0, c11 += x1 * y1, c12 += x1 * y2, c13 += x1 * y3;
      }
      double* out = C + p * 4 + q * 4 * ldc;
      store4(out, zero4 + c00), store4(out + ldc, zero4 + c01), store4(out + 2 * ldc, zero4 + c02);
      store4(out + 3 * ldc, zero4 + c03);
      store4(out + 4, zero4 + c10), store4(out + ldc + 4, zero4 + c11), store4(out + 2 * ldc + 4, zero4 + c12);
      store4(out + 3 * ldc + 4, zero4 + c13);
    }
    for (; p < row_panels; ++p) {
      const double* a0 = pack_a.data() + p * depth * 4;
      v4d c0 = zero4, c1 = zero4, c2 = zero4, c3 = zero4;
      for (Index k = 0; k < depth; ++k) {
        const v4d x0 = load4(a0 + k * 4);
        c0 += x0 * broadcast4(b[k * 4 + 0]), c1 += x0 * broadcast4(b[k * 4 + 1]);
        c2 += x0 * broadcast4(b[k * 4 + 2]), c3 += x0 * broadcast4(b[k * 4 + 3]);
      }
      double* out = C + p * 4 + q * 4 * ldc;
      store4(out, zero4 + c0), store4(out + ldc, zero4 + c1), store4(out + 2 * ldc, zero4 + c2);
      store4(out + 3 * ldc, zero4 + c3);
    }
  }
  for (Index c = col_panels * 4; c < n; ++c) {
    for (Index p = 0; p < row_panels; ++p) {
      const double* a0 = pack_a.data() + p * depth * 4;
      v4d acc = zero4;
      for (Index k = 0; k < depth; ++k) acc += load4(a0 + k * 4) * broadcast4(at(B, k, c));
      store4(C + p * 4 + c * ldc, zero4 + acc);
    }
  }

  Index r = row_panels * 4;
  if (m - r >= 2) {
    // A last pair of rows: Eigen's one-packet path, which sums the even and the odd steps of each
    // block of 8 k apart, adds the two, then the k past the last whole block (4 columns at a
    // time; a column past the last group of 4 in order of k).
    const Index peeled = depth & ~Index(7);
    const v2d zero2 = {0.0, 0.0};
    auto step = [&](Index k, Index c) { return v2d{at(A, r, k), at(A, r + 1, k)} * at(B, k, c); };
    for (Index c = 0; c < n; ++c) {
      // A column past the last group of 4 sums in order of k: no split, and +0 + +0 adds nothing.
      const Index split_end = c < col_panels * 4 ? peeled : 0;
      v2d even = zero2, odd = zero2;
      for (Index k = 0; k < split_end; ++k) (k & 1 ? odd : even) += step(k, c);
      even += odd;
      for (Index k = split_end; k < depth; ++k) even += step(k, c);
      const v2d out = zero2 + even;
      C[r + c * ldc] = out[0];
      C[r + 1 + c * ldc] = out[1];
    }
    r += 2;
  }
  for (; r < m; ++r) {
    // A last single row: in order of k.
    for (Index c = 0; c < n; ++c) {
      double acc = 0.0;
      for (Index k = 0; k < depth; ++k) acc += at(A, r, k) * at(B, k, c);
      C[r + c * ldc] = 0.0 + acc;
    }
  }
}

bool detect_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
#endif

}  // namespace

bool cpu_has_avx2() {
#ifdef ES_AVX2_KERNEL
  static const bool has = detect_avx2();
  return has;
#else
  return false;
#endif
}

namespace {
std::atomic<bool> avx2_allowed{true};

// Whether `fastest` uses the AVX2 kernel at all (on the shapes it takes).
bool avx2_in_use() {
  return cpu_has_avx2() && avx2_allowed.load(std::memory_order_relaxed);
}
}  // namespace

void allow_avx2_products(bool allow) {
  avx2_allowed.store(allow, std::memory_order_relaxed);
}

const char* product_kernel_name() {
  return avx2_in_use() ? "avx2" : "eigen";
}

bool avx2_product_applies(Index rows, Index cols, Index depth) {
  // Eigen computes products with rows + cols + depth < 20 coefficient by coefficient, a row or a
  // column vector as a matrix-vector product, and splits depths far above kMaxDepth.
  return avx2_in_use() && rows >= 2 && cols >= 2 && depth >= 1 && depth <= kMaxDepth && rows + cols + depth >= 20;
}

void matrix_product(const MatrixView& A, const MatrixView& B, Eigen::Ref<Mat> C, ProductKernel kernel) {
  if (A.cols != B.rows || C.rows() != A.rows || C.cols() != B.cols) {
    throw std::invalid_argument("matrix_product: sizes do not match");
  }
  const bool avx2 = kernel == ProductKernel::avx2 ||
                    (kernel == ProductKernel::fastest && avx2_product_applies(A.rows, B.cols, A.cols));
  if (!avx2) {
    eigen_product(A, B, C);
    return;
  }
#ifdef ES_AVX2_KERNEL
  if (!cpu_has_avx2()) throw std::logic_error("matrix_product: this CPU has no AVX2");
  thread_local std::vector<double> pack_a, pack_b;
  product_avx2(A, B, C.data(), C.outerStride(), pack_a, pack_b);
#else
  throw std::logic_error("matrix_product: no AVX2 kernel in this build");
#endif
}

}  // namespace es

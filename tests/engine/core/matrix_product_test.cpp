// The AVX2 matrix product against Eigen's, bit for bit: the dual's numbers (and every recorded
// value downstream of them) must not depend on which CPU ran it.
#include "engine/core/matrix_product.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace es {
namespace {

Mat random_matrix(std::mt19937& g, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> n;
  Mat m(rows, cols);
  // Magnitudes over many decades and both signs, as the dual's exponentials and features have:
  // a different order of summation then shows in the last bits.
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = std::exp(3 * n(g)) * (n(g) < 0 ? -1 : 1);
  return m;
}

// Bits, not values: -0 and +0 differ, and two NaNs are equal.
Eigen::Index bit_differences(const Mat& a, const Mat& b) {
  Eigen::Index d = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (std::isnan(a.data()[i]) && std::isnan(b.data()[i])) continue;
    d += std::memcmp(a.data() + i, b.data() + i, sizeof(double)) != 0;
  }
  return d;
}

#define SKIP_WITHOUT_AVX2() \
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2 (or the build targets it already)"

TEST(MatrixProduct, Avx2GivesEigensBitsForTheDualsShapes) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 g(7);
  // (rows, depth, cols) of the grid sums on 64 x 64 and 32 x 32 grids with K = 20 features and
  // 210 feature pairs, and of their partial spans.
  const Eigen::Index shapes[][3] = {{64, 20, 64},  {32, 20, 32}, {64, 64, 20},  {32, 32, 20}, {64, 64, 210},
                                    {32, 32, 210}, {63, 57, 20}, {62, 57, 210}, {5, 64, 210}, {2, 9, 11}};
  for (const auto& s : shapes) {
    const Mat A = random_matrix(g, s[0], s[1]), B = random_matrix(g, s[1], s[2]);
    Mat eigen(s[0], s[2]), avx2(s[0], s[2]);
    eigen.noalias() = A * B;
    matrix_product(MatrixView::of(A), MatrixView::of(B), avx2, ProductKernel::avx2);
    EXPECT_EQ(bit_differences(eigen, avx2), 0) << s[0] << " x " << s[1] << " x " << s[2];
  }
}

TEST(MatrixProduct, Avx2GivesEigensBitsForTransposedAndStridedViews) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 g(11);
  for (int trial = 0; trial < 300; ++trial) {
    std::uniform_int_distribution<Eigen::Index> rows(2, 70), depth(1, kMaxDepth), cols(2, 220);
    const Eigen::Index m = rows(g), k = depth(g), n = cols(g);
    if (!avx2_product_applies(m, n, k)) continue;
    // A as the transpose of a block (the covariance's E^T), B as a block of a taller matrix (its
    // pair features' middle rows) or a transpose (the grid sums' Y^T).
    const Mat E = random_matrix(g, k + 3, m + 2);
    const Mat P = random_matrix(g, k + 5, n);
    const Mat Y = random_matrix(g, n, k);
    const auto A = E.block(1, 2, k, m).transpose();
    const auto B1 = P.middleRows(2, k);
    const auto B2 = Y.transpose();
    Mat eigen1(m, n), eigen2(m, n), avx1(m, n), avx2(m, n);
    eigen1.noalias() = A * B1;
    eigen2.noalias() = A * B2;
    matrix_product(MatrixView::of(A), MatrixView::of(B1), avx1, ProductKernel::avx2);
    matrix_product(MatrixView::of(A), MatrixView::of(B2), avx2, ProductKernel::avx2);
    ASSERT_EQ(bit_differences(eigen1, avx1), 0) << m << " x " << k << " x " << n;
    ASSERT_EQ(bit_differences(eigen2, avx2), 0) << m << " x " << k << " x " << n << " (B transposed)";
  }
}

TEST(MatrixProduct, Avx2KeepsSignedZerosInfinitiesAndNaNsAsEigenDoes) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 g(3);
  Mat A = random_matrix(g, 23, 19), B = random_matrix(g, 19, 9);
  A.row(0).setConstant(-0.0);  // sums of -0 products: +0 in Eigen (its accumulator starts at +0)
  A(1, 3) = std::numeric_limits<double>::infinity();
  A(2, 4) = std::numeric_limits<double>::quiet_NaN();
  B(5, 1) = 0.0;
  A(6, 5) = std::numeric_limits<double>::infinity();  // inf * 0: NaN in column 1
  Mat eigen(23, 9), avx2(23, 9);
  eigen.noalias() = A * B;
  matrix_product(MatrixView::of(A), MatrixView::of(B), avx2, ProductKernel::avx2);
  EXPECT_EQ(bit_differences(eigen, avx2), 0);
  EXPECT_TRUE(std::isnan(avx2(6, 1)));
}

TEST(MatrixProduct, ShapesEigenTreatsApartGoToEigen) {
  // Vectors (Eigen's matrix-vector product), tiny products (coefficient-wise) and deep ones
  // (Eigen may split the depth by cache size) are not the kernel's.
  EXPECT_FALSE(avx2_product_applies(1, 64, 210));
  EXPECT_FALSE(avx2_product_applies(64, 1, 20));
  EXPECT_FALSE(avx2_product_applies(7, 9, 3));
  EXPECT_FALSE(avx2_product_applies(64, 64, kMaxDepth + 1));
  EXPECT_FALSE(avx2_product_applies(64, 64, 0));
  std::mt19937 g(5);
  const Mat A = random_matrix(g, 1, 64), B = random_matrix(g, 64, 210);
  Mat eigen(1, 210), fastest(1, 210);
  eigen.noalias() = A * B;
  matrix_product(MatrixView::of(A), MatrixView::of(B), fastest);
  EXPECT_EQ(bit_differences(eigen, fastest), 0);
}

TEST(MatrixProduct, RejectsMismatchedSizes) {
  const Mat A = Mat::Ones(4, 5), B = Mat::Ones(6, 3);
  Mat C(4, 3);
  EXPECT_THROW(matrix_product(MatrixView::of(A), MatrixView::of(B), C), std::invalid_argument);
  const Mat B2 = Mat::Ones(5, 3);
  Mat wrong(3, 3);
  EXPECT_THROW(matrix_product(MatrixView::of(A), MatrixView::of(B2), wrong), std::invalid_argument);
}

}  // namespace
}  // namespace es

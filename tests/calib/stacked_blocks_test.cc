// The exchange's kernels over stacked candidates (calib/stacked_blocks.h):
// the packed product and the block Gram updates against plain scalar
// loops with the documented order of operations, to the last bit. The
// scalar loops compile for baseline x86-64 here, so equality also shows that
// the clone the program picked (AVX-512, AVX2 or baseline) gives the same
// numbers as any other machine would.

#include "calib/stacked_blocks.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace testbed::calib {
namespace {

Eigen::MatrixXd Random(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = g(rng);
  return m;
}

// Y(r, j) = Σ_i J(r, i)·B(i, j), i in order, one rounding per term.
Eigen::MatrixXd ScalarProduct(const Eigen::MatrixXd& J, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd Y(J.rows(), B.cols());
  for (Eigen::Index r = 0; r < J.rows(); ++r) {
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      double acc = 0.0;
      for (Eigen::Index i = 0; i < J.cols(); ++i) acc = std::fma(J(r, i), B(i, j), acc);
      Y(r, j) = acc;
    }
  }
  return Y;
}

TEST(StackedBlocksTest, PackedProductIsTheScalarSumBitForBit) {
  std::mt19937_64 rng(5);
  // Row counts off the 32-row panels; column counts through every grouping
  // of four, two and one columns, and the exchange's p × p refresh.
  for (const Eigen::Index rows : {1, 31, 32, 33, 100, 487}) {
    const Eigen::MatrixXd J = Random(rows, 37, rng);
    const TallMatrix packed(J);
    EXPECT_EQ(packed.rows(), rows);
    for (const Eigen::Index k : {1, 2, 3, 5, 7, 9, 18, 24, 37}) {
      const Eigen::MatrixXd B = Random(37, k, rng);
      Eigen::MatrixXd Y;
      Eigen::VectorXd norms;
      packed.Multiply(B, &Y, &norms);
      const Eigen::MatrixXd expected = ScalarProduct(J, B);
      ASSERT_EQ(Y.rows(), rows);
      ASSERT_EQ(Y.cols(), k);
      for (Eigen::Index r = 0; r < rows; ++r) {
        double norm = 0.0;
        for (Eigen::Index j = 0; j < k; ++j) {
          ASSERT_EQ(Y(r, j), expected(r, j)) << rows << " rows, k " << k << " at " << r << "," << j;
          norm = std::fma(expected(r, j), expected(r, j), norm);
        }
        ASSERT_EQ(norms[r], norm) << rows << " rows, k " << k << " row " << r;
      }
    }
  }
}

TEST(StackedBlocksTest, ProductRefusesMismatchedShapes) {
  std::mt19937_64 rng(6);
  const TallMatrix packed(Random(40, 10, rng));
  Eigen::MatrixXd Y;
  EXPECT_THROW(packed.Multiply(Random(9, 3, rng), &Y), std::invalid_argument);
}

TEST(StackedBlocksTest, BlockGramUpdatesAreTheScalarSumsBitForBit) {
  std::mt19937_64 rng(7);
  // Block sizes with their own compiled loops (3, 6, 9, 12) and without
  // (1, 5, 24), mixed as a user's reflector counts would be.
  const std::vector<Eigen::Index> sizes = {9, 3, 6, 12, 5, 1, 24, 9, 9};
  std::vector<Eigen::Index> offsets = {0};
  for (const Eigen::Index k : sizes) offsets.push_back(offsets.back() + k);
  CandidateBlocks blocks(offsets);
  for (double& v : blocks.values) v = std::normal_distribution<double>(0.0, 1.0)(rng);
  const CandidateBlocks before = blocks;
  const Eigen::MatrixXd plus = Random(offsets.back(), 9, rng);
  const Eigen::MatrixXd minus = Random(offsets.back(), 6, rng);
  UpdateBlockGrams(plus, minus, &blocks);
  for (int c = 0; c < blocks.size(); ++c) {
    const Eigen::Index k = blocks.Rows(c), o = offsets[static_cast<size_t>(c)];
    for (Eigen::Index b = 0; b < k; ++b) {
      for (Eigen::Index a = 0; a < k; ++a) {
        double v = before.Block(c)[a + b * k];
        for (Eigen::Index j = 0; j < plus.cols(); ++j) v += plus(o + a, j) * plus(o + b, j);
        for (Eigen::Index j = 0; j < minus.cols(); ++j) v += (-minus(o + a, j)) * minus(o + b, j);
        ASSERT_EQ(blocks.Block(c)[a + b * k], v) << "block " << c << " (" << k << " rows)";
      }
    }
    // One block on its own: the same sums as the whole update's first part.
    std::vector<double> single(before.Block(c), before.Block(c) + k * k);
    AddGramTo(single.data(), k, plus.data() + o, plus.rows(), plus.cols());
    for (Eigen::Index b = 0; b < k; ++b) {
      for (Eigen::Index a = 0; a < k; ++a) {
        double v = before.Block(c)[a + b * k];
        for (Eigen::Index j = 0; j < plus.cols(); ++j) v += plus(o + a, j) * plus(o + b, j);
        ASSERT_EQ(single[static_cast<size_t>(a + b * k)], v) << "block " << c;
      }
    }
  }
}

TEST(StackedBlocksTest, GramUpdateRefusesProductsOfAnotherHeight) {
  std::mt19937_64 rng(8);
  CandidateBlocks blocks({0, 3, 6});
  EXPECT_THROW(UpdateBlockGrams(Random(6, 2, rng), Random(5, 2, rng), &blocks),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::calib

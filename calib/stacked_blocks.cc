#include "calib/stacked_blocks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define TESTBED_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TESTBED_VECTOR_CLONES
#endif
// Inlined into each clone, so that it is compiled for that clone's ISA.
#define TESTBED_INTO_CLONE __attribute__((always_inline)) inline

namespace testbed::calib {
namespace {

// Rows per panel: a panel of 37 columns is 9.5 KB and stays in L1 while all
// columns of Y are formed from it. The last panel is padded with zero rows.
constexpr long kPanelRows = 32;

// Y[r, j0 + m] = Σ_i P[r, i]·B[i, j0 + m], m < kCols, for one panel P,
// summed over i in order with one rounding per term. Each load of P serves
// kCols columns, and the kCols·kPanelRows sums are independent, which hides
// the latency of the fused multiply-adds. norms[r] += Σ_m Y[r, j0 + m]², m
// in order, if norms is given.
template <int kCols>
TESTBED_INTO_CLONE void PanelColumns(const double* P, long p, const double* B, long j0, double* Y,
                                     long ld_y, long rows, double* norms) {
  double acc[kCols][kPanelRows] = {};
  for (long i = 0; i < p; ++i) {
    const double* col = P + i * kPanelRows;
    for (int m = 0; m < kCols; ++m) {
      const double b = B[i + (j0 + m) * p];
      for (long r = 0; r < kPanelRows; ++r) acc[m][r] = std::fma(col[r], b, acc[m][r]);
    }
  }
  for (int m = 0; m < kCols; ++m)
    for (long r = 0; r < rows; ++r) Y[r + (j0 + m) * ld_y] = acc[m][r];
  if (norms == nullptr) return;
  for (int m = 0; m < kCols; ++m)
    for (long r = 0; r < kPanelRows; ++r) norms[r] = std::fma(acc[m][r], acc[m][r], norms[r]);
}

TESTBED_VECTOR_CLONES
void MultiplyPanels(const double* panels, long n, long p, const double* B, long k, double* Y,
                    double* row_norms) {
  for (long r0 = 0; r0 < n; r0 += kPanelRows) {
    const double* P = panels + r0 * p;
    const long rows = std::min(kPanelRows, n - r0);
    double norms[kPanelRows] = {};
    double* nrm = row_norms != nullptr ? norms : nullptr;
    // Groups of four columns (16 independent sums); measured faster on
    // AVX-512 than groups of three or five.
    long j = 0;
    for (; j + 4 <= k; j += 4) PanelColumns<4>(P, p, B, j, Y + r0, n, rows, nrm);
    if (j + 2 <= k) {
      PanelColumns<2>(P, p, B, j, Y + r0, n, rows, nrm);
      j += 2;
    }
    if (j < k) PanelColumns<1>(P, p, B, j, Y + r0, n, rows, nrm);
    if (nrm != nullptr) std::copy(norms, norms + rows, row_norms + r0);
  }
}

// block(a, b) += Σ_j P(a, j)·P(b, j) − Σ_j N(a, j)·N(b, j) for one k × k
// block (P: k rows of p_cols columns at leading dimension ld_p; N likewise),
// j in order, P before N, each term rounded once and added (no fused
// multiply-add, so that every clone and every block size gives the same
// sums). K > 0: the block size known when compiling (the usual 3, 6, 9 or 12
// rows of one to four reflectors): the whole block is held in vectors of
// eight and four (split by the compiler where the ISA's are narrower) and
// its k columns are updated together, so that their sums do not wait on one
// another. K = 0: any k.
using Vec8 = double __attribute__((vector_size(64)));
using Vec4 = double __attribute__((vector_size(32)));

template <long K>
struct BlockRegisters {
  static constexpr long k8 = K / 8, k4 = (K % 8) / 4, kTail = K % 4, tail0 = 8 * k8 + 4 * k4;
  Vec8 v8[K][k8 > 0 ? k8 : 1];
  Vec4 v4[K][k4 > 0 ? k4 : 1];
  double tail[K][kTail > 0 ? kTail : 1];

  TESTBED_INTO_CLONE void Load(const double* block) {
    for (long b = 0; b < K; ++b) {
      const double* column = block + b * K;
      for (long v = 0; v < k8; ++v) std::memcpy(&v8[b][v], column + 8 * v, sizeof(Vec8));
      for (long v = 0; v < k4; ++v) std::memcpy(&v4[b][v], column + 8 * k8 + 4 * v, sizeof(Vec4));
      for (long t = 0; t < kTail; ++t) tail[b][t] = column[tail0 + t];
    }
  }
  TESTBED_INTO_CLONE void Store(double* block) const {
    for (long b = 0; b < K; ++b) {
      double* column = block + b * K;
      for (long v = 0; v < k8; ++v) std::memcpy(column + 8 * v, &v8[b][v], sizeof(Vec8));
      for (long v = 0; v < k4; ++v) std::memcpy(column + 8 * k8 + 4 * v, &v4[b][v], sizeof(Vec4));
      for (long t = 0; t < kTail; ++t) column[tail0 + t] = tail[b][t];
    }
  }
  // += (sign·y)(y)ᵀ for one column y of K values.
  TESTBED_INTO_CLONE void AddOuter(const double* y, double sign) {
    Vec8 y8[k8 > 0 ? k8 : 1];
    Vec4 y4[k4 > 0 ? k4 : 1];
    for (long v = 0; v < k8; ++v) {
      std::memcpy(&y8[v], y + 8 * v, sizeof(Vec8));
      y8[v] = sign * y8[v];
    }
    for (long v = 0; v < k4; ++v) {
      std::memcpy(&y4[v], y + 8 * k8 + 4 * v, sizeof(Vec4));
      y4[v] = sign * y4[v];
    }
    for (long b = 0; b < K; ++b) {
      const double yb = y[b];
      for (long v = 0; v < k8; ++v) v8[b][v] += y8[v] * yb;
      for (long v = 0; v < k4; ++v) v4[b][v] += y4[v] * yb;
      for (long t = 0; t < kTail; ++t) tail[b][t] += (sign * y[tail0 + t]) * yb;
    }
  }
};

template <long K>
TESTBED_INTO_CLONE void UpdateGram(double* block, long k_any, const double* P, long ld_p,
                                   long p_cols, const double* N, long ld_n, long n_cols) {
  if constexpr (K > 0) {
    BlockRegisters<K> r;
    r.Load(block);
    for (long j = 0; j < p_cols; ++j) r.AddOuter(P + j * ld_p, 1.0);
    for (long j = 0; j < n_cols; ++j) r.AddOuter(N + j * ld_n, -1.0);
    r.Store(block);
  } else {
    const long k = k_any;
    for (long b = 0; b < k; ++b) {
      for (long j = 0; j < p_cols; ++j)
        for (long a = 0; a < k; ++a) block[a + b * k] += P[a + j * ld_p] * P[b + j * ld_p];
      for (long j = 0; j < n_cols; ++j)
        for (long a = 0; a < k; ++a) block[a + b * k] += (-N[a + j * ld_n]) * N[b + j * ld_n];
    }
  }
}

TESTBED_INTO_CLONE void UpdateGramOfSize(double* block, long k, const double* P, long ld_p,
                                         long p_cols, const double* N, long ld_n, long n_cols) {
  switch (k) {
    case 3:
      return UpdateGram<3>(block, k, P, ld_p, p_cols, N, ld_n, n_cols);
    case 6:
      return UpdateGram<6>(block, k, P, ld_p, p_cols, N, ld_n, n_cols);
    case 9:
      return UpdateGram<9>(block, k, P, ld_p, p_cols, N, ld_n, n_cols);
    case 12:
      return UpdateGram<12>(block, k, P, ld_p, p_cols, N, ld_n, n_cols);
    default:
      return UpdateGram<0>(block, k, P, ld_p, p_cols, N, ld_n, n_cols);
  }
}

TESTBED_VECTOR_CLONES
void UpdateGrams(const double* P, long p_cols, const double* N, long n_cols, long n,
                 long num_blocks, const Eigen::Index* row_offset, const Eigen::Index* block_offset,
                 double* values) {
  for (long c = 0; c < num_blocks; ++c) {
    UpdateGramOfSize(values + block_offset[c], row_offset[c + 1] - row_offset[c], P + row_offset[c],
                     n, p_cols, N + row_offset[c], n, n_cols);
  }
}

TESTBED_VECTOR_CLONES
void UpdateOneGram(double* block, long k, const double* y, long ld, long cols) {
  UpdateGramOfSize(block, k, y, ld, cols, y, ld, 0);
}

}  // namespace

TallMatrix::TallMatrix(const Eigen::MatrixXd& J) : rows_(J.rows()), cols_(J.cols()) {
  const Eigen::Index num_panels = (rows_ + kPanelRows - 1) / kPanelRows;
  panels_.assign(static_cast<size_t>(num_panels * kPanelRows * cols_), 0.0);
  for (Eigen::Index r = 0; r < rows_; ++r) {
    double* panel = panels_.data() + (r / kPanelRows) * kPanelRows * cols_;
    for (Eigen::Index i = 0; i < cols_; ++i) panel[i * kPanelRows + r % kPanelRows] = J(r, i);
  }
}

void TallMatrix::Multiply(const Eigen::MatrixXd& B, Eigen::MatrixXd* Y,
                          Eigen::VectorXd* row_norms) const {
  if (B.rows() != cols_)
    throw std::invalid_argument("TallMatrix::Multiply: inner dimensions differ");
  Y->resize(rows_, B.cols());
  if (row_norms != nullptr) row_norms->resize(rows_);
  MultiplyPanels(panels_.data(), rows_, cols_, B.data(), B.cols(), Y->data(),
                 row_norms != nullptr ? row_norms->data() : nullptr);
}

void StackCandidates(const std::vector<Eigen::MatrixXd>& candidates, const char* who,
                     Eigen::MatrixXd* J, std::vector<Eigen::Index>* row_offsets) {
  if (candidates.empty()) throw std::invalid_argument(std::string(who) + ": no candidates");
  const Eigen::Index p = candidates.front().cols();
  row_offsets->assign(1, 0);
  for (const Eigen::MatrixXd& Jc : candidates) {
    if (Jc.cols() != p) throw std::invalid_argument(std::string(who) + ": column counts differ");
    if (Jc.rows() > kMaxCandidateRows) {
      throw std::invalid_argument(std::string(who) + ": a candidate has " +
                                  std::to_string(Jc.rows()) + " rows (at most " +
                                  std::to_string(kMaxCandidateRows) + ")");
    }
    row_offsets->push_back(row_offsets->back() + Jc.rows());
  }
  J->resize(row_offsets->back(), p);
  for (size_t c = 0; c < candidates.size(); ++c)
    J->middleRows((*row_offsets)[c], candidates[c].rows()) = candidates[c];
}

bool InverseFactor(const SmallBlock& D, SmallBlock* L) {
  const Eigen::LLT<SmallBlock> llt(D);
  if (llt.info() != Eigen::Success) return false;
  const SmallBlock K = llt.solve(SmallBlock::Identity(D.rows(), D.cols()));
  *L = Eigen::LLT<SmallBlock>(K).matrixL();
  return true;
}

bool ExchangeInformation(const Eigen::Ref<const Eigen::MatrixXd>& J_o,
                         const Eigen::Ref<const Eigen::MatrixXd>& J_in, Eigen::MatrixXd* M,
                         Eigen::MatrixXd* M_inv) {
  const Eigen::MatrixXd M_minus = *M - J_o.transpose() * J_o;
  *M = M_minus + J_in.transpose() * J_in;
  const Eigen::LLT<Eigen::MatrixXd> llt(*M);
  if (llt.info() != Eigen::Success) return false;
  *M_inv = llt.solve(Eigen::MatrixXd::Identity(M->rows(), M->cols()));
  return true;
}

CandidateBlocks::CandidateBlocks(std::vector<Eigen::Index> row_offsets)
    : row_offset(std::move(row_offsets)) {
  block_offset.assign(1, 0);
  for (int c = 0; c < size(); ++c) block_offset.push_back(block_offset.back() + Rows(c) * Rows(c));
  values.assign(static_cast<size_t>(block_offset.back()), 0.0);
}

void UpdateBlockGrams(const Eigen::Ref<const Eigen::MatrixXd>& plus,
                      const Eigen::Ref<const Eigen::MatrixXd>& minus, CandidateBlocks* blocks) {
  const Eigen::Index n = blocks->row_offset.back();
  if (plus.rows() != n || minus.rows() != n)
    throw std::invalid_argument("UpdateBlockGrams: the products do not match the blocks");
  if ((plus.cols() > 1 && plus.outerStride() != n) ||
      (minus.cols() > 1 && minus.outerStride() != n))
    throw std::invalid_argument("UpdateBlockGrams: columns not one block height apart");
  // An empty side has no storage (a null pointer no offset may be added
  // to): it is given the other side's, which it never reads.
  const double* p = plus.cols() > 0 ? plus.data() : minus.data();
  const double* m = minus.cols() > 0 ? minus.data() : plus.data();
  UpdateGrams(p, plus.cols(), m, minus.cols(), n, blocks->size(), blocks->row_offset.data(),
              blocks->block_offset.data(), blocks->values.data());
}

void AddGramTo(double* block, Eigen::Index k, const double* y, Eigen::Index ld, Eigen::Index cols) {
  UpdateOneGram(block, k, y, ld, cols);
}

}  // namespace testbed::calib

// The only translation unit of the library that instantiates Eigen for std::complex<float>;
// compiled with -march=native when BHYDRO_NATIVE is on (plugin/CMakeLists.txt), Eigen's alignment
// pinned to the baseline's 16 bytes, and every matrix crossing the interface a plain pointer read
// through unaligned Maps.
#include "dense_lu.h"

#include <Eigen/Dense>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace bhydro::bem::detail {

using CF = std::complex<float>;
using CD = std::complex<double>;
using MatF = Eigen::Matrix<CF, Eigen::Dynamic, Eigen::Dynamic>;
using MatD = Eigen::Matrix<CD, Eigen::Dynamic, Eigen::Dynamic>;
using ConstMapD = Eigen::Map<const MatD, Eigen::Unaligned>;

namespace {

// Runs f with Eigen on one thread. Inside a parallel region (frequencies solved concurrently,
// frequency_parallel.h) Eigen's products are serial already and Eigen's global thread count is
// left alone: setting it there from two threads at once would race.
template <class F>
void onOneThread(F&& f) {
#ifdef _OPENMP
  if (omp_in_parallel()) {
    f();
    return;
  }
#endif
  const int threads = Eigen::nbThreads();
  Eigen::setNbThreads(1);
  f();
  Eigen::setNbThreads(threads);
}

MatF toFloat(const CD* a, Eigen::Index rows, Eigen::Index cols) {
  MatF m(rows, cols);
  const std::size_t count = std::size_t(rows) * std::size_t(cols);
  CF* p = m.data();
  for (std::size_t k = 0; k < count; ++k) p[k] = CF(float(a[k].real()), float(a[k].imag()));
  return m;
}

}  // namespace

struct FloatLU::Impl {
  MatF m;  // factorised in place (no second N x N copy)
  std::unique_ptr<Eigen::PartialPivLU<Eigen::Ref<MatF>>> lu;
  int n = 0;
};

FloatLU::FloatLU(const CD* a, int n, const CD* u, const CD* v, int rank, double alpha) : impl_(new Impl) {
  impl_->n = n;
  impl_->m = toFloat(a, n, n);
  // Eigen's OpenMP-parallel blocked LU spends more time synchronising than computing at these
  // sizes on two cores; one thread is faster (docs/performance-bem.md).
  onOneThread([&] {
    if (rank > 0) impl_->m.noalias() += CF(float(alpha)) * (toFloat(u, n, rank) * toFloat(v, rank, n));
    impl_->lu = std::make_unique<Eigen::PartialPivLU<Eigen::Ref<MatF>>>(impl_->m);
  });
}

FloatLU::~FloatLU() = default;

void FloatLU::solveInPlace(CD* b, int nrhs) const {
  const int n = impl_->n;
  const MatF x = toFloat(b, n, nrhs);
  MatF y;
  onOneThread([&] { y = impl_->lu->solve(x); });
  const std::size_t count = std::size_t(n) * std::size_t(nrhs);
  for (std::size_t k = 0; k < count; ++k) b[k] = CD(y.data()[k].real(), y.data()[k].imag());
}

void residual(const CD* a, int n, const CD* u, const CD* v, int rank, double alpha, const CD* x, const CD* b,
              int cols, CD* r) {
  const ConstMapD A(a, n, n), X(x, n, cols), B(b, n, cols);
  Eigen::Map<MatD, Eigen::Unaligned> R(r, n, cols);
  onOneThread([&] {
    R = B;
    R.noalias() -= A * X;
    if (rank > 0) {
      const ConstMapD U(u, n, rank), V(v, rank, n);
      const MatD VX = V * X;
      R.noalias() -= alpha * (U * VX);
    }
  });
}

}  // namespace bhydro::bem::detail

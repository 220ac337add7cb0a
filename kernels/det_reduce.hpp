// Deterministic sums: fixed chunks summed in order, independent of the thread count, so that
// every reported figure has the same bits for OMP_NUM_THREADS = 1 and 2 (a parallel_reduce
// would not). Used only at sampling steps.
#pragma once
#include "device_state.hpp"

namespace gbdvib {

// The items a chunk sums, in order.
constexpr int det_sum_chunk = 1024;

// One chunk's sum per work item. A functor, not a lambda: `term` is usually a KOKKOS_LAMBDA,
// and nvcc cannot name an extended lambda whose enclosing template is instantiated on another.
template <class Term>
struct ChunkSums {
  Term term;
  View1<double> partial;
  int n;
  KOKKOS_INLINE_FUNCTION void operator()(const int c) const {
    const int end = (c + 1) * det_sum_chunk < n ? (c + 1) * det_sum_chunk : n;
    double s = 0.0;
    for (int i = c * det_sum_chunk; i < end; ++i) s += term(i);
    partial(c) = s;
  }
};

class DetSum {
 public:
  static constexpr int chunk = det_sum_chunk;

  // Σ_{i<n} term(i) for a device functor `term` returning double.
  template <class Term>
  double operator()(int n, const Term& term) {
    if (n <= 0) return 0.0;
    const int nchunk = (n + chunk - 1) / chunk;
    if (int(partial_.extent(0)) < nchunk) {
      partial_ = View1<double>("det_sum_partial", nchunk);
      host_ = Kokkos::create_mirror_view(partial_);
    }
    Kokkos::parallel_for("det_sum", Kokkos::RangePolicy<ExecSpace>(0, nchunk), ChunkSums<Term>{term, partial_, n});
    Kokkos::deep_copy(host_, partial_);
    double s = 0.0;
    for (int c = 0; c < nchunk; ++c) s += host_(c);
    return s;
  }

 private:
  View1<double> partial_;
  typename View1<double>::HostMirror host_;
};

}  // namespace gbdvib

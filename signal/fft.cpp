/// \file FFTW3 wrappers. FFTW_ESTIMATE plans: records are transformed a few times each, so
/// measuring plans would cost more than it saves. Plan creation is not thread-safe in FFTW;
/// a mutex serialises it, execution runs unlocked on private arrays.
#include "signal/fft.h"

#include <fftw3.h>

#include <cstring>
#include <memory>
#include <mutex>

#include "common/error.h"

namespace tmdfe::signal {

namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using FftwArray = std::unique_ptr<T[], FftwFree>;

template <class T>
FftwArray<T> allocate(Index n) {
  T* p = static_cast<T*>(fftw_malloc(sizeof(T) * static_cast<size_t>(n > 0 ? n : 1)));
  if (p == nullptr) throw NumericalError("FFTW: out of memory for a transform of " +
                                         std::to_string(n) + " points");
  return FftwArray<T>(p);
}

}  // namespace

ComplexVector real_fft(const Vector& x) {
  const Index n = static_cast<Index>(x.size());
  TMDFE_ASSERT(n >= 1);
  const Index m = n / 2 + 1;
  auto in = allocate<double>(n);
  auto out = allocate<fftw_complex>(m);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan = fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
  }
  TMDFE_ASSERT(plan != nullptr);
  std::memcpy(in.get(), x.data(), sizeof(double) * static_cast<size_t>(n));
  fftw_execute(plan);
  ComplexVector X(m);
  for (Index k = 0; k < m; ++k) X[k] = Complex(out[k][0], out[k][1]);
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  return X;
}

Vector inverse_real_fft(const ComplexVector& X, Index n) {
  TMDFE_ASSERT(n >= 1 && X.size() == n / 2 + 1);
  const Index m = n / 2 + 1;
  auto in = allocate<fftw_complex>(m);
  auto out = allocate<double>(n);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    // c2r destroys its input by default; the input is a private copy.
    plan = fftw_plan_dft_c2r_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
  }
  TMDFE_ASSERT(plan != nullptr);
  for (Index k = 0; k < m; ++k) {
    in[k][0] = X[k].real();
    in[k][1] = X[k].imag();
  }
  in[0][1] = 0.0;
  if (n % 2 == 0) in[m - 1][1] = 0.0;
  fftw_execute(plan);
  Vector x = Eigen::Map<const Vector>(out.get(), n);
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan);
  }
  return x;
}

}  // namespace tmdfe::signal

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

/// An FFTW plan, made and destroyed under the planner mutex.
class Plan {
 public:
  /// make() returns the new plan (called with the mutex held).
  template <class Make>
  explicit Plan(Make make) {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan_ = make();
    TMDFE_ASSERT(plan_ != nullptr);
  }
  ~Plan() {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(plan_);
  }
  Plan(const Plan&) = delete;
  Plan& operator=(const Plan&) = delete;

  void execute() const { fftw_execute(plan_); }

 private:
  fftw_plan plan_ = nullptr;
};

}  // namespace

ComplexVector real_fft(const Vector& x) {
  const Index n = static_cast<Index>(x.size());
  TMDFE_ASSERT(n >= 1);
  const Index m = n / 2 + 1;
  auto in = allocate<double>(n);
  auto out = allocate<fftw_complex>(m);
  const Plan plan([&] { return fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE); });
  std::memcpy(in.get(), x.data(), sizeof(double) * static_cast<size_t>(n));
  plan.execute();
  ComplexVector X(m);
  for (Index k = 0; k < m; ++k) X[k] = Complex(out[k][0], out[k][1]);
  return X;
}

Vector inverse_real_fft(const ComplexVector& X, Index n) {
  TMDFE_ASSERT(n >= 1 && X.size() == n / 2 + 1);
  const Index m = n / 2 + 1;
  auto in = allocate<fftw_complex>(m);
  auto out = allocate<double>(n);
  // c2r destroys its input by default; the input is a private copy.
  const Plan plan([&] { return fftw_plan_dft_c2r_1d(n, in.get(), out.get(), FFTW_ESTIMATE); });
  for (Index k = 0; k < m; ++k) {
    in[k][0] = X[k].real();
    in[k][1] = X[k].imag();
  }
  in[0][1] = 0.0;
  if (n % 2 == 0) in[m - 1][1] = 0.0;
  plan.execute();
  return Eigen::Map<const Vector>(out.get(), n);
}

}  // namespace tmdfe::signal

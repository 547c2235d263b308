#pragma once
/// \file Real-data FFTs through FFTW3 (no hand-written transform).
#include "signal/time_history.h"

namespace tmdfe::signal {

/// Forward real DFT \f$ X_k = \sum_{n=0}^{N-1} x_n e^{-2\pi i kn/N} \f$, k = 0 … N/2
/// (N/2+1 lines, unnormalised). Any N ≥ 1.
ComplexVector real_fft(const Vector& x);

/// Inverse of real_fft without the 1/N: \f$ x_n = \sum_{k=0}^{N-1} X_k e^{2\pi i kn/N} \f$
/// with the Hermitian half X (size N/2+1) completing the other lines. The imaginary part of
/// X_0 (and of X_{N/2} for even N) is ignored.
Vector inverse_real_fft(const ComplexVector& X, Index n);

}  // namespace tmdfe::signal

# signal/: time histories, spectra, filters (FFTW3). Filled in by the signal work.

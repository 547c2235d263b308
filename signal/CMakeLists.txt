# Time histories, spectra, Butterworth filters, simulated measurements (FFTW3).
tmdfe_library(tmdfe_signal tmdfe::signal signal
  SOURCES csv_table.cpp csv_reader.cpp fft.cpp window.cpp spectrum.cpp butterworth.cpp synthesis.cpp
          evaluation.cpp
  PUBLIC tmdfe::common
  PRIVATE PkgConfig::FFTW3)

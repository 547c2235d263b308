# signal/: time histories, spectra, Butterworth filters, simulated measurements (FFTW3).
add_library(tmdfe_signal
  csv_reader.cpp
  fft.cpp
  window.cpp
  spectrum.cpp
  butterworth.cpp
  synthesis.cpp
  evaluation.cpp)
add_library(tmdfe::signal ALIAS tmdfe_signal)
target_link_libraries(tmdfe_signal PUBLIC tmdfe::common PRIVATE PkgConfig::FFTW3 tmdfe_warnings)

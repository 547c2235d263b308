tmdfe_library(tmdfe_common tmdfe::common common
  SOURCES error.cpp atomic_output.cpp format.cpp progress.cpp
  PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(tmdfe_common PUBLIC cxx_std_20)

tmdfe_add_test(signal_tests
  spectrum_test.cpp
  butterworth_test.cpp
  synthesis_test.cpp
  evaluation_test.cpp
  csv_reader_test.cpp
  csv_table_test.cpp
  LIBS tmdfe::signal)

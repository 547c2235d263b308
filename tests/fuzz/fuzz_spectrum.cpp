// libFuzzer target: the spectrum-load table reader of the case format (the CSV file of a
// `type: spectrum` load, study/case/read_case_spectrum.cpp). Only InputError may come out.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/error.h"
#include "study/case/read_case_parts.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tmdfe::study;
  static const std::string case_file = "case.yaml";
  const detail::Field field(case_file, YAML::Node("forces.csv"), "loads.measured[0].file",
                            tmdfe::SourceLocation{case_file, 12, 40});
  LoadDef load;
  load.kind = LoadDef::Kind::spectrum;
  load.file = "forces.csv";
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    detail::parse_spectrum(in, field, load);
  } catch (const tmdfe::InputError&) {
  }
  return 0;
}

// libFuzzer target: the case reader, YAML text → validated study::Case (study::parse_case).
// The only expected way out is InputError; any other exception, a crash, a leak, a hang or
// undefined behaviour is a bug. The case sits in a folder that does not exist, so the files
// it names (spectrum tables, meshes) are never found and the fuzzer touches no file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "study/case/case.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tmdfe::study::parse_case(text, "/nonexistent-tmdfe-fuzz/case.yaml");
  } catch (const tmdfe::InputError&) {
  }
  return 0;
}

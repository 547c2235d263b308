// Runs a fuzz target (LLVMFuzzerTestOneInput) once on every file of the folders or files
// given, without libFuzzer: the corpus regression of `make test`, built by the ordinary
// compiler. An exception other than the target's expected InputError ends the program
// (std::terminate), so ctest reports the input that broke the reader.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(f)),
                                std::istreambuf_iterator<char>());
  std::fprintf(stderr, "%s\n", p.c_str());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    if (std::filesystem::is_directory(arg)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(arg)) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& p : files) run_file(p), ++n;
    } else {
      run_file(arg), ++n;
    }
  }
  std::printf("%zu inputs run\n", n);
  return n > 0 ? 0 : 1;
}

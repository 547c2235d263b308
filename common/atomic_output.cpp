#include "common/atomic_output.h"

#include <random>

namespace tmdfe {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path dir) : dir_(std::move(dir)) {}

AtomicOutput::~AtomicOutput() {
  if (!staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path AtomicOutput::path(const std::string& name) {
  if (staging_.empty()) {
    // The staging folder sits beside the output folder, on the same filesystem, so that the
    // final rename is atomic per file.
    fs::path parent = fs::absolute(dir_).parent_path();
    fs::create_directories(parent);
    std::random_device rd;
    staging_ = parent / (".tmdfe-staging-" + std::to_string(rd()));
    fs::create_directories(staging_);
  }
  names_.push_back(name);
  return staging_ / name;
}

void AtomicOutput::commit() {
  fs::create_directories(dir_);
  for (const auto& n : names_) fs::rename(staging_ / n, dir_ / n);
  fs::remove_all(staging_);
  staging_.clear();
  committed_ = true;
}

}  // namespace tmdfe

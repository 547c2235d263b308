#include "dry_run.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace tmdfe::cli {

namespace {

const study::SizeEstimate* estimate_of(const std::vector<study::SizeEstimate>& estimates,
                                       const std::string& what) {
  for (const auto& e : estimates) {
    if (e.what == what) return &e;
  }
  return nullptr;
}

}  // namespace

void print_dry_run(const study::Case& c, const study::BuiltModel& m, const study::System& s,
                   const std::vector<study::SizeEstimate>& estimates,
                   const study::Limits& limits, const std::string& out_dir) {
  const fem::Model& model = m.model;
  std::printf("%s\n", c.title.empty() ? c.file.c_str() : c.title.c_str());
  std::printf(
      "  model: %d nodes, %zu elements (%zu beams, %zu shells, %zu springs, %zu masses, "
      "%zu rigid links)\n",
      model.mesh.n_nodes(),
      model.beams.size() + model.shells.size() + model.springs.size() + model.masses.size(),
      model.beams.size(), model.shells.size(), model.springs.size(), model.masses.size(),
      model.links.size());
  std::printf("  %d DOF, %d free DOF\n", s.constraints.n_full(), s.constraints.n_reduced());
  if (const auto* e = estimate_of(estimates, "the model")) {
    std::printf("  size estimate, the model: %s (%s)\n", study::format_bytes(e->bytes).c_str(),
                e->basis.c_str());
  }
  std::printf("  analyses that would run: %zu\n", c.analyses.size());
  for (std::size_t i = 0; i < c.analyses.size(); ++i) {
    const study::AnalysisDef& a = c.analyses[i];
    std::printf("    %zu. %s (%s)", i + 1, a.name.c_str(), study::analysis_type_name(a.type()));
    if (const auto* e = estimate_of(estimates, "analysis " + a.name)) {
      std::printf(": %s, estimated %s with the model", e->basis.c_str(),
                  study::format_bytes(e->bytes).c_str());
    }
    std::printf("\n");
  }
  std::printf("  memory limit: %s\n", limits.describe().c_str());
  std::printf("  dry run: nothing solved, nothing written (a run would write %s/)\n",
              out_dir.c_str());
}

void check_record_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  auto fail = [&](const std::string& why) {
    throw InputError("output folder " + dir + ": " + why);
  };
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (fs::exists(p, ec) && !fs::is_directory(p, ec)) fail("exists and is not a folder");
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  if (!fs::is_directory(p, ec)) {
    fail(p.string() + " is not a folder; expected a folder or a path that can be created");
  }
  if (::access(p.c_str(), W_OK | X_OK) != 0) {
    fail("cannot write in " + p.string() + " (" + std::strerror(errno) + ")");
  }
}

}  // namespace tmdfe::cli

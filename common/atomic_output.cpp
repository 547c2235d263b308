#include "common/atomic_output.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

#include "common/error.h"

namespace tmdfe {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStaging = ".tmdfe-staging-";
constexpr const char* kOld = ".tmdfe-old-";
constexpr const char* kProbe = ".tmdfe-probe-";

/// Absolute and without "." / ".." / a trailing '/'; an existing path with its symbolic links
/// resolved (a results folder given through a link is replaced where it really is).
fs::path normalised(const fs::path& p) {
  std::error_code ec;
  fs::path out = fs::absolute(p, ec).lexically_normal();
  if (out.filename().empty() && out.has_parent_path() && out != out.root_path()) {
    out = out.parent_path();
  }
  if (fs::exists(out, ec)) {
    const fs::path real = fs::canonical(out, ec);
    if (!ec) out = real;
  }
  return out;
}

[[noreturn]] void fail(const fs::path& dir, const std::string& what) {
  throw InputError("output folder " + dir.string() + ": " + what);
}

std::string errno_text(int e) { return std::strerror(e); }

/// A folder `prefix`<pid>-<tag>-XXXXXX in `parent` (mkdtemp); its path, or empty with errno.
fs::path make_unique_folder(const fs::path& parent, const char* prefix, const std::string& tag) {
  std::string templ =
      (parent / (std::string(prefix) + std::to_string(::getpid()) + "-" + tag + "-XXXXXX"))
          .string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) return {};
  return fs::path(buf.data());
}

/// Creates and removes a probe folder in `parent`: false (with errno) if it cannot.
bool can_create_in(const fs::path& parent) {
  const fs::path probe = make_unique_folder(parent, kProbe, "check");
  if (probe.empty()) return false;
  ::rmdir(probe.c_str());
  return true;
}

/// The process id in a name "<prefix><pid>-...", or -1.
long pid_of(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  std::size_t i = prefix.size();
  long pid = 0;
  std::size_t digits = 0;
  while (i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 10) {
    pid = pid * 10 + (name[i++] - '0');
    ++digits;
  }
  return digits > 0 && i < name.size() && name[i] == '-' ? pid : -1;
}

bool process_alive(long pid) {
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

/// The results folder name inside ".tmdfe-old-<pid>-<name>-XXXXXX".
std::string old_folder_target(const std::string& entry) {
  const std::size_t dash = entry.find('-', std::strlen(kOld));
  if (dash == std::string::npos || entry.size() < dash + 8) return {};
  return entry.substr(dash + 1, entry.size() - dash - 1 - 7);
}

/// fsync of a file or folder (best effort: a failure to open is ignored, a failed sync is not).
bool sync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_DIRECTORY : 0) | O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;
  ::close(fd);
  return ok;
}

/// Atomically exchanges two existing paths (Linux ≥ 3.15). False with errno when the file
/// system or kernel does not support it.
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  errno = EINVAL;
  return false;
#endif
}

}  // namespace

void check_output_folder(const fs::path& dir_in) {
  const fs::path dir = normalised(dir_in);
  if (dir == dir.root_path()) fail(dir_in, "is the root folder; expected a folder for the results");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  fs::path parent = dir.parent_path();
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) {
      fail(dir_in,
           "is a file, not a folder; expected a new folder or a results folder of "
           "tmdfe (remove the file or choose another output folder)");
    }
    if (!fs::is_empty(dir, ec) && !fs::exists(dir / "results.json", ec)) {
      fail(dir_in,
           "is a folder that holds files but no results.json; tmdfe replaces its "
           "results folder as a whole, so it writes only to a new or empty folder or to "
           "one of its own results folders (choose another output folder)");
    }
  } else {
    // The nearest existing ancestor must be a folder: every missing one is created in it.
    while (!fs::exists(parent, ec) && parent != parent.root_path()) parent = parent.parent_path();
    if (!fs::is_directory(parent, ec)) {
      fail(dir_in, parent.string() +
                       " is a file, not a folder; expected a path whose "
                       "existing part is a folder");
    }
  }
  if (!can_create_in(parent)) {
    const int e = errno;
    fail(dir_in, "cannot create a folder in " + parent.string() + " (" + errno_text(e) +
                     "); expected a writable location");
  }
}

void clean_stale_staging(const fs::path& parent) {
  DIR* d = ::opendir(parent.c_str());
  if (!d) return;
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d)) names.emplace_back(e->d_name);
  ::closedir(d);
  std::error_code ec;
  for (const std::string& name : names) {
    const bool old = name.rfind(kOld, 0) == 0;
    const long pid = old ? pid_of(name, kOld) : pid_of(name, kStaging);
    if (pid < 0) {
      if (pid_of(name, kProbe) >= 0 && !process_alive(pid_of(name, kProbe))) {
        fs::remove_all(parent / name, ec);
      }
      continue;
    }
    if (process_alive(pid)) continue;
    if (old) {
      // Killed between the two renames of the fallback commit: the previous results folder
      // is here and its own place is empty; put it back.
      const std::string target = old_folder_target(name);
      if (!target.empty() && !fs::exists(parent / target, ec)) {
        fs::rename(parent / name, parent / target, ec);
        if (!ec) continue;
      }
    }
    fs::remove_all(parent / name, ec);
  }
}

AtomicOutput::AtomicOutput(fs::path dir) : dir_(normalised(dir)) {
  check_output_folder(dir_);
  clean_stale_staging(dir_.parent_path());
}

AtomicOutput::~AtomicOutput() {
  if (!staging_.empty() && !committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path AtomicOutput::path(const std::string& name) {
  if (staging_.empty()) {
    // Beside the output folder, on the same file system, so that commit() is one rename.
    const fs::path parent = dir_.parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) {
      throw OutputError("output folder " + dir_.string() + ": cannot create " + parent.string() +
                        " (" + ec.message() + ")");
    }
    staging_ = make_unique_folder(parent, kStaging, dir_.filename().string());
    if (staging_.empty()) {
      const int e = errno;
      throw OutputError("output folder " + dir_.string() + ": cannot create a staging folder in " +
                        parent.string() + " (" + errno_text(e) + ")");
    }
    // mkdtemp makes it private (0700); the results folder gets the permissions of any new
    // folder (0777 less the umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(staging_.c_str(), 0777 & ~mask);
  }
  return staging_ / name;
}

void AtomicOutput::commit() {
  if (staging_.empty()) path("");  // nothing written: an empty results folder
  const auto failed = [&](const std::string& step, int e) {
    throw OutputError("output folder " + dir_.string() + ": " + step + " (" + errno_text(e) +
                      "); the previous results, if any, are unchanged");
  };
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) {
    if (!sync_path(entry.path(), false)) failed("cannot flush " + entry.path().string(), errno);
  }
  if (!sync_path(staging_, true)) failed("cannot flush " + staging_.string(), errno);
  const fs::path parent = dir_.parent_path();
  // A results folder already there (check_output_folder allowed it): swap the two in one
  // step, then remove the previous one, now at the staging path.
  if (fs::exists(dir_, ec)) {
    if (exchange(staging_, dir_)) {
      committed_ = true;
      sync_path(parent, true);
      fs::remove_all(staging_, ec);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS) failed("cannot replace the previous results", errno);
    // No RENAME_EXCHANGE here: move the previous folder aside first; clean_stale_staging
    // puts it back if the run dies before the second rename.
    const fs::path old = make_unique_folder(parent, kOld, dir_.filename().string());
    if (old.empty() || ::rename(dir_.c_str(), old.c_str()) != 0) {
      failed("cannot move the previous results aside", errno);
    }
    if (::rename(staging_.c_str(), dir_.c_str()) != 0) {
      const int e = errno;
      ::rename(old.c_str(), dir_.c_str());
      failed("cannot rename " + staging_.string(), e);
    }
    committed_ = true;
    sync_path(parent, true);
    fs::remove_all(old, ec);
    return;
  }
  if (::rename(staging_.c_str(), dir_.c_str()) != 0)
    failed("cannot rename " + staging_.string(), errno);
  committed_ = true;
  sync_path(parent, true);
}

}  // namespace tmdfe

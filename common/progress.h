#pragma once
/// \file Progress on stderr for steps longer than about a second: the one progress facility of
/// tmdfe. A step opens a progress::Task (RAII; tasks nest: an Ipopt run inside a design inside
/// an optimise analysis) and updates its state cheaply (step k of N, a detail such as
/// "iteration 35: objective 1.2e-4, infeasibility 3e-9"); a ticker thread prints the innermost
/// task's state, with the names of the tasks around it, once the task has run for
/// `delay_seconds`, then at most every `interval` (throttled). On a terminal the line is
/// rewritten in place ('\r', erase to end of line); otherwise (a file, a pipe, CI logs) each
/// update is a line of its own, less often. A shown step of the run (Timing::always) ends with
/// a "done" line giving its time; with verbose, so does every shown task, every
/// Timing::always task and every task of at least `verbose_min_seconds` (the per-step timings
/// of `tmdfe -v`).
///
/// Silent by default (level quiet) so that library users and tests see nothing; app/main.cpp
/// sets the level from -q / -v. One set of state for the process, thread-safe.
#include <cstdio>
#include <string>

#include "common/types.h"

namespace tmdfe::progress {

enum class Level {
  quiet,    ///< nothing (tmdfe -q; the default for library users)
  normal,   ///< progress of long steps and messages
  verbose,  ///< also detail lines and the time of every step
};

struct Settings {
  Level level = Level::quiet;
  std::FILE* stream = stderr;
  double delay_seconds = 1.0;     ///< a task is shown once it has run this long
  double tty_interval = 0.25;     ///< between updates on a terminal (s)
  double line_interval = 5.0;     ///< between update lines otherwise (s)
  double verbose_min_seconds = 0.5;  ///< shorter Timing::when_long tasks print no time
  /// Terminal or not; unset: isatty(stream) when configure() is called.
  int tty = -1;
};

/// Sets the level, stream and intervals (call before the work starts).
void configure(const Settings& settings);
Level level();
bool verbose();  ///< level() == verbose

/// A line "tmdfe: <text>" (normal and verbose): a log message of the run.
void message(const std::string& text);
/// A line "tmdfe: <text>" with verbose only (solver statistics and the like).
void detail(const std::string& text);

/// When a task's time is printed with verbose.
enum class Timing {
  when_long,  ///< if it took at least verbose_min_seconds (inner steps, e.g. factorisations)
  always,     ///< always (the steps of a run: reading, building, each analysis, writing)
};

/// A step that may take long. Construct, update, let it go out of scope.
class Task {
 public:
  /// \param name what is done, e.g. "frf: direct sweep, frequency" or "CHOLMOD LLT
  /// factorisation, 12040 DOF"
  /// \param total the number of steps when known (shown as "k of N"), 0 otherwise
  explicit Task(std::string name, Index total = 0, Timing timing = Timing::when_long);
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// Steps done so far (0..total) and an optional detail of the current state.
  void update(Index done, const std::string& detail = {});
  /// The detail only (the step count unchanged).
  void set_detail(const std::string& detail);

  struct State;  ///< progress.cpp's

 private:
  State* state_;  ///< registered with the progress state while the task lives
};

}  // namespace tmdfe::progress

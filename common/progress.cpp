#include "common/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>


namespace tmdfe::progress {

using Clock = std::chrono::steady_clock;

struct Task::State {
  std::string name;
  Index total = 0, done = 0;
  std::string detail;
  Clock::time_point start = Clock::now();
  bool shown = false;
  Timing timing = Timing::when_long;
};

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.0f s", s);
  return buf;
}

/// The process's progress state: the settings, the open tasks (outermost first) and the
/// ticker thread, started with the first task at a level other than quiet.
class Registry {
 public:
  ~Registry() {
    {
      std::lock_guard<std::mutex> lk(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    if (ticker_.joinable()) ticker_.join();
  }

  std::mutex mu_;
  Settings settings_;
  std::vector<Task::State*> tasks_;

  void configure(const Settings& s) {
    std::lock_guard<std::mutex> lk(mu_);
    settings_ = s;
    if (settings_.tty < 0) settings_.tty = ::isatty(::fileno(settings_.stream)) ? 1 : 0;
  }

  /// Starts the ticker if needed (mu_ held).
  void ensure_ticker() {
    if (!ticker_.joinable() && settings_.level != Level::quiet) {
      ticker_ = std::thread([this] { tick_loop(); });
    }
  }

  /// A permanent line (mu_ held): erases a status line in place first.
  void line(const std::string& text) {
    std::FILE* f = settings_.stream;
    if (transient_) std::fputs("\r\033[K", f);
    transient_ = false;
    std::fprintf(f, "tmdfe: %s\n", text.c_str());
    std::fflush(f);
  }

  /// "a / b 3 of 10 (12 s) / c: detail" for tasks [0, end), the time of task `timed` (none
  /// when timed >= end).
  std::string chain(std::size_t end, std::size_t timed = SIZE_MAX) const {
    std::string s;
    for (std::size_t i = 0; i < end; ++i) {
      const Task::State* t = tasks_[i];
      if (i) s += " / ";
      s += t->name;
      if (t->total > 0) {
        s += ' ';
        s += std::to_string(t->done);
        s += " of ";
        s += std::to_string(t->total);
      }
      if (i == timed) {
        s += " (";
        s += format_seconds(seconds_since(t->start));
        s += ')';
      }
    }
    if (end > 0 && !tasks_[end - 1]->detail.empty()) s += ": " + tasks_[end - 1]->detail;
    return s;
  }

  void ended(Task::State* t) {
    const auto it = std::find(tasks_.begin(), tasks_.end(), t);
    if (it == tasks_.end()) return;
    const double s = seconds_since(t->start);
    const bool timed = settings_.level == Level::verbose &&
                       (t->timing == Timing::always || s >= settings_.verbose_min_seconds);
    // normal: the end of a shown step of the run (inner steps end silently: the next line
    // shows what follows); verbose: also every shown or long inner step
    const bool shown_end =
        t->shown && (t->timing == Timing::always || settings_.level == Level::verbose);
    if (settings_.level != Level::quiet && (shown_end || timed)) {
      t->detail.clear();
      line(chain(static_cast<std::size_t>(it - tasks_.begin()) + 1) + ": done in " +
           format_seconds(s));
    }
    tasks_.erase(it);
    if (tasks_.empty() && transient_) {  // nothing runs: leave no status line behind
      std::fputs("\r\033[K", settings_.stream);
      std::fflush(settings_.stream);
      transient_ = false;
    }
  }

 private:
  std::thread ticker_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool transient_ = false;  ///< a status line without newline is on the terminal
  Clock::time_point last_status_{};  ///< when the last status line was printed

  int width() const {
    winsize w{};
    if (::ioctl(::fileno(settings_.stream), TIOCGWINSZ, &w) == 0 && w.ws_col > 20) {
      return w.ws_col;
    }
    return 80;
  }

  void tick_loop() {
    std::unique_lock<std::mutex> lk(mu_);
    while (!stop_) {
      cv_.wait_for(lk, std::chrono::milliseconds(100));
      if (!stop_ && settings_.level != Level::quiet) show_status();
    }
  }

  /// Prints the open tasks once the deepest one that has run delay_seconds is due (mu_ held).
  void show_status() {
    std::size_t deepest = tasks_.size();
    for (std::size_t i = tasks_.size(); i-- > 0;) {
      if (seconds_since(tasks_[i]->start) >= settings_.delay_seconds) {
        deepest = i;
        break;
      }
    }
    if (deepest == tasks_.size()) return;
    const double interval = settings_.tty ? settings_.tty_interval : settings_.line_interval;
    // one status line per interval, whichever task it shows (an inner task reaching the
    // delay just after its outer one was shown waits for the next)
    if (seconds_since(last_status_) < interval) return;
    for (std::size_t i = 0; i <= deepest; ++i) tasks_[i]->shown = true;
    last_status_ = Clock::now();
    std::string text = "tmdfe: " + chain(tasks_.size(), deepest);
    std::FILE* f = settings_.stream;
    if (settings_.tty) {
      const std::size_t w = static_cast<std::size_t>(width() - 1);
      if (text.size() > w) text = text.substr(0, w - 3) + "...";
      std::fprintf(f, "\r\033[K%s", text.c_str());
      transient_ = true;
    } else {
      std::fprintf(f, "%s\n", text.c_str());
    }
    std::fflush(f);
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void configure(const Settings& settings) { registry().configure(settings); }

Level level() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  return r.settings_.level;
}

bool verbose() { return level() == Level::verbose; }

void message(const std::string& text) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  if (r.settings_.level != Level::quiet) r.line(text);
}

void detail(const std::string& text) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  if (r.settings_.level == Level::verbose) r.line(text);
}

Task::Task(std::string name, Index total, Timing timing) : state_(new State) {
  state_->name = std::move(name);
  state_->total = total;
  state_->timing = timing;
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  r.tasks_.push_back(state_);
  r.ensure_ticker();
}

Task::~Task() {
  Registry& r = registry();
  {
    std::lock_guard<std::mutex> lk(r.mu_);
    r.ended(state_);
  }
  delete state_;
}

void Task::update(Index done, const std::string& detail) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  state_->done = done;
  if (!detail.empty()) state_->detail = detail;
}

void Task::set_detail(const std::string& detail) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lk(r.mu_);
  state_->detail = detail;
}

}  // namespace tmdfe::progress

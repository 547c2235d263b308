// progress::Task: shown only after the delay, throttled, on a terminal rewritten in place and
// otherwise one line per update, a "done" line for a shown task, nothing when quiet.
#include "common/progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace {

using namespace tmdfe;
using ::testing::HasSubstr;
using ::testing::Not;

/// Progress output into a temporary file for the test's life; text() reads it back.
class Capture {
 public:
  explicit Capture(progress::Settings s) : file_(std::tmpfile()) {
    s.stream = file_;
    progress::configure(s);
  }
  ~Capture() {
    progress::configure({});
    std::fclose(file_);
  }
  std::string text() {
    std::fflush(file_);
    std::rewind(file_);
    std::string out;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, file_)) > 0) out.append(buf, n);
    return out;
  }

 private:
  std::FILE* file_;
};

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

progress::Settings settings(progress::Level level, int tty) {
  progress::Settings s;
  s.level = level;
  s.tty = tty;
  s.delay_seconds = 0.2;
  s.tty_interval = 0.1;
  s.line_interval = 10;
  return s;
}

TEST(Progress, ShortTasksAreSilentLongOnesShowStateAndEnd) {
  Capture cap(settings(progress::Level::normal, 0));
  { progress::Task quick("quick step"); }
  {
    progress::Task outer("harmonic frf: frequency", 10, progress::Timing::always);
    outer.update(3, "47 Hz");
    progress::Task inner("UMFPACK LU factorisation, 120 DOF");
    sleep_ms(450);
  }
  const std::string t = cap.text();
  EXPECT_THAT(t, Not(HasSubstr("quick step")));
  EXPECT_THAT(t, HasSubstr("tmdfe: harmonic frf: frequency 3 of 10 / UMFPACK LU factorisation, "
                           "120 DOF ("));
  // no terminal: whole lines, no carriage return, one status line per line_interval
  EXPECT_EQ(t.find('\r'), std::string::npos);
  EXPECT_EQ(count(t, "120 DOF ("), 1u) << t;
  EXPECT_THAT(t, HasSubstr("tmdfe: harmonic frf: frequency 3 of 10: done in "));
  EXPECT_THAT(t, Not(HasSubstr("120 DOF: done")));  // an inner step ends silently
}

TEST(Progress, OnATerminalTheStatusLineIsRewrittenInPlace) {
  Capture cap(settings(progress::Level::normal, 1));
  {
    progress::Task t("ipopt", 0, progress::Timing::always);
    for (int i = 0; i < 6; ++i) {
      t.set_detail("iteration " + std::to_string(i));
      sleep_ms(100);
    }
    progress::message("a log line");
  }
  const std::string t = cap.text();
  EXPECT_GE(count(t, "\r\033[Ktmdfe: ipopt ("), 2u) << t;
  EXPECT_THAT(t, HasSubstr(" s): iteration "));
  // a message erases the status line first and ends with a newline
  EXPECT_THAT(t, HasSubstr("\r\033[Ktmdfe: a log line\n"));
  EXPECT_THAT(t, HasSubstr("tmdfe: ipopt: done in "));
}

TEST(Progress, QuietPrintsNothingVerboseTimesEveryStep) {
  {
    Capture cap(settings(progress::Level::quiet, 0));
    {
      progress::Task t("long");
      sleep_ms(300);
    }
    progress::message("hello");
    progress::detail("statistics");
    EXPECT_EQ(cap.text(), "");
  }
  {
    Capture cap(settings(progress::Level::verbose, 0));
    { progress::Task t("short step", 0, progress::Timing::always); }
    { progress::Task t("short inner step"); }
    progress::detail("statistics");
    const std::string t = cap.text();
    EXPECT_THAT(t, HasSubstr("tmdfe: short step: done in "));
    EXPECT_THAT(t, Not(HasSubstr("short inner step")));
    EXPECT_THAT(t, HasSubstr("tmdfe: statistics\n"));
  }
  {
    Capture cap(settings(progress::Level::normal, 0));
    progress::detail("statistics");
    progress::message("hello");
    EXPECT_EQ(cap.text(), "tmdfe: hello\n");
  }
}

}  // namespace

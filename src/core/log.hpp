#pragma once
// Log: one sink for run messages, written both to the terminal and to the run's log.txt, each
// line stamped with the wall-clock time since the start of the run.
#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>

namespace ibdem {

class Log {
 public:
  explicit Log(std::ostream& terminal = std::cout) : terminal_(&terminal) {}
  /// Open (append to) the log file; until then messages go to the terminal only.
  void open(const std::string& path);
  void info(const std::string& message);
  void warn(const std::string& message);
  /// A fatal error, to the log file only ("error: " prefix): the program's top level prints it
  /// on stderr, so that it is not shown twice.
  void error(const std::string& message);
  /// Terminal only (the progress line), no newline handling.
  std::ostream& terminal() { return *terminal_; }
  double elapsed_s() const;

 private:
  void line(const std::string& prefix, const std::string& message);
  std::ostream* terminal_;
  std::ofstream file_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Progress of a run: on a terminal one line rewritten in place (simulated time, percent,
/// steps per second, ETA); otherwise a plain log line every `interval_s` of wall time.
class Progress {
 public:
  Progress(Log& log, double t_start, double t_end, double interval_s, bool is_tty);
  void update(double t, long steps_done);
  void finish(double t, long steps_done);
  /// Human-readable duration: "1h02m", "3m07s", "12.3s".
  static std::string format_duration(double seconds);

 private:
  std::string text(double t, long steps_done, double wall) const;
  Log& log_;
  double t_start_, t_end_, interval_s_;
  bool tty_;
  double last_print_ = -1e300;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ibdem

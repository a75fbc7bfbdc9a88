#include "core/log.hpp"

#include <cmath>
#include <cstdio>

namespace ibdem {

void Log::open(const std::string& path) {
  std::lock_guard lock(mutex_);
  file_.open(path, std::ios::app);
}

double Log::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Log::line(const std::string& prefix, const std::string& message) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.1f s] ", elapsed_s());
  std::lock_guard lock(mutex_);
  *terminal_ << stamp << prefix << message << '\n' << std::flush;
  if (file_) file_ << stamp << prefix << message << '\n' << std::flush;
}

void Log::info(const std::string& message) { line("", message); }
void Log::warn(const std::string& message) { line("warning: ", message); }

void Log::error(const std::string& message) {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.1f s] ", elapsed_s());
  std::lock_guard lock(mutex_);
  if (file_) file_ << stamp << "error: " << message << '\n' << std::flush;
}

Progress::Progress(Log& log, double t_start, double t_end, double interval_s, bool is_tty)
    : log_(log), t_start_(t_start), t_end_(t_end), interval_s_(interval_s), tty_(is_tty) {}

std::string Progress::format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  }
  return buf;
}

std::string Progress::text(double t, long steps, double wall) const {
  const double span = t_end_ - t_start_;
  const double frac = span > 0 ? (t - t_start_) / span : 1.0;
  const double rate = wall > 0 ? steps / wall : 0.0;
  const double eta = frac > 0 ? wall * (1.0 - frac) / frac : -1.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.4f s / %.4f s (%5.1f%%)  %.1f steps/s  elapsed %s  ETA %s",
                t, t_end_, 100.0 * frac, rate, format_duration(wall).c_str(),
                format_duration(eta).c_str());
  return buf;
}

void Progress::update(double t, long steps) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    if (wall - last_print_ < 0.25) return;
    last_print_ = wall;
    log_.terminal() << '\r' << text(t, steps, wall) << "\033[K" << std::flush;
  } else {
    if (wall - last_print_ < interval_s_) return;
    last_print_ = wall;
    log_.info(text(t, steps, wall));
  }
}

void Progress::finish(double t, long steps) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) log_.terminal() << '\r' << "\033[K";
  log_.info("done: " + text(t, steps, wall));
}

}  // namespace ibdem

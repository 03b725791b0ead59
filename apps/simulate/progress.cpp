#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace wb::simulate {

namespace {

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool ci() {
  const char* v = std::getenv("CI");
  return v && (!std::strcmp(v, "1") || !std::strcmp(v, "true") || !std::strcmp(v, "yes"));
}

}  // namespace

Progress::Progress(std::string what, long total, int percent_step)
    : what_(std::move(what)), total_(std::max(1L, total)), percent_step_(percent_step),
      tty_(isatty(fileno(stderr)) && !ci()), start_(seconds()) {}

void Progress::update(long done) {
  const int percent = static_cast<int>(100 * std::min(done, total_) / total_);
  if (tty_) {
    if (percent == shown_) return;
    constexpr int width = 30;
    const int filled = width * percent / 100;
    std::fprintf(stderr, "\r  %s [%.*s%.*s] %3d%%  %.1f s ", what_.c_str(), filled,
                 "##############################", width - filled, "..............................",
                 percent, seconds() - start_);
    std::fflush(stderr);
  } else {
    if (percent / percent_step_ == shown_ / percent_step_ && shown_ >= 0) return;
    std::fprintf(stderr, "  %s: %d%% (%ld of %ld, %.1f s)\n", what_.c_str(), percent, done, total_,
                 seconds() - start_);
  }
  shown_ = percent;
}

void Progress::finish() {
  if (tty_ && shown_ >= 0) std::fputs("\n", stderr);
  shown_ = -1;
}

}  // namespace wb::simulate

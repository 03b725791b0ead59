// A progress bar on stderr: redrawn in place on a terminal, otherwise (a pipe, a CI log, or
// CI=true) one line every `percent_step` percent.
#pragma once

#include <string>

namespace wb::simulate {

class Progress {
 public:
  Progress(std::string what, long total, int percent_step = 10);
  /// `done` of `total` units are done.
  void update(long done);
  /// Ends the bar (a newline on a terminal).
  void finish();

 private:
  std::string what_;
  long total_;
  int percent_step_, shown_ = -1;
  bool tty_;
  double start_;
};

}  // namespace wb::simulate

#pragma once
// The wall time of each stage of one command, for `kinviz figure --stage-times` (which
// bench/figure-latency reads): each mark ends a stage that began at the mark before (the first
// at the timer's construction). Font loading happens on first use, inside whichever stage needs
// a face first; it is taken out of that stage and reported as its own stage, "fonts".

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace kinviz {

class StageTimes {
 public:
  /// Times nothing and prints nothing unless `on`.
  explicit StageTimes(bool on);
  /// Ends the current stage as `name`.
  void mark(const std::string& name);
  /// "kinviz: stages: scene 4.1 ms, motion 2.0 ms, ..., total 51.3 ms" on stderr, if on.
  void print() const;

 private:
  bool on_;
  std::chrono::steady_clock::time_point start_, last_;
  double fonts_at_last_ = 0.0;
  std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace kinviz

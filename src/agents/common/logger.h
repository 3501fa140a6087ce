// Training logs: monitor.csv (one row per finished episode, Stable-Baselines3
// Monitor's layout plus is_success), progress.csv (one row per update
// round, columns fixed by the first row), and the progress display (a bar
// on a TTY, plain lines otherwise). Rolling means over the last 100 episodes.
#pragma once

#include <cstdio>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "agents/common/train_env.h"

namespace brisa::agents {

using Stats = std::vector<std::pair<std::string, double>>;

class EpisodeWindow {
 public:
  void add(const EpisodeEnd& e);
  int episodes() const { return total_; }
  bool empty() const { return returns_.empty(); }
  double mean_return() const;
  double mean_length() const;
  double success_rate() const;

 private:
  std::deque<double> returns_, lengths_, successes_;
  int total_ = 0;
};

class TrainLogger {
 public:
  /// Opens (append = resume) DIR/monitor.csv and DIR/progress.csv.
  TrainLogger(const std::string& dir, const std::string& env_id, bool append, bool quiet);
  ~TrainLogger();
  TrainLogger(const TrainLogger&) = delete;
  TrainLogger& operator=(const TrainLogger&) = delete;

  /// wall_s = seconds since the run (or the resumed run) started.
  void episode(const EpisodeEnd& e, double wall_s);
  /// One progress.csv row: timesteps, time, fps, rolling episode stats, then `stats`.
  void progress(long timesteps, long total, double wall_s, double fps, const Stats& stats);
  /// Ends the progress bar line.
  void finish();
  const EpisodeWindow& window() const { return window_; }

 private:
  std::FILE* monitor_ = nullptr;
  std::FILE* progress_ = nullptr;
  std::vector<std::string> columns_;
  EpisodeWindow window_;
  bool tty_ = false, quiet_ = false;
  double last_line_s_ = -1e9;
};

}  // namespace brisa::agents

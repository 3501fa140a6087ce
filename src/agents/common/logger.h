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
  /// The window as text (a checkpoint's log state), and back; read() returns
  /// false on a malformed text.
  std::string text() const;
  bool read(const std::string& text);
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
  /// Opens (append = resume) DIR/monitor.csv and DIR/progress.csv. Resuming
  /// with DIR/checkpoint.log of the checkpoint's step (checkpoint_timesteps),
  /// it cuts both files back to the checkpoint (the rows after it are
  /// written again, the same) and restores the window; a log of another
  /// step (the run stopped between the two writes) is warned about and the
  /// files are appended to as they are.
  TrainLogger(const std::string& dir, const std::string& env_id, bool append, bool quiet,
              long checkpoint_timesteps = 0);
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

  /// Writes what a checkpoint needs to resume the logs exactly (the episode
  /// window, the run's wall time, the lengths of both CSVs) to `path`
  /// (DIR/checkpoint.log, next to checkpoint.pt).
  void save_state(const std::string& path, long timesteps, double wall_s);
  /// Wall time of the run before this invocation (a resumed run's
  /// checkpoint.log; 0 otherwise): monitor.csv's t and progress.csv's time_s go on from it.
  double wall_offset_s() const { return wall_offset_s_; }

 private:
  void restore(const std::string& dir, long checkpoint_timesteps);

  std::FILE* monitor_ = nullptr;
  std::FILE* progress_ = nullptr;
  std::string monitor_path_, progress_path_;
  std::vector<std::string> columns_;
  EpisodeWindow window_;
  double wall_offset_s_ = 0.0;
  bool tty_ = false, quiet_ = false;
  double last_line_s_ = -1e9;
};

}  // namespace brisa::agents

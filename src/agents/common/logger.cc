#include "agents/common/logger.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace brisa::agents {

namespace {

constexpr std::size_t kWindow = 100;

double mean(const std::deque<double>& v) {
  return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::FILE* open_csv(const std::string& path, bool append) {
  std::FILE* f = std::fopen(path.c_str(), append ? "a" : "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

}  // namespace

void EpisodeWindow::add(const EpisodeEnd& e) {
  returns_.push_back(e.episode_return);
  lengths_.push_back(e.length);
  successes_.push_back(e.success ? 1.0 : 0.0);
  if (returns_.size() > kWindow) returns_.pop_front(), lengths_.pop_front(), successes_.pop_front();
  ++total_;
}
std::string EpisodeWindow::text() const {
  std::string t = "episodes " + std::to_string(total_) + " " + std::to_string(returns_.size()) + "\n";
  char buf[96];
  for (std::size_t i = 0; i < returns_.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", returns_[i], lengths_[i], successes_[i]);
    t += buf;
  }
  return t;
}

bool EpisodeWindow::read(const std::string& text) {
  std::istringstream in(text);
  std::string word;
  std::size_t n = 0;
  int total = 0;
  if (!(in >> word >> total >> n) || word != "episodes" || total < 0 || n > kWindow ||
      n > static_cast<std::size_t>(total))
    return false;
  EpisodeWindow w;
  w.total_ = total;
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0, l = 0, s = 0;
    if (!(in >> r >> l >> s)) return false;
    w.returns_.push_back(r), w.lengths_.push_back(l), w.successes_.push_back(s);
  }
  *this = w;
  return true;
}

double EpisodeWindow::mean_return() const { return mean(returns_); }
double EpisodeWindow::mean_length() const { return mean(lengths_); }
double EpisodeWindow::success_rate() const { return mean(successes_); }

namespace {

// DIR/checkpoint.log: "timesteps T", "wall_s W", "monitor_bytes M",
// "progress_bytes P", then the window (a log written before the step was
// recorded starts at "wall_s": its step is taken as the checkpoint's).
struct LogState {
  long timesteps = -1;  ///< -1: not recorded
  double wall_s = 0.0;
  std::uintmax_t monitor_bytes = 0, progress_bytes = 0;
  EpisodeWindow window;
};

bool read_state(const std::string& path, LogState& st) {
  std::ifstream in(path);
  std::string t, a, b, c;
  if (!(in >> t)) return false;
  if (t == "timesteps") {
    if (!(in >> st.timesteps >> a)) return false;
  } else {
    a = t;
  }
  if (!(in >> st.wall_s >> b >> st.monitor_bytes >> c >> st.progress_bytes) || a != "wall_s" ||
      b != "monitor_bytes" || c != "progress_bytes")
    return false;
  return st.window.read(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

}  // namespace

TrainLogger::TrainLogger(const std::string& dir, const std::string& env_id, bool append, bool quiet,
                         long checkpoint_timesteps)
    : tty_(isatty(fileno(stderr)) != 0), quiet_(quiet) {
  const std::string monitor = dir + "/monitor.csv", progress = dir + "/progress.csv";
  monitor_path_ = monitor, progress_path_ = progress;
  if (append) restore(dir, checkpoint_timesteps);
  const bool had_monitor = append && std::filesystem::exists(monitor);
  monitor_ = open_csv(monitor, append);
  if (!had_monitor) {
    const auto t0 = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    std::fprintf(monitor_, "#{\"t_start\": %.3f, \"env_id\": \"%s\"}\nr,l,t,is_success\n", t0, env_id.c_str());
  }
  const bool had_progress = append && std::filesystem::exists(progress);
  progress_ = open_csv(progress, had_progress);
  if (had_progress) columns_ = {"resumed"};  // keep the existing header (a new file gets one)
}

// Cuts the CSVs back to the checkpoint and restores the window and the
// clock from DIR/checkpoint.log; says so when it cannot.
void TrainLogger::restore(const std::string& dir, long checkpoint_timesteps) {
  const std::string log_path = dir + "/checkpoint.log";
  const auto warn = [&](const std::string& why, const char* restarts) {
    std::fprintf(stderr, "brisa: warning: %s: the logs are appended to as they are (rows written after the "
                 "checkpoint may repeat; %s)\n", why.c_str(), restarts);
  };
  constexpr const char* kBoth = "the last-100 window and the clock restart";
  LogState st;
  if (!std::filesystem::exists(log_path)) return warn("no " + log_path, kBoth);
  if (!read_state(log_path, st)) return warn(log_path + " cannot be read", kBoth);
  if (st.timesteps >= 0 && st.timesteps != checkpoint_timesteps) {  // stopped between the two writes
    wall_offset_s_ = st.wall_s;  // the clock goes on from the older checkpoint
    return warn(log_path + " is of step " + std::to_string(st.timesteps) + ", checkpoint.pt of step " +
                    std::to_string(checkpoint_timesteps),
                "the last-100 window restarts");
  }
  std::error_code ec;
  const auto size = [&](const std::string& f) { return std::filesystem::file_size(f, ec); };
  if (size(monitor_path_) < st.monitor_bytes || ec || size(progress_path_) < st.progress_bytes || ec)
    return warn("monitor.csv or progress.csv is missing or shorter than " + log_path + " says", kBoth);
  std::filesystem::resize_file(monitor_path_, st.monitor_bytes);  // rows after the checkpoint come again
  std::filesystem::resize_file(progress_path_, st.progress_bytes);
  window_ = st.window;
  wall_offset_s_ = st.wall_s;
}

TrainLogger::~TrainLogger() {
  if (monitor_) std::fclose(monitor_);
  if (progress_) std::fclose(progress_);
}

void TrainLogger::episode(const EpisodeEnd& e, double wall_s) {
  window_.add(e);
  std::fprintf(monitor_, "%.6g,%d,%.3f,%d\n", e.episode_return, e.length, wall_s, e.success ? 1 : 0);
}

void TrainLogger::progress(long timesteps, long total, double wall_s, double fps, const Stats& stats) {
  Stats row = {{"timesteps", static_cast<double>(timesteps)},
               {"time_s", wall_s},
               {"fps", fps},
               {"episodes", static_cast<double>(window_.episodes())},
               {"ep_rew_mean", window_.mean_return()},
               {"ep_len_mean", window_.mean_length()},
               {"success_rate", window_.success_rate()}};
  row.insert(row.end(), stats.begin(), stats.end());
  if (columns_.empty()) {
    for (std::size_t i = 0; i < row.size(); ++i) std::fprintf(progress_, "%s%s", i ? "," : "", row[i].first.c_str());
    std::fprintf(progress_, "\n");
    for (const auto& [k, v] : row) columns_.push_back(k);
  }
  for (std::size_t i = 0; i < row.size(); ++i) std::fprintf(progress_, "%s%.6g", i ? "," : "", row[i].second);
  std::fprintf(progress_, "\n");
  std::fflush(progress_);
  std::fflush(monitor_);
  if (quiet_) return;
  const double pct = 100.0 * static_cast<double>(timesteps) / static_cast<double>(std::max(1L, total));
  if (tty_) {
    const int width = 30, filled = static_cast<int>(pct / 100.0 * width);
    std::fprintf(stderr, "\r[%-*s] %5.1f%% %ld/%ld steps  %.0f steps/s  return %.3f  success %.0f%%   ", width,
                 std::string(static_cast<std::size_t>(std::clamp(filled, 0, width)), '#').c_str(), pct, timesteps,
                 total, fps, window_.mean_return(), 100.0 * window_.success_rate());
  } else if (wall_s - last_line_s_ >= 10.0 || timesteps >= total) {
    std::fprintf(stderr, "train: %ld/%ld steps (%.1f%%)  %.0f steps/s  return %.3f  success %.0f%%  (%.0f s)\n",
                 timesteps, total, pct, fps, window_.mean_return(), 100.0 * window_.success_rate(), wall_s);
    last_line_s_ = wall_s;
  }
}

void TrainLogger::save_state(const std::string& path, long timesteps, double wall_s) {
  std::fflush(monitor_);
  std::fflush(progress_);
  const auto m = std::filesystem::file_size(monitor_path_), p = std::filesystem::file_size(progress_path_);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "timesteps " << timesteps << "\nwall_s " << std::setprecision(17) << wall_s << "\nmonitor_bytes " << m
      << "\nprogress_bytes " << p << "\n"
      << window_.text();
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

void TrainLogger::finish() {
  if (tty_ && !quiet_) std::fprintf(stderr, "\n");
}

}  // namespace brisa::agents

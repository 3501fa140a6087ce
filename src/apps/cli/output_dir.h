// The --out directory of `brisa sim`: outputs go to a temporary directory
// next to DIR (same file system) and replace DIR only when the run has
// finished, so a failed run never leaves partial output (docs/cli.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace brisa::cli {

/// The files `brisa sim` writes; an existing DIR holding only these (or
/// nothing) may be replaced, anything else there makes `sim` refuse.
inline const std::vector<std::string> kSimOutputFiles = {"trajectory.csv", "summary.json",
                                                         "scenario.resolved.yaml", "scan.csv"};

/// The --out argument without trailing slashes ("out/demo/" -> "out/demo").
std::filesystem::path output_dir_path(const std::string& arg);

/// "--out DIR exists and is not a directory" when it is a file (or another
/// non-directory), else "": the usage error of every command's --out.
std::string not_a_directory_problem(const std::filesystem::path& dir);

/// The files `brisa train` writes (with the temporaries of its atomic writes).
inline const std::vector<std::string> kTrainOutputFiles = {
    "monitor.csv", "progress.csv", "checkpoint.pt", "checkpoint.pt.tmp", "checkpoint.log", "checkpoint.log.tmp",
    "policy.pt",   "policy.pt.tmp", "run.json",     "train.json",        "learning_curve.png"};

/// Why DIR cannot be `command`'s output directory ("" when it can): DIR
/// names ".", ".." or "/", is not a directory, or holds a file that is not
/// one of `outputs` (the files `command` writes).
std::string output_dir_problem(const std::filesystem::path& dir, const std::vector<std::string>& outputs,
                               const std::string& command);
/// The same for `brisa sim` (kSimOutputFiles).
inline std::string output_dir_problem(const std::filesystem::path& dir) {
  return output_dir_problem(dir, kSimOutputFiles, "brisa sim");
}

class StagedOutputDir {
 public:
  /// Creates missing parents of target and a fresh temporary directory next
  /// to it. Throws std::runtime_error on a file-system error.
  explicit StagedOutputDir(const std::filesystem::path& target);
  /// Removes the temporary directory (and the parents it created) unless committed.
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Where to write the outputs until commit().
  const std::filesystem::path& path() const { return temp_; }
  /// Moves the outputs to the target: an atomic exchange when it exists
  /// (the old contents are then deleted), a rename otherwise.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  std::vector<std::filesystem::path> created_parents_;  // deepest first
  bool committed_ = false;
};

/// Removes DIR/name for each of `names` that exists (DIR itself stays).
void remove_files(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// Writes a whole file; throws std::runtime_error on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace brisa::cli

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

/// Why DIR cannot be used as `brisa sim`'s output directory ("" when it can).
std::string output_dir_problem(const std::filesystem::path& dir);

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

/// Writes a whole file; throws std::runtime_error on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace brisa::cli

#include "apps/cli/output_dir.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace brisa::cli {

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& p, int err) {
  throw std::runtime_error(what + " " + p.string() + ": " + std::strerror(err));
}

fs::path parent_of(const fs::path& target) {
  const fs::path parent = target.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

fs::path output_dir_path(const std::string& arg) {
  std::string s = arg;
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

std::string not_a_directory_problem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  return fs::exists(st) && !fs::is_directory(st) ? "--out " + dir.string() + " exists and is not a directory" : "";
}

std::string output_dir_problem(const fs::path& dir, const std::vector<std::string>& outputs,
                               const std::string& command) {
  const std::string name = dir.filename().string();
  if (name.empty() || name == "." || name == ".." || dir == "/")
    return "--out '" + dir.string() + "' must name a directory to create or replace";
  if (std::string p = not_a_directory_problem(dir); !p.empty()) return p;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return "";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = std::find(outputs.begin(), outputs.end(), name) != outputs.end();
    std::error_code type_ec;
    const bool file = fs::is_regular_file(entry.symlink_status(type_ec));  // a directory or link of that name is not ours
    if (!ours || !file)
      return "refusing to replace --out " + dir.string() + ": it holds '" + name + "', " +
             (ours ? (fs::is_directory(entry.symlink_status(type_ec)) ? "a directory, " : "not a plain file, ")
                   : "") +
             "which " + command + " did not write (choose another directory or empty it)";
  }
  if (ec) return "cannot read --out " + dir.string() + ": " + ec.message();
  return "";
}

void remove_files(const fs::path& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) fs::remove(dir / name);  // throws on a file-system error
}

StagedOutputDir::StagedOutputDir(const fs::path& target) : target_(target) {
  for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(p); p = p.parent_path())
    created_parents_.push_back(p);
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it)
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) fail("cannot create", *it, errno);
  const std::string name = target.filename().string();
  std::string tmpl = (parent_of(target) / ("." + name + ".brisa-tmp-XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) fail("cannot create a directory next to", target, errno);
  temp_ = tmpl;
}

StagedOutputDir::~StagedOutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
  for (const auto& p : created_parents_) ::rmdir(p.c_str());  // only if still empty
}

void StagedOutputDir::commit() {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    // Atomic swap (Linux >= 3.15); the old contents end up in temp_.
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS) fail("cannot replace", target_, errno);
      // File systems without RENAME_EXCHANGE: move the old one aside first.
      fs::path old = temp_;
      old += ".old";
      if (std::rename(target_.c_str(), old.c_str()) != 0) fail("cannot replace", target_, errno);
      if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        std::rename(old.c_str(), target_.c_str());
        fail("cannot replace", target_, err);
      }
      temp_ = old;
    }
    committed_ = true;
    fs::remove_all(temp_, ec);
    return;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot create", target_, errno);
  committed_ = true;
}

void write_text_file(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fail("cannot write", path, errno);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) fail("cannot write", path, ok ? errno : err);
}

}  // namespace brisa::cli

#include "sim/io/scan_csv.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "sim/io/trajectory_csv.h"

namespace brisa {

namespace {
constexpr std::size_t kFlushBytes = 1 << 16;
}  // namespace

std::string scan_csv_header(int rays) {
  std::string h = "t_s";
  for (int i = 0; i < rays; ++i) h += ",ray" + std::to_string(i) + "_m";
  return h + '\n';
}

void append_scan_row(const RayScanReading& r, std::string& out) {
  append_number(out, r.t_s);
  for (const double x : r.ranges_m) {
    out += ',';
    append_number(out, x);
  }
  out += '\n';
}

ScanCsvFile::ScanCsvFile(const std::string& path, int rays) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  buffer_.reserve(kFlushBytes + 32 * static_cast<std::size_t>(rays + 1));
  buffer_.append(scan_csv_header(rays));
}

ScanCsvFile::~ScanCsvFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void ScanCsvFile::write(const RayScanReading& r) {
  append_scan_row(r, buffer_);
  if (buffer_.size() >= kFlushBytes) flush();
}

void ScanCsvFile::flush() {
  if (file_ == nullptr) throw std::runtime_error("write to closed file " + path_);
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  buffer_.clear();  // keeps the capacity
}

void ScanCsvFile::close() {
  if (file_ == nullptr) return;
  flush();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

}  // namespace brisa

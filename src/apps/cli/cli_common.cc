#include "apps/cli/cli_common.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "sim/io/number_text.h"

namespace brisa::cli {

namespace {
void print_prefixed(const char* prefix, const std::string& message) {
  std::istringstream lines(message);
  std::string line;
  while (std::getline(lines, line)) std::fprintf(stderr, "brisa: %s: %s\n", prefix, line.c_str());
}
}  // namespace

void print_error(const std::string& message) { print_prefixed("error", message); }
void print_warning(const std::string& message) { print_prefixed("warning", message); }

int report_input_error(const InputError& e) {
  for (const Diagnostic& d : e.diagnostics()) print_error(d.to_string());
  if (e.diagnostics().empty()) print_error(e.what());
  return kBadInput;
}

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  const std::string rule = "must be a number in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " +
                           format_number(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) {
        double x = 0.0;
        const bool ok = parse_double(text, x) == NumberText::ok && (lo_open ? x > lo : x >= lo) && x <= hi;
        return ok ? std::string() : rule;
      },
      "");
}

CLI::Validator seed_in_range() {
  return CLI::Validator(
      [](std::string& text) {
        std::uint64_t x = 0;
        return parse_uint64(text, x) == NumberText::ok ? std::string()
                                                       : std::string("must be an integer in 0 .. 18446744073709551615");
      },
      "");
}

std::string record_path(const std::string& file) {
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::weakly_canonical(file, ec);
  if (ec) return file;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  if (ec) return file;
  const std::filesystem::path rel = path.lexically_relative(cwd);
  if (rel.empty() || *rel.begin() == "..") return file;
  return rel.generic_string();
}

std::string python_module_command(const std::string& module_args) {
#if defined(BRISA_PYTHON_EXE) && defined(BRISA_PYTHON_DIR)
  return std::string("PYTHONPATH='") + BRISA_PYTHON_DIR + "' '" + BRISA_PYTHON_EXE + "' -m " + module_args;
#else
  (void)module_args;
  return "";
#endif
}

namespace {
std::string g_command_line;
}

void set_command_line(int argc, char** argv) {
  g_command_line = "brisa";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = a.find_first_of(" \t'\"$\\") == std::string::npos && !a.empty();
    g_command_line += " " + (plain ? a : "'" + a + "'");
  }
}

const std::string& command_line() { return g_command_line; }

}  // namespace brisa::cli

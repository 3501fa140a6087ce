#include "apps/cli/cli_common.h"

#include <cstdio>
#include <sstream>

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

std::string python_module_command(const std::string& module_args) {
#if defined(BRISA_PYTHON_EXE) && defined(BRISA_PYTHON_DIR)
  return std::string("PYTHONPATH='") + BRISA_PYTHON_DIR + "' '" + BRISA_PYTHON_EXE + "' -m " + module_args;
#else
  (void)module_args;
  return "";
#endif
}

}  // namespace brisa::cli

// Shared pieces of the `brisa` subcommands: exit codes and error output
// (ARCHITECTURE.md §10: `brisa: error: ...`; 0 ok, 1 runtime, 2 usage, 3 input,
// 4 a validation check failed).
#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace CLI {
class App;
class Validator;
}

namespace brisa::cli {

enum ExitCode : int { kOk = 0, kRuntimeFailure = 1, kUsage = 2, kBadInput = 3, kChecksFailed = 4 };

/// Prints "brisa: error: <message>" to stderr (one prefix per line).
void print_error(const std::string& message);
void print_warning(const std::string& message);

/// Prints every diagnostic of an input error, one a line; returns kBadInput.
int report_input_error(const InputError& e);

/// Shell command running `python3 -m <module_args>` on the built package
/// (build/python, /usr/bin/python3); "" when the Python module was not built.
std::string python_module_command(const std::string& module_args);

/// `file` as a run record names it: relative to the working directory when
/// it lies under it ("data/scenarios/x.yaml"), else as given.
std::string record_path(const std::string& file);

/// A numeric option's check: a number in [lo, hi] ((lo, hi] when lo_open);
/// NaN fails (CLI::Range lets it through).
CLI::Validator number_in(double lo, double hi, bool lo_open = false);

/// A seed option's check: an integer in 0 .. 2^64 - 1, parsed by the file
/// layer's rule (parse_uint64; CLI11 would wrap "-1" around).
CLI::Validator seed_in_range();

/// A subcommand's action, run after a successful parse; returns the exit code.
using Action = std::function<int()>;

Action add_sim_command(CLI::App& app);
Action add_check_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_validate_command(CLI::App& app);
Action add_eval_command(CLI::App& app);
Action add_train_command(CLI::App& app);
Action add_mission_command(CLI::App& app);
Action add_weather_command(CLI::App& app);

/// The command line as typed ("brisa train --env ..."), for run records.
void set_command_line(int argc, char** argv);
const std::string& command_line();

}  // namespace brisa::cli

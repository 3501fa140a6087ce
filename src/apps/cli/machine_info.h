// The machine a benchmark ran on: CPU model (/proc/cpuinfo) and core count.
#pragma once

#include <string>

namespace brisa::cli {

struct MachineInfo {
  std::string cpu;  ///< "model name" of the first CPU, "unknown" if absent
  unsigned cores = 0;  ///< hardware threads the process may use
};

MachineInfo machine_info();

}  // namespace brisa::cli

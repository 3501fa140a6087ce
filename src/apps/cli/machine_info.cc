#include "apps/cli/machine_info.h"

#include <fstream>
#include <thread>

namespace brisa::cli {

MachineInfo machine_info() {
  MachineInfo m;
  m.cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto begin = line.find_first_not_of(" \t", colon + 1);
    if (begin != std::string::npos) m.cpu = line.substr(begin);
    break;
  }
  m.cores = std::thread::hardware_concurrency();
  return m;
}

}  // namespace brisa::cli

#pragma once
// The machine a program runs on, for the records of runs and benches (timings
// only mean something with the machine they ran on).

#include <string>

namespace oto::apps {

struct MachineInfo {
  std::string host, cpu, os, kernel, compiler;
  unsigned cores = 0;
  double memory_gib = 0.0;
};

MachineInfo this_machine();

}  // namespace oto::apps

#pragma once
// What a plant's dashboards expect of every process they scrape, under the names Prometheus's
// own client libraries use, so the stock panels work unchanged.
#include "api/metrics.hpp"

namespace armd::api {

// process_cpu_seconds_total, process_resident_memory_bytes, process_virtual_memory_bytes,
// process_open_fds and process_start_time_seconds, read from /proc/self at each exposition.
void add_process_metrics(Metrics& metrics);

// armd_build_info{version,compiler} 1: the version is the project's CMake version and, where the
// checkout had git, `git describe` as of the last configure.
void add_build_info(Metrics& metrics);

}  // namespace armd::api

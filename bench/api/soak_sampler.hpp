#pragma once
// armd's resident memory and CPU share, sampled on a thread of its own every period until
// stop(): VmRSS from /proc/<pid>/status, utime+stime of all threads from /proc/<pid>/stat.
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace bench {

struct Sample {
    double t_s = 0;        // since start()
    long rss_kb = 0;
    double cpu_pct = 0;    // of one core, over the period before the sample (0 for the first)
};

class Sampler {
public:
    Sampler(pid_t pid, std::chrono::seconds period);
    ~Sampler();
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;

    // Takes a last sample and returns them all; only the first call has samples.
    std::vector<Sample> stop();

private:
    void loop();
    void take();

    pid_t pid_;
    std::chrono::seconds period_;
    std::chrono::steady_clock::time_point start_;
    double last_cpu_s_ = 0;
    double last_t_s_ = 0;
    std::vector<Sample> samples_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stopping_ = false;
    std::thread thread_;
};

}  // namespace bench

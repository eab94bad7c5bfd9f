#include "soak_sampler.hpp"

#include "armd_process.hpp"

namespace bench {

Sampler::Sampler(pid_t pid, std::chrono::seconds period)
    : pid_(pid), period_(period), start_(std::chrono::steady_clock::now()) {
    last_cpu_s_ = cpu_seconds(pid_).value_or(0);
    take();
    thread_ = std::thread([this] { loop(); });
}

Sampler::~Sampler() { stop(); }

void Sampler::take() {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double cpu = cpu_seconds(pid_).value_or(last_cpu_s_);
    const double share = t > last_t_s_ ? 100 * (cpu - last_cpu_s_) / (t - last_t_s_) : 0;
    samples_.push_back({t, vm_kb(pid_, "VmRSS"), share});
    last_cpu_s_ = cpu;
    last_t_s_ = t;
}

void Sampler::loop() {
    std::unique_lock lock(mutex_);
    auto next = std::chrono::steady_clock::now() + period_;
    while (!wake_.wait_until(lock, next, [this] { return stopping_; })) {
        take();
        next += period_;
    }
}

std::vector<Sample> Sampler::stop() {
    if (!thread_.joinable()) return {};
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
    take();
    return std::move(samples_);
}

}  // namespace bench

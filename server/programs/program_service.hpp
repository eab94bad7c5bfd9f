#pragma once
// What the server calls for programs: saving and reading their versions, checking one against the
// arm as it stands, and one run at a time under the arm's claim (a sort job and a program run
// exclude each other there), its controls and its events. On the io_context thread, like the
// sorting service it runs beside.
#include <boost/asio/any_io_executor.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "common/result.hpp"
#include "device/observers.hpp"
#include "programs/program.hpp"
#include "programs/program_check.hpp"
#include "programs/program_run.hpp"
#include "sorting/sorting_service.hpp"
#include "store/programs.hpp"

namespace armd::programs {

class ProgramService {
public:
    ProgramService(boost::asio::any_io_executor executor, sorting::SortingService& sorting);
    ~ProgramService();
    ProgramService(const ProgramService&) = delete;
    ProgramService& operator=(const ProgramService&) = delete;

    // A new version from the document (parse_program's errors; the store's).
    Result<store::ProgramVersion> save(std::string_view name, const nlohmann::json& document);
    store::Store& store() { return sorting_.store(); }

    // From where the arm is now (a limp servo's joint from the start pose).
    ProgramCheck check(const Program& program) const;

    // Checks the version and starts it. Error codes: "unknown_program", the failing check's code
    // with `step` in its context, "job_running", "motion_running" (409), "link_down", "stopped".
    Result<RunSnapshot> start(std::string_view name, std::optional<std::int64_t> version, bool step_mode);
    // Error codes: "no_run" (none runs: 409), "invalid_transition" (409).
    Result<RunSnapshot> pause();
    Result<RunSnapshot> resume();
    Result<RunSnapshot> stop();
    // Holds the arm now and ends the run as aborted.
    boost::asio::awaitable<Result<RunSnapshot>> abort();
    // The running run, else the last one to end in this process.
    std::optional<RunSnapshot> current() const;

    device::Subscription subscribe_runs(std::function<void(const RunSnapshot&)> observer);
    device::Subscription subscribe_steps(std::function<void(const StepEvent&)> observer);

private:
    void on_transition(const RunSnapshot& snapshot);

    boost::asio::any_io_executor executor_;
    sorting::SortingService& sorting_;
    std::shared_ptr<ProgramRun> run_;
    std::optional<RunSnapshot> last_;
    device::Observers<RunSnapshot> run_observers_;
    device::Observers<StepEvent> step_observers_;
    device::Observers<RunSnapshot> idle_observers_;
};

}  // namespace armd::programs

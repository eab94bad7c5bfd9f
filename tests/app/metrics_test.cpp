// /metrics of a running appliance: every labelled series there from zero, the process and build
// figures, and the whole exposition as promtool lints it.
#include <chrono>
#include <fstream>
#include <regex>

#include "command_output.hpp"
#include "fixture.hpp"
#include "metrics_text.hpp"

namespace armd::app::test {
namespace {

class Metrics : public ServeSuite {
protected:
    std::string exposition() {
        const auto reply = server().get("/metrics");
        EXPECT_EQ(reply.status, 200);
        return reply.body;
    }
};

Output promtool_check(const std::filesystem::path& file) {
    return run_command(std::string(ARMD_PROMTOOL) + " check metrics < " + file.string());
}

TEST_F(Metrics, EveryLabelledSeriesIsThereFromZero) {
    const auto text = exposition();
    for (const std::string height_class : {"short", "tall", "unknown"}) {
        for (const std::string outcome : {"placed", "dropped", "flagged"}) {
            const auto series = "armd_objects_sorted_total{class=\"" + height_class + "\",outcome=\"" + outcome + "\"}";
            EXPECT_EQ(metric_sample(text, series), 0.0) << series;
        }
    }
    for (const std::string status : {"completed", "stopped", "aborted", "error", "interrupted"})
        EXPECT_EQ(metric_sample(text, "armd_jobs_total{status=\"" + status + "\"}"), 0.0) << status;
    // A sound link has none, but a slow machine may see a timeout: there, whatever the count.
    for (const std::string kind : {"bad_crc", "timeout", "firmware_error", "resend", "disconnect"})
        EXPECT_TRUE(metric_sample(text, "armd_serial_errors_total{kind=\"" + kind + "\"}")) << kind;
    EXPECT_EQ(metric_sample(text, "armd_sort_cycle_seconds_bucket{le=\"+Inf\"}"), 0.0) << text;
    EXPECT_EQ(metric_sample(text, "armd_sort_cycle_seconds_count"), 0.0);
    EXPECT_EQ(metric_sample(text, "armd_job_running"), 0.0);
    EXPECT_EQ(metric_sample(text, "armd_link_up"), 1.0);
}

TEST_F(Metrics, IrSamplesAreCountedAsTheyArrive) {
    const auto before = metric_sample(exposition(), "armd_ir_samples_total");
    ASSERT_TRUE(before);
    EXPECT_TRUE(eventually([&] { return metric_sample(exposition(), "armd_ir_samples_total") > before; }));
}

TEST_F(Metrics, ProcessAndBuildFigures) {
    const auto text = exposition();
    const auto resident = metric_sample(text, "process_resident_memory_bytes");
    ASSERT_TRUE(resident);
    EXPECT_GT(*resident, 1e6);
    EXPECT_GT(metric_sample(text, "process_virtual_memory_bytes"), resident);
    EXPECT_GE(metric_sample(text, "process_open_fds"), 3.0);  // stdio at least
    EXPECT_GE(metric_sample(text, "process_cpu_seconds_total"), 0.0);
    const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const auto started = metric_sample(text, "process_start_time_seconds");
    ASSERT_TRUE(started);
    EXPECT_GT(*started, now - 3600);
    EXPECT_LE(*started, now + 1);
    const std::regex build(R"((^|\n)armd_build_info\{version="\d+\.\d+\.\d+[^"]*",compiler="[^"]+"\} 1\n)");
    EXPECT_TRUE(std::regex_search(text, build)) << text;
}

TEST_F(Metrics, PromtoolFindsNothingToSay) {
    ASSERT_TRUE(std::filesystem::exists(ARMD_PROMTOOL)) << ARMD_PROMTOOL << ": scripts/deps installs it";
    exposition();  // so that the request histogram has a series to lint
    const auto text = exposition();
    ASSERT_NE(text.find("armd_http_request_duration_seconds_count{method=\"GET\",route=\"/metrics\"}"),
              std::string::npos);
    const auto file = server().dir() / "metrics.prom";
    std::ofstream(file) << text;
    const Output lint = promtool_check(file);
    EXPECT_EQ(lint.status, 0) << lint.text;
    EXPECT_EQ(lint.text, "");
}

}  // namespace
}  // namespace armd::app::test

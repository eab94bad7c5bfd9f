// From an open port to a configured board: the banner (sent at boot when the open reset the
// board, asked for when it did not), the protocol check, then the settings, resent whole on
// every connection because after a reset the unsaved ones ($K, $R, $P) are gone and the saved
// ones may have been changed by someone else.
#include <map>

#include "device/firmware_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

namespace {

constexpr int supported_protocol = 1;

// `$L0=500,2500` -> {"$L0", "500,2500"}.
std::map<std::string, std::string> parse_settings(const std::vector<std::string>& lines) {
    std::map<std::string, std::string> settings;
    for (const auto& line : lines) {
        const auto eq = line.find('=');
        if (line.starts_with("$") && eq != std::string::npos) settings[line.substr(0, eq)] = line.substr(eq + 1);
    }
    return settings;
}

}  // namespace

asio::awaitable<Result<BannerLine>> FirmwareCore::await_banner() {
    const auto session = session_;
    if (!session || !session->banner) co_return make_error(errors::link_down, "no session");
    const auto waiter = session->banner;
    auto banner = co_await waiter->wait(Clock::now() + options_.banner_ask_after);
    if (!banner && session_ == session) banner = co_await ask_banner(session, waiter);
    if (session_ == session) session->banner.reset();
    if (!banner) {
        const auto waited_ms = std::to_string((options_.banner_ask_after + options_.banner_timeout).count());
        co_return make_error("no_banner", "no ARMFW banner from " + session->stream->name() + " within " +
                                              waited_ms + " ms: is an armd board at 115200 baud on this port?");
    }
    co_return std::move(*banner);
}

// No banner yet: either the board did not reset on open (DTR stayed up since the last close, a
// bridge without DTR) or it is still in its bootloader, which drops every byte it gets. A line
// sent now would be lost and time out, so first `?`, a real-time byte with nothing to wait for:
// a running board answers with a status line, and is asked for its banner with `$I`; a board in
// its bootloader sends its own banner when it starts.
asio::awaitable<std::optional<Result<BannerLine>>> FirmwareCore::ask_banner(
    std::shared_ptr<Session> session, std::shared_ptr<Pending<Result<BannerLine>>> waiter) {
    const auto reports = state_.counters.status_reports;
    write("\x18?", true);
    (void)co_await wait_for(
        [reports](const DeviceState& s) -> std::optional<Status> {
            if (s.link != LinkState::connecting || s.counters.status_reports > reports || s.banner) return Status(Ok{});
            return std::nullopt;
        },
        options_.banner_timeout);
    const auto running = session_ == session && !state_.banner && state_.counters.status_reports > reports;
    if (running) {
        session->banner_asked = true;
        (void)co_await line("$I", true);
        session->banner_asked = false;
    }
    auto banner = co_await waiter->wait(Clock::now() + (running ? options_.banner_timeout : std::chrono::milliseconds::zero()));
    co_return banner;
}

asio::awaitable<Status> FirmwareCore::handshake(bool expect_banner) {
    if (expect_banner) {
        auto banner = co_await await_banner();
        if (!banner) co_return banner.error();
    }
    const auto& banner = state_.banner;
    if (!banner) co_return make_error(errors::link_down, "no banner");
    if (banner->protocol != supported_protocol || banner->channels != channel_count) {
        co_return make_error("protocol_mismatch",
                             "board speaks protocol " + std::to_string(banner->protocol) + " with " +
                                 std::to_string(banner->channels) + " channels; armd needs protocol " +
                                 std::to_string(supported_protocol) + " with 6");
    }
    // A reset during configuration loses what was already sent: start over, a few times.
    Status configured = make_error(errors::board_reset, "board kept resetting during the handshake");
    for (int attempt = 0; attempt < 3; ++attempt) {
        configured = co_await configure();
        if (configured.ok() || configured.error().code != errors::board_reset) break;
    }
    co_return configured;
}

// Saved settings live in EEPROM: write only what differs, to spare its write cycles.
asio::awaitable<Status> FirmwareCore::write_saved_settings(bool during_handshake) {
    auto current = co_await line("$$", during_handshake);
    if (!current) co_return current.error();
    const auto board = parse_settings(current->output);
    for (const auto& line : options_.settings.saved_lines()) {
        const auto eq = line.find('=');
        const auto it = board.find(line.substr(0, eq));
        if (it != board.end() && it->second == line.substr(eq + 1)) continue;
        if (auto r = co_await this->line(line, during_handshake); !r) co_return r.error();
    }
    co_return Ok{};
}

asio::awaitable<Status> FirmwareCore::save_settings() { co_return co_await write_saved_settings(false); }

asio::awaitable<Status> FirmwareCore::configure() {
    const auto session = session_;
    if (!session) co_return make_error(errors::link_down, "no session");
    const auto banners = session->banners;
    if (auto r = co_await line("$K=1", true); !r) co_return r.error();
    if (auto saved = co_await write_saved_settings(true); !saved) co_return saved;
    for (const auto& line : {"$R=" + std::to_string(options_.settings.report_ms), std::string("$P=1")}) {
        if (auto r = co_await this->line(line, true); !r) co_return r.error();
    }
    if (auto status = co_await query_status(); !status) co_return status.error();
    if (session_ != session) co_return make_error(errors::link_down, "link lost during the handshake");
    if (session->banners != banners) co_return make_error(errors::board_reset, "board reset during the handshake");
    co_return Ok{};
}

}  // namespace armd::device

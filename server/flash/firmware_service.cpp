#include "flash/firmware_service.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>

#include "flash/board_check.hpp"

namespace armd::flash {

namespace asio = boost::asio;
using namespace std::chrono_literals;

namespace {

// The bootloader waits about a second for avrdude before it starts the program, and the link's
// handshake follows.
constexpr auto kBannerWait = 10s;

Result<FirmwareImage> load_shipped(const std::filesystem::path& hex) {
    if (hex.empty()) return make_error("no_image", "this armd was built without its firmware image");
    return read_firmware_image(hex);
}

}  // namespace

const char* to_string(FlashState state) {
    switch (state) {
    case FlashState::idle: return "idle";
    case FlashState::flashing: return "flashing";
    case FlashState::succeeded: return "succeeded";
    case FlashState::failed: return "failed";
    }
    return "idle";
}

FirmwareService::FirmwareService(asio::any_io_executor executor, device::Device& device, std::filesystem::path shipped_hex,
                                 LinkHooks hooks)
    : executor_(std::move(executor)),
      device_(device),
      shipped_hex_(std::move(shipped_hex)),
      shipped_(load_shipped(shipped_hex_)),
      hooks_(std::move(hooks)) {}

Status FirmwareService::start(std::string port, std::optional<std::uint32_t> baud) {
    if (busy()) return make_error("flash_running", "a flash is already running on " + status_.port);
    FlashRequest request{.port = std::move(port), .hex = shipped_hex_, .baud = baud};
    if (!shipped_) return shipped_.error();
    // The port check sees armd's own link as this process's: it passes, and is released next.
    if (auto checked = check_flash_request(request); !checked) return checked.error();
    if (auto released = hooks_.release_link(); !released) return released.error();
    status_ = FlashStatus{.state = FlashState::flashing,
                          .port = request.port,
                          .image_version = shipped_->version,
                          .started_at = std::chrono::system_clock::now()};
    observers_.publish(status_);
    asio::co_spawn(executor_, run(std::move(request)), asio::detached);
    return Ok{};
}

asio::awaitable<void> FirmwareService::run(FlashRequest request) {
    std::function<void(const FlashProgress&)> progress = [this](const FlashProgress& p) {
        status_.progress = p;
        observers_.publish(status_);
    };
    auto report = co_await flash_firmware(request, std::move(progress));
    // Whatever happened, the link goes back to the port: a board whose flash failed still has
    // its bootloader, and one that was not flashed at all still has its old program.
    hooks_.restore_link(request.port);
    if (!report) {
        finish(report.error());
        co_return;
    }
    status_.avrdude_duration = report->duration;
    if (!report->version) {
        finish(std::string());
        co_return;
    }
    finish(co_await check_flashed_board(device_, report->version, kBannerWait));
}

void FirmwareService::finish(Result<std::string> outcome) {
    status_.finished_at = std::chrono::system_clock::now();
    if (outcome) {
        status_.state = FlashState::succeeded;
        if (!outcome->empty()) status_.board_version = *outcome;
    } else {
        status_.state = FlashState::failed;
        status_.error = outcome.error();
    }
    observers_.publish(status_);
}

}  // namespace armd::flash

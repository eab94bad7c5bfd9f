#pragma once
// Flashing from a running armd (the page, the API): one flash at a time, the appliance's own
// link released first and restored afterwards, progress published as it comes, the outcome kept
// until the next flash. The image is the one this armd ships: what the page offers, and the
// only one a remote client can name.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>

#include "device/device.hpp"
#include "device/observers.hpp"
#include "flash/firmware_flash.hpp"

namespace armd::flash {

enum class FlashState { idle, flashing, succeeded, failed };
const char* to_string(FlashState state);

struct FlashStatus {
    FlashState state = FlashState::idle;
    std::string port = {};
    FlashProgress progress = {};
    std::optional<std::string> image_version = {};
    std::optional<std::string> board_version = {};  // what the board reported after the flash
    std::optional<Error> error = {};
    std::optional<std::chrono::system_clock::time_point> started_at = {};
    std::optional<std::chrono::system_clock::time_point> finished_at = {};
    std::optional<std::chrono::milliseconds> avrdude_duration = {};
};

// What the appliance does around a flash: release_link refuses while a job runs ("job_running")
// and stops the device's link; restore_link points the device at the port again.
struct LinkHooks {
    std::function<Status()> release_link;
    std::function<void(const std::string& port)> restore_link;
};

class FirmwareService {
public:
    FirmwareService(boost::asio::any_io_executor executor, device::Device& device, std::filesystem::path shipped_hex,
                    LinkHooks hooks);

    // Checks what can be checked at once (the image, the port, release_link), then flashes in the
    // background. Error codes: "flash_running", "no_image", firmware_image.hpp's,
    // serial_port_access.hpp's, release_link's.
    Status start(std::string port, std::optional<std::uint32_t> baud);
    bool busy() const { return status_.state == FlashState::flashing; }
    const FlashStatus& status() const { return status_; }
    // The image this armd ships: its version and size, or the reason there is none.
    const Result<FirmwareImage>& shipped() const { return shipped_; }
    device::Subscription subscribe(std::function<void(const FlashStatus&)> observer) {
        return observers_.subscribe(std::move(observer));
    }

private:
    boost::asio::awaitable<void> run(FlashRequest request);
    void finish(Result<std::string> outcome);

    boost::asio::any_io_executor executor_;
    device::Device& device_;
    std::filesystem::path shipped_hex_;
    Result<FirmwareImage> shipped_;
    LinkHooks hooks_;
    FlashStatus status_;
    device::Observers<FlashStatus> observers_;
};

}  // namespace armd::flash

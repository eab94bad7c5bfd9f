#include "flash/firmware_flash.hpp"

#include <unistd.h>

#include "flash/serial_port_access.hpp"

namespace armd::flash {

namespace {

std::string speeds_text(const std::vector<std::uint32_t>& bauds) {
    std::string text;
    for (std::size_t i = 0; i < bauds.size(); ++i) {
        if (i) text += i + 1 == bauds.size() ? " and " : ", ";
        text += std::to_string(bauds[i]);
    }
    return text + " baud";
}

}  // namespace

Result<FirmwareImage> check_flash_request(const FlashRequest& request) {
    auto image = read_firmware_image(request.hex);
    if (!image) return image.error();
    if (auto access = check_port_access(request.port, ::getpid()); !access) return access.error();
    return image;
}

boost::asio::awaitable<Result<FlashReport>> flash_firmware(FlashRequest request,
                                                           std::function<void(const FlashProgress&)> progress) {
    auto image = check_flash_request(request);
    if (!image) co_return image.error();
    std::vector<std::uint32_t> bauds;
    if (request.baud) bauds.push_back(*request.baud);
    else bauds.assign(kBootloaderBauds.begin(), kBootloaderBauds.end());
    for (const std::uint32_t baud : bauds) {
        if (progress) progress({FlashPhase::connecting, 0, baud});
        if (auto low = co_await drop_dtr(request.port); !low) co_return low.error();
        const auto started = std::chrono::steady_clock::now();
        // Named, not temporaries in the co_await: GCC 12 mishandles those across a suspension.
        AvrdudeRequest run{.port = request.port, .baud = baud, .hex = request.hex};
        ProgressFn forward = [&progress, baud](const AvrdudeProgress& p) {
            if (progress) progress({p.phase, p.percent, baud});
        };
        const auto done = co_await run_avrdude(std::move(run), std::move(forward));
        if (done) {
            co_return FlashReport{
                .baud = baud,
                .duration = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started),
                .bytes = image->bytes.size(),
                .version = image->version};
        }
        if (done.error().code != "not_in_sync") co_return done.error();
    }
    co_return make_error("not_in_sync", "no bootloader answered on " + request.port + " at " + speeds_text(bauds) +
                                            ": is it the board's port, an ATmega328P Arduino (BotBoarduino), with "
                                            "its bootloader at another speed (--baud)?");
}

}  // namespace armd::flash

#pragma once
// The serial ports the host can see, for the page's connection panel.
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace armd::device {

struct SerialPortInfo {
    std::string path;
    std::string description;
    bool usb = false;
    std::optional<int> usb_vendor_id;
    std::optional<int> usb_product_id;
    std::string manufacturer;
    std::string product;
    std::string serial_number;
};

std::vector<SerialPortInfo> list_ports();

// The board's port when the command line names none: the one USB serial port there is. Error
// codes: "no_such_port" (none), "usage" (several, listed).
Result<std::string> only_usb_port();

}  // namespace armd::device

#pragma once
// The serial ports the host can see, for the page's connection panel.
#include <optional>
#include <string>
#include <vector>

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

}  // namespace armd::device

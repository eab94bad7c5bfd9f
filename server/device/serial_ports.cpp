#include "device/serial_ports.hpp"

#include <libserialport.h>

namespace armd::device {
namespace {

std::string text(const char* value) { return value ? value : ""; }

SerialPortInfo describe(sp_port* port) {
    SerialPortInfo info;
    info.path = text(sp_get_port_name(port));
    info.description = text(sp_get_port_description(port));
    info.usb = sp_get_port_transport(port) == SP_TRANSPORT_USB;
    if (!info.usb) return info;
    int vendor = 0;
    int product = 0;
    if (sp_get_port_usb_vid_pid(port, &vendor, &product) == SP_OK) {
        info.usb_vendor_id = vendor;
        info.usb_product_id = product;
    }
    info.manufacturer = text(sp_get_port_usb_manufacturer(port));
    info.product = text(sp_get_port_usb_product(port));
    info.serial_number = text(sp_get_port_usb_serial(port));
    return info;
}

}  // namespace

std::vector<SerialPortInfo> list_ports() {
    sp_port** ports = nullptr;
    std::vector<SerialPortInfo> result;
    if (sp_list_ports(&ports) != SP_OK) return result;
    for (sp_port** port = ports; *port != nullptr; ++port) result.push_back(describe(*port));
    sp_free_port_list(ports);
    return result;
}

Result<std::string> only_usb_port() {
    std::vector<std::string> usb;
    for (const auto& port : list_ports()) {
        if (port.usb) usb.push_back(port.path);
    }
    if (usb.size() == 1) return usb.front();
    if (usb.empty()) return make_error("no_such_port", "no USB serial port found: plug the board in, or give --device");
    std::string list;
    for (const auto& path : usb) list += " " + path;
    return make_error("usage", "several USB serial ports (" + list.substr(1) + "): give --device");
}

}  // namespace armd::device

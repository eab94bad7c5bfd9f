#pragma once
// The simulated arm: a board (the firmware core, the real .elf in simavr, or an SSC-32U servo
// controller) driving the world model, reachable through a pty and/or TCP, with faults that can
// be switched on while it runs.
// Runs on one io_context thread; simulated time advances at time_factor times wall time, and the
// board and the world are stepped in small slices of it, so a fast run is the same run.
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "sim/board.hpp"
#include "sim/line_faults.hpp"
#include "sim/line_speed.hpp"
#include "sim/port.hpp"
#include "sim/ssc32u_board.hpp"
#include "sim/unit.hpp"
#include "sim/world.hpp"

namespace armd::sim {

// Which board drives the servos: the BotBoarduino running armd's firmware (its core, or the
// .elf in simavr), or a Lynxmotion SSC-32U with its own command set (sim/ssc32u_board.hpp).
enum class BoardKind { botboarduino, ssc32u };

struct SimOptions {
    double time_factor = 1.0;  // simulated seconds per wall second
    bool pty = true;
    std::optional<std::filesystem::path> pty_link;  // a symlink to the pty's slave
    std::optional<std::uint16_t> tcp_port;          // 0 = any free port
    std::optional<std::filesystem::path> firmware_elf;  // run this in simavr instead of the core
    // Run this bootloader (Intel HEX) in simavr from every reset, as on the real board; then the
    // ELF, if any, is only what the flash holds at power-on.
    std::optional<std::filesystem::path> bootloader_hex;
    std::uint32_t boot_delay_ms = 500;  // without a bootloader image: its modelled wait after a reset
    BoardKind board = BoardKind::botboarduino;
    Ssc32uSettings ssc32u;  // with board == ssc32u, which has no firmware image or bootloader
    unsigned seed = 1;
    std::optional<Unit> unit;  // the arm as built differs from the config so: sim/unit.hpp
};

// Bytes on the line since start, for the bench's share of the 115,200-baud line.
struct LineCounters {
    std::uint64_t to_host = 0;
    std::uint64_t from_host = 0;
};

class Simulator {
public:
    // Throws std::runtime_error when the firmware cannot be loaded, an SSC-32U is given a firmware
    // image or bootloader, or no pty can be made; std::invalid_argument for SSC-32U settings the
    // board does not have.
    Simulator(boost::asio::io_context& io, arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario,
              SimOptions options);
    ~Simulator();

    void start();
    void stop();

    std::string pty_path() const;
    std::optional<std::uint16_t> tcp_port() const;
    double time_factor() const { return time_factor_; }
    std::uint32_t now_ms() const { return static_cast<std::uint32_t>(sim_us_ / 1000); }

    // Faults, any time.
    void unplug_for(std::chrono::milliseconds sim_duration);
    void set_unplugged(bool unplugged);
    void set_line_faults(double garbage_rate, double drop_rate) { faults_.set(garbage_rate, drop_rate); }
    void reset_board();
    // Bytes another program writes to the board's line (a terminal left open on the port, a
    // second armd), after whatever armd has on the wire.
    void inject(std::string_view bytes);
    void set_sensor_fault(SensorFault fault) { world_.set_sensor_fault(fault); }

    const World& world() const { return world_; }
    const LineCounters& line_counters() const { return line_; }
    nlohmann::json truth() const;

private:
    void tick();
    void advance(std::uint64_t target_us);
    void to_host(std::string_view bytes);
    void from_host(const Port& from, std::string_view bytes);
    void onto_board_line(std::string_view bytes);
    void send_to_ports(std::string_view bytes);
    void deliver();
    void reset_pulsed();

    boost::asio::io_context& io_;
    SimOptions options_;
    double time_factor_;
    World world_;
    std::unique_ptr<Board> board_;
    std::vector<std::unique_ptr<Port>> ports_;
    LineFaults faults_;
    LineCounters line_;
    PacedLine to_board_;  // bytes on the wire, for a board that does not time its own UART
    PacedLine to_ports_;
    boost::asio::steady_timer tick_timer_;
    boost::asio::steady_timer unplug_timer_;
    std::chrono::steady_clock::time_point wall_start_;
    std::int64_t sim_start_us_ = 0;  // simulated time at wall_start_, moved back by slips
    std::uint64_t sim_us_ = 0;
    std::uint64_t next_ir_us_ = 0;
    bool running_ = false;
};

}  // namespace armd::sim

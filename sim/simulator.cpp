#include "sim/simulator.hpp"

#include "sim/avr_board.hpp"
#include "sim/core_board.hpp"
#include "sim/line_speed.hpp"
#include "sim/pty_port.hpp"
#include "sim/tcp_port.hpp"

namespace armd::sim {
namespace {

constexpr auto kTick = std::chrono::milliseconds(1);
constexpr std::uint64_t kSliceUs = 2000;  // world and board step together at this grain
// At most this much simulated time per tick: a host too slow for the time factor (or simavr
// slower than the real chip) makes simulated time slip rather than starve the event loop.
constexpr std::uint64_t kMaxTickUs = 50'000;

// The world is built to the unit, not to the config armd reads: the config stays what armd
// believes, the unit is what the arm really is.
World make_world(arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario, const SimOptions& options) {
    if (!options.unit) return World(std::move(arm), std::move(sensor), std::move(scenario), options.seed);
    auto real_sensor = true_sensor(std::move(sensor), *options.unit);
    if (!real_sensor) throw std::runtime_error(real_sensor.error().message);
    World world(true_arm(std::move(arm), *options.unit), std::move(real_sensor).value(), std::move(scenario),
                options.seed);
    for (std::size_t i = 0; i < options.unit->joints.size(); ++i) {
        if (const auto& stops = options.unit->joints[i].stops_rad)
            world.set_end_stops(static_cast<int>(i), (*stops)[0], (*stops)[1]);
    }
    return world;
}

std::unique_ptr<Board> make_board(const SimOptions& options) {
    if (options.board == BoardKind::ssc32u) {
        // The SSC-32U runs Lynxmotion's firmware, not armd's: there is no image to load.
        if (options.firmware_elf || options.bootloader_hex) {
            throw std::runtime_error("an SSC-32U takes no firmware image or bootloader (those are the BotBoarduino's)");
        }
        return std::make_unique<Ssc32uBoard>(options.ssc32u);
    }
    if (options.firmware_elf || options.bootloader_hex) {
        return std::make_unique<AvrBoard>(AvrImage{options.firmware_elf, options.bootloader_hex}, options.boot_delay_ms);
    }
    return std::make_unique<CoreBoard>(options.boot_delay_ms);
}

}  // namespace

Simulator::Simulator(boost::asio::io_context& io, arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario,
                     SimOptions options)
    : io_(io),
      options_(std::move(options)),
      world_(make_world(std::move(arm), std::move(sensor), std::move(scenario), options_)),
      board_(make_board(options_)),
      faults_(options_.seed + 1),
      tick_timer_(io),
      unplug_timer_(io) {
    // simavr runs the AVR at its own 16 MHz pace: only real time keeps the two clocks one.
    time_factor_ = board_->real_time_only() ? 1.0 : options_.time_factor;
    board_->set_output([this](std::string_view bytes) { to_host(bytes); });
    if (options_.pty) ports_.push_back(std::make_unique<PtyPort>(io_, options_.pty_link));
    if (options_.tcp_port) ports_.push_back(std::make_unique<TcpPort>(io_, *options_.tcp_port));
    for (auto& port : ports_) {
        port->set_handlers({[this] { reset_pulsed(); },
                            [this, from = port.get()](std::string_view bytes) { from_host(*from, bytes); }, {}});
    }
}

Simulator::~Simulator() { stop(); }

void Simulator::start() {
    if (running_) return;
    running_ = true;
    wall_start_ = std::chrono::steady_clock::now();
    sim_start_us_ = static_cast<std::int64_t>(sim_us_);
    tick();
}

void Simulator::stop() {
    running_ = false;
    tick_timer_.cancel();
    unplug_timer_.cancel();
}

std::string Simulator::pty_path() const {
    for (const auto& port : ports_) {
        if (const auto* pty = dynamic_cast<const PtyPort*>(port.get())) return pty->slave_path();
    }
    return {};
}

std::optional<std::uint16_t> Simulator::tcp_port() const {
    for (const auto& port : ports_) {
        if (const auto* tcp = dynamic_cast<const TcpPort*>(port.get())) return tcp->port();
    }
    return std::nullopt;
}

void Simulator::tick() {
    const auto wall_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                                               wall_start_).count();
    const auto target = sim_start_us_ + static_cast<std::int64_t>(static_cast<double>(wall_us) * time_factor_);
    const auto limit = static_cast<std::int64_t>(sim_us_ + kMaxTickUs);
    if (target > limit) sim_start_us_ -= target - limit;
    advance(static_cast<std::uint64_t>(std::min(target, limit)));
    tick_timer_.expires_after(kTick);
    tick_timer_.async_wait([this](boost::system::error_code ec) {
        if (!ec && running_) tick();
    });
}

void Simulator::advance(std::uint64_t target_us) {
    const auto ir_period_us = static_cast<std::uint64_t>(world_.sensor_period_s() * 1e6);
    while (sim_us_ < target_us) {
        const std::uint64_t slice = std::min(kSliceUs, target_us - sim_us_);
        sim_us_ += slice;
        deliver();
        board_->advance_to(now_ms());
        const auto pulses = board_->pulses_us();
        for (int ch = 0; ch < kServoCount; ++ch) world_.command_pulse(ch, pulses[static_cast<std::size_t>(ch)]);
        world_.step(static_cast<double>(slice) / 1e6);
        if (sim_us_ >= next_ir_us_) {
            const auto ir = world_.sample_ir();
            board_->ir_sample(ir.volts, ir.raw, now_ms());
            next_ir_us_ = sim_us_ + ir_period_us;
        }
    }
}

void Simulator::to_host(std::string_view bytes) {
    line_.to_host += bytes.size();
    const std::string sent = faults_.apply(bytes);
    if (board_->times_its_uart()) {
        send_to_ports(sent);
        return;
    }
    to_ports_.set_baud(board_->uart_baud());
    to_ports_.push(sent, sim_us_);
}

void Simulator::from_host(const Port& from, std::string_view bytes) {
    line_.from_host += bytes.size();
    const auto client = from.client_baud();
    onto_board_line(faults_.apply(client ? across_line(bytes, *client, board_->uart_baud()) : std::string(bytes)));
}

void Simulator::inject(std::string_view bytes) { onto_board_line(bytes); }

// Bytes on their way to the board: at once to one that times its own UART, else at the baud.
void Simulator::onto_board_line(std::string_view bytes) {
    if (board_->times_its_uart()) {
        board_->receive(bytes, now_ms());
        return;
    }
    to_board_.set_baud(board_->uart_baud());
    to_board_.push(bytes, sim_us_);
}

void Simulator::send_to_ports(std::string_view bytes) {
    for (auto& port : ports_) port->send(across_line(bytes, board_->uart_baud(), port->client_baud()));
}

// What has crossed the line by now, each way.
void Simulator::deliver() {
    if (const auto in = to_board_.arrived(sim_us_); !in.empty()) board_->receive(in, now_ms());
    if (const auto out = to_ports_.arrived(sim_us_); !out.empty()) send_to_ports(out);
}

void Simulator::reset_pulsed() { board_->reset(FW_RESET_EXTERNAL, now_ms()); }

void Simulator::reset_board() { board_->reset(FW_RESET_EXTERNAL, now_ms()); }

void Simulator::set_unplugged(bool unplugged) {
    for (auto& port : ports_) port->set_unplugged(unplugged);
}

void Simulator::unplug_for(std::chrono::milliseconds sim_duration) {
    set_unplugged(true);
    const auto wall = std::chrono::duration_cast<std::chrono::microseconds>(sim_duration / time_factor_);
    unplug_timer_.expires_after(wall);
    unplug_timer_.async_wait([this](boost::system::error_code ec) {
        if (!ec) set_unplugged(false);
    });
}

nlohmann::json Simulator::truth() const {
    auto truth = world_.truth();
    truth["board_time_ms"] = now_ms();
    truth["time_factor"] = time_factor_;
    truth["line"] = {{"bytes_to_host", line_.to_host}, {"bytes_from_host", line_.from_host},
                     {"garbage_rate", faults_.garbage_rate()}, {"drop_rate", faults_.drop_rate()}};
    nlohmann::json ports = nlohmann::json::array();
    for (const auto& port : ports_) ports.push_back({{"address", port->address()}, {"open", port->is_open()}});
    truth["ports"] = ports;
    truth["unit"] = options_.unit ? unit_json(*options_.unit) : nlohmann::json(nullptr);
    return truth;
}

}  // namespace armd::sim

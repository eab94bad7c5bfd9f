#pragma once
// The operator of the servos' guided calibration, as a test drives it: jogs through the API until
// the simulated arm matches each reference pose, reading the simulator's true angles as the
// operator's eye (a protractor on the real arm), then records and saves.
#include <optional>
#include <string>
#include <vector>

#include "fixture.hpp"

namespace armd::app::test {

inline constexpr const char* kJoints[] = {"base", "shoulder", "elbow", "wrist", "wrist_rotate"};

class Operator {
public:
    Operator(ServeProcess& server, std::string lease) : server_(server), lease_(std::move(lease)) {}

    Reply post(const std::string& target, const nlohmann::json& body = nullptr) { return server_.post(target, body, lease_); }
    double true_deg(int joint);
    void move_to(const std::vector<double>& angles_deg);
    // The eye reads the arm once it has stopped.
    void settle();
    // The largest difference between where a joint was sent and where it went, over its checks.
    double worst_error_deg(int joint);
    // To the drawn pose, then jogged by what the eye sees until the arm matches it to the
    // servo's resolution (1 µs, about 0.1°). Each jog's effect tells how far the next must go,
    // and which way: a reversed servo turns the other way than the config says.
    void match_reference(int joint, const nlohmann::json& reference);
    // Both references of the joint matched and recorded, then the fit saved.
    void calibrate(int joint);
    // From `pose`, jogged towards the joint's `direction` end until the eye sees it stop
    // following: 5° jogs, then, once one falls short, back clear and 1° nudges onto the stop.
    // Returns the true angle it stopped at; nullopt if armd's limit came first.
    std::optional<double> jog_onto_end(int joint, int direction, const std::vector<double>& pose);
    // The servo is still: its shaft no longer turns and it holds armd's pulse, on a stop or not.
    void wait_still(int joint);

private:
    ServeProcess& server_;
    std::string lease_;
};

}  // namespace armd::app::test

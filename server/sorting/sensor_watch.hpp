#pragma once
// A stuck sensor: while the arm moves, the sensor's view changes and so does its output (its
// noise alone flips the last ADC bit). A long run of identical samples during motion means the
// sensor or its wiring is stuck. Samples taken at rest are not fed: a still view may read steady.
namespace armd::sorting {

class SensorWatch {
public:
    explicit SensorWatch(int window) : window_(window) {}

    // True once `window` samples in a row have been equal.
    bool moving_sample(int raw) {
        run_ = raw == last_ ? run_ + 1 : 1;
        last_ = raw;
        return run_ >= window_;
    }

private:
    int window_;
    int last_ = -1;
    int run_ = 0;
};

}  // namespace armd::sorting

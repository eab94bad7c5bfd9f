// Readings from samples, classes from readings, and the ambiguous near range resolved only by
// a second reading that agrees.
#include <gtest/gtest.h>

#include "sorting/classifier.hpp"
#include "sorting/measurement.hpp"
#include "sorting/sensor_watch.hpp"

namespace armd::sorting {
namespace {

const sensor::SensorModel kSensor;
const MeasurementSettings kSettings;
const Thresholds kThresholds;

std::uint16_t raw_at(double distance_m) { return kSensor.adc.to_raw(kSensor.curve.volts_at(distance_m)); }

std::vector<device::IrSample> samples(std::vector<int> raws) {
    std::vector<device::IrSample> out;
    std::uint32_t t = 1000;
    for (int raw : raws) {
        device::IrSample s;
        s.raw = static_cast<std::uint16_t>(raw);
        s.volts = kSensor.adc.to_volts(s.raw);
        s.step_volts = kSensor.adc.to_volts(1) - kSensor.adc.to_volts(0);
        s.board_time_ms = t += 38;
        out.push_back(s);
    }
    return out;
}

Reading reading_at(double distance_m) {
    const int r = raw_at(distance_m);
    return summarize(samples({r, r + 1, r, r - 1, r, r, r + 1, r, r}), kSensor, kSettings);
}

TEST(Measurement, MedianOfTheSamplesThroughTheCurve) {
    const Reading r = reading_at(0.138);
    EXPECT_NEAR(r.distance.distance_m, 0.138, 0.001);
    EXPECT_EQ(r.distance.range, sensor::Range::in_range);
    EXPECT_EQ(r.kept, 9);
    EXPECT_EQ(r.first_ms, 1038u);
    EXPECT_EQ(r.last_ms, 1000u + 9 * 38);
    EXPECT_TRUE(trustworthy(r, kSettings));
}

TEST(Measurement, RejectsAnOutlierAndLowersTheConfidence) {
    const int r = raw_at(0.120);
    const Reading clean = summarize(samples({r, r, r + 1, r, r - 1, r, r, r + 1, r}), kSensor, kSettings);
    const Reading spiked = summarize(samples({r, r, r + 1, r, 900, r - 1, r, r, r + 1}), kSensor, kSettings);
    EXPECT_EQ(spiked.kept, 8);
    EXPECT_EQ(spiked.raw.size(), 9u) << "the raw samples are kept as they came";
    EXPECT_NEAR(spiked.distance.distance_m, 0.120, 0.001);
    EXPECT_LT(spiked.confidence, clean.confidence);
}

TEST(Measurement, WildlyNoisySamplesAreNotTrusted) {
    const Reading r = summarize(samples({300, 420, 350, 500, 280, 460, 390, 330, 440}), kSensor, kSettings);
    EXPECT_GT(r.spread_m, kSettings.max_spread_m);
    EXPECT_FALSE(trustworthy(r, kSettings));
}

TEST(Classifier, ThresholdsFollowTheErrata) {
    EXPECT_EQ(classify(0.099, kThresholds), store::HeightClass::tall_object);
    EXPECT_EQ(classify(0.101, kThresholds), store::HeightClass::short_object);
    EXPECT_EQ(classify(0.129, kThresholds), store::HeightClass::short_object);
    EXPECT_TRUE(occupied(reading_at(0.126), kThresholds));
    EXPECT_FALSE(occupied(reading_at(0.136), kThresholds));
}

TEST(Classifier, AnAmbiguousReadingAlwaysMeansSomethingIsThere) {
    const Reading near = reading_at(0.080);
    EXPECT_TRUE(near.ambiguous());
    EXPECT_TRUE(occupied(near, kThresholds));
}

TEST(Classifier, AHigherReadingResolvesTheFarBranch) {
    const auto d = resolve_ambiguous(reading_at(0.080), reading_at(0.160), 0.080, kSensor, kSettings.consistency_v);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, 0.080, 0.0015);
}

TEST(Classifier, AHigherReadingResolvesTheNearBranch) {
    // 45 mm is on the rising branch: its voltage reads as about 84 mm on the far one.
    const Reading low = reading_at(0.045);
    ASSERT_TRUE(low.ambiguous());
    EXPECT_GT(low.distance.distance_m, 0.07);
    const auto d = resolve_ambiguous(low, reading_at(0.125), 0.080, kSensor, kSettings.consistency_v);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, 0.045, 0.0015);
}

TEST(Classifier, DisagreeingReadingsAreNotResolved) {
    EXPECT_FALSE(resolve_ambiguous(reading_at(0.080), reading_at(0.200), 0.080, kSensor, kSettings.consistency_v));
}

TEST(Classifier, BothReadingsAmbiguousStillResolveWhenOnlyOneDistanceFitsBoth) {
    // The arm can rise only about 30 mm over the sorting area (the wrist's limit): a 56 mm surface
    // reads ambiguous from both heights, and only the near branch fits the pair.
    const Reading low = reading_at(0.056);
    const Reading high = reading_at(0.086);
    ASSERT_TRUE(low.ambiguous());
    ASSERT_TRUE(high.ambiguous());
    const auto d = resolve_ambiguous(low, high, 0.030, kSensor, kSettings.consistency_v);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, 0.056, 0.0015);
}

TEST(Classifier, AReadingJustUnderThePeakIsOneAnswerThoughTheFarBranchFitsASliverOfIt) {
    // An SSC-32U's 8-bit counts: a 56 mm surface read just over 0.1 V under the peak, so the
    // near branch fits up to 59.75 mm, the peak misses by a hair, and 60.5 mm fits again.
    const sensor::Adc coarse{5.0, 8};
    auto reading = [&](std::vector<int> raws) {
        std::vector<device::IrSample> out = samples(raws);
        for (auto& s : out) {
            s.volts = coarse.to_volts(s.raw);
            s.step_volts = coarse.to_volts(1) - coarse.to_volts(0);
        }
        return summarize(out, kSensor, kSettings);
    };
    const Reading low = reading({153, 153, 154, 153, 152, 153, 153, 154, 153});
    const Reading high = reading({134, 135, 134, 134, 135, 134, 134, 135, 134});
    ASSERT_TRUE(low.ambiguous());
    const auto d = resolve_ambiguous(low, high, 0.030, kSensor, kSettings.consistency_v);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, 0.056, 0.0015);
}

TEST(Classifier, ARiseTooSmallToTellTheBranchesApartIsNotResolved) {
    EXPECT_FALSE(resolve_ambiguous(reading_at(0.045), reading_at(0.046), 0.001, kSensor, kSettings.consistency_v));
}

TEST(SensorWatch, ARunOfEqualSamplesWhileMovingIsStuck) {
    SensorWatch watch(5);
    for (int raw : {300, 301, 300, 300, 300, 300}) EXPECT_FALSE(watch.moving_sample(raw));
    EXPECT_TRUE(watch.moving_sample(300));
}

}  // namespace
}  // namespace armd::sorting

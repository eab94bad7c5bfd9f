#pragma once
// A real SQLite file in a fresh temporary directory per test, and helpers to fill it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "store/store.hpp"

namespace armd::store::testing {

inline Timestamp at_seconds(double seconds) {
    return Timestamp(std::chrono::microseconds(static_cast<std::int64_t>(seconds * 1e6)));
}

class StoreTest : public ::testing::Test {
public:
    // An object of the job with plausible fields; the caller overrides what the test is about.
    static SortedObject object_of(const Job& job, double time_s, double height_mm,
                                  HeightClass height_class = HeightClass::short_object,
                                  Outcome outcome = Outcome::placed);

protected:
    StoreTest();
    ~StoreTest() override;

    Store open_store();
    // A running job of the given mode, started at t = 0.
    Job start_job(Store& store, int mode = 2);

    std::filesystem::path dir_;
    std::string path_;
};

}  // namespace armd::store::testing

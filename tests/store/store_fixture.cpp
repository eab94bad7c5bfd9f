#include "store_fixture.hpp"

#include <random>

namespace armd::store::testing {

StoreTest::StoreTest() {
    std::random_device seed;
    dir_ = std::filesystem::temp_directory_path() /
           ("armd_store_test_" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "history.db").string();
}

StoreTest::~StoreTest() { std::filesystem::remove_all(dir_); }

Store StoreTest::open_store() {
    auto store = Store::open(path_);
    if (!store) ADD_FAILURE() << store.error().code << ": " << store.error().message;
    return std::move(store).value();
}

Job StoreTest::start_job(Store& store, int mode) {
    auto job = store.create_job(mode, R"({"count": 50})", at_seconds(0));
    if (!job) ADD_FAILURE() << job.error().code << ": " << job.error().message;
    return std::move(job).value();
}

SortedObject StoreTest::object_of(const Job& job, double time_s, double height_mm,
                                  HeightClass height_class, Outcome outcome) {
    SortedObject object;
    object.job_id = job.id;
    object.time = at_seconds(time_s);
    object.mode = job.mode;
    object.raw_samples = {301, 305, 299, 302, 300};
    object.height_m = height_mm / 1000;
    object.distance_m = 0.138 - object.height_m;
    object.height_class = height_class;
    object.confidence = 0.9;
    object.destination = height_class == HeightClass::tall_object ? "bucket_right" : "bucket_left";
    object.cycle_time_s = 7.5;
    object.outcome = outcome;
    return object;
}

}  // namespace armd::store::testing

// The "poses" and "sorting" sections: validation that names the field, and saving that leaves
// every other section of the shared config file byte for byte as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "arm/config_loader.hpp"
#include "common/config_file.hpp"
#include "sorting/sorting_config.hpp"

namespace armd::sorting {
namespace {

arm::ArmConfig shipped_arm() { return arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value(); }

nlohmann::json shipped_document() {
    std::ifstream in(ARMD_CONFIG_DIR "/al5d.json");
    return nlohmann::json::parse(in);
}

std::string read(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string refusal(nlohmann::json document) {
    const auto config = parse_sorting_config(document, shipped_arm());
    EXPECT_FALSE(config.ok());
    return config.ok() ? "" : config.error().code + " " + config.error().message;
}

TEST(SortingConfig, ShippedConfigCarriesThePapersThresholds) {
    const auto config = parse_sorting_config(shipped_document(), shipped_arm());
    ASSERT_TRUE(config.ok()) << config.error().message;
    EXPECT_DOUBLE_EQ(config->settings.thresholds.baseline_m, 0.138);
    EXPECT_DOUBLE_EQ(config->settings.thresholds.tall_below_m, 0.100);
    EXPECT_EQ(config->poses.area_short.grid.slot_count(), 6);
}

TEST(SortingConfig, RefusalsNameTheField) {
    auto doc = shipped_document();
    doc["sorting"]["thresholds"]["tall_below_mm"] = "ten";
    EXPECT_EQ(refusal(doc), "invalid_config sorting.thresholds.tall_below_mm: must be a number");

    doc = shipped_document();
    doc["sorting"]["measurement"]["sampels"] = 9;
    EXPECT_EQ(refusal(doc), "invalid_config sorting.measurement.sampels: unknown field");

    doc = shipped_document();
    doc["poses"]["measure"]["joints_deg"][1] = 200.0;
    EXPECT_EQ(refusal(doc), "invalid_config poses.measure.joints_deg[1]: outside the shoulder joint's limits");

    doc = shipped_document();
    doc["poses"].erase("bucket_right");
    EXPECT_EQ(refusal(doc), "invalid_config poses.bucket_right: missing");

    doc = shipped_document();
    doc["poses"]["area_tall"]["grid"]["rows"] = 0;
    EXPECT_EQ(refusal(doc), "invalid_config poses.area_tall.grid.rows: must be an integer in 1..20");
}

TEST(SortingConfig, TallThresholdMustLieBelowTheEmptyBaseline) {
    auto doc = shipped_document();
    doc["sorting"]["thresholds"]["tall_below_mm"] = 135.0;
    EXPECT_EQ(refusal(doc), "invalid_config sorting.thresholds.tall_below_mm: must be closer than the baseline "
                            "less the empty margin");
}

TEST(JsonSections, ReplacesOneSectionAndKeepsEveryOtherByte) {
    const std::string arm = "{\"a\": [1,2,  3], \"s\": \"x}\\\"y\"}";
    const std::string text = "{\n  \"arm\": " + arm + ",\n  \"poses\": {\"old\": 1},\n  \"tail\": true\n}\n";
    const auto out = replace_section(text, "poses", nlohmann::ordered_json{{"new", 2}});
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(*out, "{\n  \"arm\": " + arm + ",\n  \"poses\": {\n    \"new\": 2\n  },\n  \"tail\": true\n}\n");
}

TEST(JsonSections, AppendsAnAbsentSection) {
    const auto out = replace_section("{\"arm\": 1}\n", "sorting", nlohmann::ordered_json{{"k", 1}});
    ASSERT_TRUE(out.ok());
    EXPECT_EQ(nlohmann::json::parse(*out), nlohmann::json::parse(R"({"arm": 1, "sorting": {"k": 1}})"));
    EXPECT_TRUE(out->starts_with("{\"arm\": 1,\n  \"sorting\""));
}

TEST(JsonSections, RefusesWhatIsNotAnObject) {
    EXPECT_EQ(replace_section("[1, 2]", "poses", {}).error().code, "config_syntax");
    EXPECT_EQ(replace_section("{\"arm\": ", "poses", {}).error().code, "config_syntax");
}

// The shipped config, copied into a fresh folder of its own that goes with the object.
struct ConfigCopy {
    ConfigCopy()
        : dir(std::filesystem::temp_directory_path() / ("armd-sorting-config-" + std::to_string(std::random_device{}()))),
          file(dir / "al5d.json") {
        std::filesystem::create_directories(dir);
        std::filesystem::copy_file(ARMD_CONFIG_DIR "/al5d.json", file);
    }
    ~ConfigCopy() { std::filesystem::remove_all(dir); }
    std::filesystem::path dir;
    std::filesystem::path file;
};

TEST(SortingConfig, SaveRewritesOnlyItsSectionsAndLoadsBack) {
    const ConfigCopy copy;
    const auto& dir = copy.dir;
    const auto& file = copy.file;
    const auto arm = shipped_arm();
    auto config = load_sorting_config(file, arm).value();
    config.settings.thresholds.baseline_m = 0.1372;
    config.poses.bucket.q[0] = 0.5;
    ASSERT_TRUE(save_sorting_config(file, config).ok());

    const auto reloaded = load_sorting_config(file, arm);
    ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
    EXPECT_NEAR(reloaded->settings.thresholds.baseline_m, 0.1372, 1e-9);
    EXPECT_NEAR(reloaded->poses.bucket.q[0], 0.5, 1e-5);
    const auto before = nlohmann::json::parse(read(ARMD_CONFIG_DIR "/al5d.json"));
    const auto after = nlohmann::json::parse(read(file));
    EXPECT_EQ(after["arm"], before["arm"]);
    // The arm's text itself, not just its value: teaching must not reformat it.
    const std::string original = read(ARMD_CONFIG_DIR "/al5d.json");
    const auto arm_text = original.substr(0, original.find("\"poses\""));
    EXPECT_TRUE(read(file).starts_with(arm_text));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1)
        << "the temporary file is gone";
}

// Teaching runs as whoever runs armd, often root: the config keeps its operator's mode and owner.
TEST(SortingConfig, SaveKeepsTheFilesModeAndOwner) {
    const ConfigCopy copy;
    const auto& file = copy.file;
    ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
    // As root, an owner other than the process; otherwise the process's own, which must stay too.
    const uid_t owner = ::geteuid() == 0 ? 4242 : ::geteuid();
    const gid_t group = ::geteuid() == 0 ? 4343 : ::getegid();
    ASSERT_EQ(::chown(file.c_str(), owner, group), 0);
    auto config = load_sorting_config(file, shipped_arm()).value();
    config.settings.thresholds.baseline_m = 0.1301;
    ASSERT_TRUE(save_sorting_config(file, config).ok());
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(st.st_uid, owner);
    EXPECT_EQ(st.st_gid, group);
    EXPECT_NEAR(load_sorting_config(file, shipped_arm())->settings.thresholds.baseline_m, 0.1301, 1e-9);
}

// A temporary file that cannot be made (a folder in its place, which stops root too): a clear
// error, and the config as it was.
TEST(SortingConfig, ASaveThatCannotWriteLeavesTheConfigWhole) {
    const ConfigCopy copy;
    const auto& dir = copy.dir;
    const auto& file = copy.file;
    const std::string before = read(file);
    std::filesystem::create_directory(file.string() + ".tmp" + std::to_string(::getpid()));
    auto config = load_sorting_config(file, shipped_arm()).value();
    config.settings.thresholds.baseline_m = 0.1301;
    const auto saved = save_sorting_config(file, config);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().code, "config_unwritable");
    EXPECT_NE(saved.error().message.find(dir.string()), std::string::npos) << saved.error().message;
    EXPECT_EQ(read(file), before);
}

}  // namespace
}  // namespace armd::sorting

// A route's body declaration: the parser it makes refuses each kind of bad body naming the
// field, and the schema it makes says the same rules.
#include <gtest/gtest.h>

#include "api/body_spec.hpp"
#include "api/response.hpp"

namespace armd::api::test {
namespace {

using nlohmann::json;

const BodySpec kSpec{{{.name = "joint", .type = FieldType::string, .required = true, .one_of = {"base", "elbow"}},
                      {.name = "speed", .minimum = 0, .exclusive_minimum = true, .unit = "deg/s"},
                      {.name = "angles", .type = FieldType::numbers, .count = 2},
                      {.name = "count", .type = FieldType::integer, .minimum = 1, .maximum = 9}}};

Error refused(const std::string& body) {
    auto parsed = kSpec.parse(body);
    EXPECT_FALSE(parsed.ok()) << body;
    return parsed.ok() ? Error{} : parsed.error();
}

TEST(BodySpec, RefusesEachBadFieldByName) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"({})", "joint"},
        {R"({"joint": "wrist"})", "joint"},
        {R"({"joint": "base", "speed": 0})", "speed"},
        {R"({"joint": "base", "speed": "fast"})", "speed"},
        {R"({"joint": "base", "angles": [1]})", "angles"},
        {R"({"joint": "base", "angles": [1, "x"]})", "angles"},
        {R"({"joint": "base", "count": 1.5})", "count"},
        {R"({"joint": "base", "count": 10})", "count"},
        {R"({"joint": "base", "colour": "red"})", "colour"},
    };
    for (const auto& [body, field] : cases) {
        const Error error = refused(body);
        EXPECT_EQ(error.code, "invalid_request") << body;
        EXPECT_EQ(error.field, field) << body;
        EXPECT_TRUE(error.message.starts_with(field + ": ")) << error.message;
    }
    EXPECT_EQ(refused("").code, "invalid_json");
    EXPECT_EQ(refused("[1]").code, "invalid_json");
    EXPECT_TRUE(refused("[1]").field.empty());
}

TEST(BodySpec, AcceptsAValidBodyAndReadsOnlyDeclaredFields) {
    auto body = kSpec.parse(R"({"joint": "elbow", "speed": 2.5, "angles": [1, 2], "count": null})");
    ASSERT_TRUE(body.ok()) << body.error().message;
    EXPECT_EQ(body->string("joint"), "elbow");
    EXPECT_EQ(body->optional_number("speed"), 2.5);
    EXPECT_EQ(body->numbers("angles"), (std::vector<double>{1, 2}));
    EXPECT_FALSE(body->optional_integer("count").has_value());
    EXPECT_THROW((void)body->has("colour"), std::logic_error);
}

TEST(BodySpec, SchemaSaysTheSameRules) {
    const json schema = kSpec.schema();
    EXPECT_EQ(schema["required"], json::array({"joint"}));
    EXPECT_EQ(schema["additionalProperties"], false);
    EXPECT_EQ(schema["properties"]["joint"]["enum"], json::array({"base", "elbow"}));
    EXPECT_EQ(schema["properties"]["speed"]["exclusiveMinimum"], 0);
    EXPECT_EQ(schema["properties"]["angles"]["minItems"], 2);
    EXPECT_EQ(schema["properties"]["count"]["type"], "integer");
    EXPECT_EQ(schema["properties"]["count"]["maximum"], 9);
}

TEST(BodySpec, AnOptionalBodyMayBeEmpty) {
    const BodySpec spec{.fields = {{.name = "holder", .type = FieldType::string}}, .optional = true};
    EXPECT_TRUE(spec.parse("").ok());
    EXPECT_FALSE(spec.parse("{").ok());
}

TEST(ErrorResponse, CarriesTheFieldAsAMember) {
    const Response with = error_response(400, make_field_error("invalid_request", "x_mm", "x_mm: is required"));
    EXPECT_EQ(json::parse(with.body)["error"]["field"], "x_mm");
    const Response without = error_response(422, make_error("out_of_reach", "too far"));
    EXPECT_FALSE(json::parse(without.body)["error"].contains("field"));
}

}  // namespace
}  // namespace armd::api::test

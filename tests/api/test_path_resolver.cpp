// The static-file resolver as a pure function: every traversal trick we know must end in an
// error, and ordinary paths must still resolve.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "api/path_resolver.hpp"

namespace armd::api {
namespace {

namespace fs = std::filesystem;

class PathResolver : public ::testing::Test {
protected:
    void SetUp() override {
        base_ = fs::temp_directory_path() / ("armd_path_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(base_);
        fs::create_directories(base_ / "web" / "sub");
        fs::create_directories(base_ / "web2");
        write(base_ / "secret.txt", "secret");
        write(base_ / "web2" / "neighbour.txt", "neighbour");
        write(base_ / "web" / "index.html", "<html>");
        write(base_ / "web" / "sub" / "index.html", "<sub>");
        write(base_ / "web" / "sub" / "a b.txt", "space");
        write(base_ / "web" / "caf\xc3\xa9.txt", "utf8");
        fs::create_symlink(base_ / "secret.txt", base_ / "web" / "link_out");
        fs::create_symlink(base_, base_ / "web" / "dir_out");
        fs::create_symlink(base_ / "web" / "index.html", base_ / "web" / "link_in");
        root_ = fs::canonical(base_ / "web");
    }
    void TearDown() override { fs::remove_all(base_); }

    static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

    Result<fs::path> resolve(std::string_view url) { return resolve_static_path(root_, url); }

    fs::path base_;
    fs::path root_;
};

TEST_F(PathResolver, ServesOrdinaryFiles) {
    EXPECT_EQ(resolve("/index.html").value(), root_ / "index.html");
    EXPECT_EQ(resolve("/").value(), root_ / "index.html");
    EXPECT_EQ(resolve("/sub/").value(), root_ / "sub" / "index.html");
    EXPECT_EQ(resolve("/sub").value(), root_ / "sub" / "index.html");
    EXPECT_EQ(resolve("/sub/a%20b.txt").value(), root_ / "sub" / "a b.txt");
    EXPECT_EQ(resolve("//sub//index.html").value(), root_ / "sub" / "index.html");
    EXPECT_EQ(resolve("/caf%C3%A9.txt").value(), root_ / "caf\xc3\xa9.txt");
    EXPECT_EQ(resolve("/link_in").value(), root_ / "index.html");
}

TEST_F(PathResolver, MissingFilesAreNotFound) {
    EXPECT_EQ(resolve("/nope.html").error().code, "not_found");
    EXPECT_EQ(resolve("/sub/nope/").error().code, "not_found");
}

// Every one of these is a bad request: they never reach the file system.
TEST_F(PathResolver, RejectsTraversalAndEncodingTricks) {
    const char* attempts[] = {
        "/../secret.txt",
        "/..",
        "/sub/../../secret.txt",
        "/sub/../index.html",
        "/./index.html",
        "/%2e%2e/secret.txt",
        "/%2E%2E/secret.txt",
        "/.%2e/secret.txt",
        "/%2e./secret.txt",
        "/%2e%2e%2fsecret.txt",
        "/..%2fsecret.txt",
        "/..%2Fsecret.txt",
        "/sub%2f..%2f..%2fsecret.txt",
        "/..\\secret.txt",
        "/..%5csecret.txt",
        "/..%5Csecret.txt",
        "/sub\\index.html",
        "/index.html%00.png",
        "/%00",
        "/%",
        "/%2",
        "/%zz",
        "/%g0/",
        "/%C0%AE%C0%AE/secret.txt",      // overlong '.'
        "/%C0%AF",                       // overlong '/'
        "/%E0%80%AE%E0%80%AE/secret.txt",  // three-byte overlong '.'
        "/%C1%9C",                       // overlong '\'
        "/%ED%A0%80",                    // UTF-16 surrogate
        "/%F4%90%80%80",                 // beyond U+10FFFF
        "/%FF",
        "index.html",
        "",
    };
    for (const char* attempt : attempts) {
        const auto result = resolve(attempt);
        ASSERT_FALSE(result.ok()) << attempt;
        EXPECT_EQ(result.error().code, "bad_request") << attempt;
    }
}

// Double encoding decodes once to a literal "%2e%2e" name, which does not exist.
TEST_F(PathResolver, DoubleEncodingIsALiteralName) {
    EXPECT_EQ(resolve("/%252e%252e/secret.txt").error().code, "not_found");
    EXPECT_EQ(resolve("/%252e%252e%252fsecret.txt").error().code, "not_found");
}

TEST_F(PathResolver, SymlinksOutOfTheRootAreRefused) {
    EXPECT_EQ(resolve("/link_out").error().code, "not_found");
    EXPECT_EQ(resolve("/dir_out/secret.txt").error().code, "not_found");
    EXPECT_EQ(resolve("/dir_out/web2/neighbour.txt").error().code, "not_found");
}

// A sibling directory whose name starts with the root's name is still outside.
TEST_F(PathResolver, PrefixSiblingIsOutside) {
    fs::create_symlink(base_ / "web2", base_ / "web" / "to_web2");
    EXPECT_EQ(resolve("/to_web2/neighbour.txt").error().code, "not_found");
}

TEST(PercentDecode, DecodesAndRejectsMalformed) {
    EXPECT_EQ(percent_decode("a%20b%2Fc").value(), "a b/c");
    EXPECT_EQ(percent_decode("plain").value(), "plain");
    EXPECT_FALSE(percent_decode("%4").ok());
    EXPECT_FALSE(percent_decode("%x1").ok());
    EXPECT_FALSE(percent_decode("abc%").ok());
}

TEST(Utf8, ValidatesStrictly) {
    EXPECT_TRUE(valid_utf8("ascii"));
    EXPECT_TRUE(valid_utf8("caf\xc3\xa9"));
    EXPECT_TRUE(valid_utf8("\xf0\x9f\xa4\x96"));
    EXPECT_FALSE(valid_utf8("\xc0\xae"));
    EXPECT_FALSE(valid_utf8("\xc3"));
    EXPECT_FALSE(valid_utf8("\xed\xa0\x80"));
    EXPECT_FALSE(valid_utf8("\x80"));
}

}  // namespace
}  // namespace armd::api

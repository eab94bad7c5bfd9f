// The page's address with the token in its fragment: printed by the start that creates the
// token, printed again by `armd token` (docs/server.md).
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdio>

#include "serve_process.hpp"

namespace armd::app::test {
namespace {

struct Output {
    int status = -1;
    std::string text;  // stdout and stderr
};

Output armd_token(const std::string& args) {
    Output out;
    const std::string command = std::string(ARMD_BINARY) + " token " + args + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return out;
    char buffer[256];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.text.append(buffer, n);
    const int status = ::pclose(pipe);
    out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::string page_of(const ServeProcess& server) { return "http://127.0.0.1:" + std::to_string(server.port()) + "/"; }

TEST(PageAddress, TheFirstStartPrintsItWithTheTokenAndArmdTokenAgain) {
    ServeProcess first;
    EXPECT_EQ(first.printed_page(), page_of(first) + "#token=" + first.token());
    const std::string db = (first.dir() / "armd.db").string();
    const Output again = armd_token("--db '" + db + "' --listen 127.0.0.1:" + std::to_string(first.port()));
    EXPECT_EQ(again.status, 0) << again.text;
    EXPECT_EQ(again.text, "page: " + page_of(first) + "#token=" + first.token() + "\n");
    // --token-file names the same file directly.
    const Output by_file = armd_token("--token-file '" + db + ".token' --listen 127.0.0.1:" + std::to_string(first.port()));
    EXPECT_EQ(by_file.text, again.text);

    first.keep_dir();
    const auto dir = first.dir();
    ASSERT_EQ(first.terminate(), 0);
    // A later start reads the token file and prints the address only.
    ServeProcess later({}, dir);
    EXPECT_EQ(later.printed_page(), page_of(later));
    EXPECT_EQ(later.token(), first.token());
}

TEST(PageAddress, ArmdTokenNamesTheMissingFileAndRefusesServeOnlyOptions) {
    const Output missing = armd_token("--db /nonexistent/armd.db");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.text.find("/nonexistent/armd.db.token"), std::string::npos) << missing.text;
    const Output unknown = armd_token("--sim");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.text.find("unknown option --sim"), std::string::npos) << unknown.text;
}

}  // namespace
}  // namespace armd::app::test

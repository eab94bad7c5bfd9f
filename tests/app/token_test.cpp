// The page's address with the token in its fragment: printed by the start that creates the
// token, printed again by `armd token` (docs/server.md).
#include <gtest/gtest.h>

#include "command_output.hpp"
#include "serve_process.hpp"

namespace armd::app::test {
namespace {

Output armd_token(const std::string& args) { return armd("token " + args); }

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

// A server started with TLS prints its page as https:, and `armd token` given the same pair
// prints it the same way; one of the pair alone is a usage error for both commands.
TEST(PageAddress, WithTlsTheAddressIsHttpsAndThePairGoesTogether) {
    const Output without_key = armd_token("--db /nonexistent/armd.db --tls-cert /etc/ssl/certs/x.pem");
    EXPECT_EQ(without_key.status, 2);
    EXPECT_NE(without_key.text.find("give --tls-cert and --tls-key together"), std::string::npos) << without_key.text;
    const Output serve = armd("serve --sim --tls-key /k.pem");
    EXPECT_EQ(serve.status, 2) << serve.text;
    EXPECT_NE(serve.text.find("give --tls-cert and --tls-key together"), std::string::npos) << serve.text;

    ServeProcess first;
    const std::string db = (first.dir() / "armd.db").string();
    const Output https = armd_token("--db '" + db + "' --listen 127.0.0.1:8443 --tls-cert a.crt --tls-key a.key");
    EXPECT_EQ(https.status, 0) << https.text;
    EXPECT_EQ(https.text, "page: https://127.0.0.1:8443/#token=" + first.token() + "\n");
}

}  // namespace
}  // namespace armd::app::test

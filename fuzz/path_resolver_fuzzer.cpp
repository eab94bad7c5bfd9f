// The static-file path resolver against hostile request paths, over a real web root that holds
// the traps a traversal would aim for: a file beside the root, symlinks leading out of it, and a
// symlink that stays inside (allowed). Any path it accepts must name a regular file under the
// canonical root; nothing outside may ever come back.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "api/path_resolver.hpp"

namespace {

namespace fs = std::filesystem;

fs::path g_scratch;  // removed at exit
fs::path g_root;     // canonical, as StaticFiles passes it

void touch(const fs::path& file) { std::ofstream(file) << file.filename().string(); }

void remove_scratch() {
    std::error_code ec;
    fs::remove_all(g_scratch, ec);
}

void make_web_root() {
    std::string scratch = (fs::temp_directory_path() / "armd-fuzz-paths-XXXXXX").string();
    if (!mkdtemp(scratch.data())) {
        std::perror("mkdtemp");
        std::exit(1);
    }
    g_scratch = scratch;
    std::atexit(remove_scratch);

    fs::create_directories(g_scratch / "outside");
    touch(g_scratch / "outside" / "secret.txt");
    touch(g_scratch / "root.txt");  // shares the root's name as a prefix: "/web" vs "/web.txt"
    const fs::path web = g_scratch / "web";
    fs::create_directories(web / "sub" / "deeper");
    fs::create_directories(web / "empty");  // a directory without index.html
    touch(web / "index.html");
    touch(web / "app.js");
    touch(web / "a b.css");
    touch(web / "caf\xc3\xa9.txt");
    touch(web / "%2e");
    touch(web / "sub" / "index.html");
    touch(web / "sub" / "deeper" / "page.html");
    fs::create_directory_symlink("../outside", web / "out_dir");
    fs::create_symlink("../outside/secret.txt", web / "out_file");
    fs::create_symlink("../../root.txt", web / "sub" / "up_file");
    fs::create_symlink("app.js", web / "in_file");
    fs::create_symlink("missing", web / "dangling");
    g_root = fs::canonical(web);
}

bool inside_root(const fs::path& path) {
    auto it = path.begin();
    for (const auto& part : g_root) {
        if (it == path.end() || *it != part) return false;
        ++it;
    }
    return it != path.end();
}

[[noreturn]] void fail(const char* what, std::string_view input) {
    std::fprintf(stderr, "path_resolver_fuzzer: %s: \"%.*s\"\n", what,
                 static_cast<int>(input.size()), input.data());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    make_web_root();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view url(reinterpret_cast<const char*>(data), size);
    (void)armd::api::valid_utf8(url);
    if (auto decoded = armd::api::percent_decode(url); decoded && decoded->size() > url.size())
        fail("percent decoding grew the input", url);

    const auto resolved = armd::api::resolve_static_path(g_root, url);
    if (!resolved) {
        const auto& code = resolved.error().code;
        if (code != "bad_request" && code != "not_found") fail("unexpected error code", url);
        return 0;
    }
    const fs::path& file = resolved.value();
    if (!inside_root(file)) fail("resolved outside the web root", url);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fail("resolved to something that is not a file", url);
    if (fs::canonical(file, ec) != file) fail("resolved path is not canonical", url);
    return 0;
}

#include "api/api_token.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <strings.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace armd::api {
namespace {

constexpr std::size_t kTokenBytes = 32;

Error file_error(const std::filesystem::path& file, std::string what) {
    return make_error("bad_token_file", "token file " + file.string() + ": " + what);
}

std::string errno_text() { return std::strerror(errno); }

// Closes on every path out of the functions below.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

std::string trim(std::string text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    const auto last = text.find_last_not_of(" \t\r\n");
    return first == std::string::npos ? std::string{} : text.substr(first, last - first + 1);
}

Status write_new_token(const std::filesystem::path& file, const std::string& token) {
    // 0600 at creation, so there is no moment when the file is readable by others.
    Fd out{::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600)};
    if (out.fd < 0) return file_error(file, errno_text());
    const std::string line = token + "\n";
    if (::write(out.fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()) ||
        ::fsync(out.fd) != 0) {
        return file_error(file, errno_text());
    }
    return Ok{};
}

}  // namespace

Result<std::string> read_token(const std::filesystem::path& file) {
    Fd in{::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC)};
    if (in.fd < 0) return file_error(file, errno_text());
    struct stat info {};
    if (::fstat(in.fd, &info) != 0) return file_error(file, errno_text());
    if (!S_ISREG(info.st_mode)) return file_error(file, "not a regular file");
    if ((info.st_mode & 077) != 0) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
        return file_error(file, std::string("mode ") + mode +
                                    " lets others read it; run chmod 600 and restart");
    }
    std::string text(4096, '\0');
    const auto n = ::read(in.fd, text.data(), text.size());
    if (n < 0) return file_error(file, errno_text());
    text.resize(static_cast<std::size_t>(n));
    text = trim(std::move(text));
    if (text.size() < kTokenBytes) return file_error(file, "the token is shorter than 32 characters");
    return text;
}

Result<std::string> generate_token() {
    std::array<unsigned char, kTokenBytes> bytes{};
    Fd random{::open("/dev/urandom", O_RDONLY | O_CLOEXEC)};
    if (random.fd < 0 ||
        ::read(random.fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) {
        return make_error("no_entropy", "cannot read /dev/urandom: " + errno_text());
    }
    static constexpr char kHex[] = "0123456789abcdef";
    std::string token;
    for (unsigned char byte : bytes) {
        token += kHex[byte >> 4];
        token += kHex[byte & 0x0f];
    }
    return token;
}

Result<std::string> load_or_create_token(
    const std::filesystem::path& file,
    const std::function<void(std::string_view token)>& on_created) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return read_token(file);
    auto token = generate_token();
    if (!token) return token.error();
    const auto written = write_new_token(file, token.value());
    if (!written) {
        // Another process created it between our check and our open: use theirs.
        if (std::filesystem::exists(file, ec)) return read_token(file);
        return written.error();
    }
    on_created(token.value());
    return token;
}

bool token_equals(std::string_view presented, std::string_view expected) {
    // Every byte of `expected` is visited whatever `presented` holds; the length difference is
    // folded into the same accumulator instead of returning early.
    unsigned char diff = presented.size() == expected.size() ? 0 : 1;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const unsigned char p = i < presented.size() ? static_cast<unsigned char>(presented[i]) : 0;
        diff |= static_cast<unsigned char>(p ^ static_cast<unsigned char>(expected[i]));
    }
    return diff == 0 && !expected.empty();
}

std::optional<std::string_view> presented_token(std::optional<std::string_view> x_api_key,
                                                std::optional<std::string_view> authorization) {
    if (x_api_key) return x_api_key;
    if (!authorization) return std::nullopt;
    constexpr std::string_view kBearer = "Bearer ";
    if (authorization->size() > kBearer.size() &&
        strncasecmp(authorization->data(), kBearer.data(), kBearer.size()) == 0) {
        return authorization->substr(kBearer.size());
    }
    return std::nullopt;
}

}  // namespace armd::api

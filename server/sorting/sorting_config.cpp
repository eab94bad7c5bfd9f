#include "sorting/sorting_config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sorting/json_sections.hpp"

namespace armd::sorting {
namespace {

Result<std::string> read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return make_error("config_unreadable", "cannot read " + file.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Status unwritable(const std::string& what, const std::filesystem::path& file) {
    return make_error("config_unwritable", what + " " + file.string() + ": " + std::strerror(errno));
}

// Written whole to a temporary file beside it, flushed to disk, then renamed over it: a crash
// leaves the old config or the new one, never half of either. The new file gets the old one's
// mode and owner, so teaching as root does not hand an operator's 0600 config to root, nor
// make it readable by others.
Status write_atomically(const std::filesystem::path& file, const std::string& text) {
    struct stat old {};
    const bool existed = ::stat(file.c_str(), &old) == 0;
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(::getpid());
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return unwritable("cannot create", temp);
    auto fail = [&](const std::string& what) {
        const Status error = unwritable(what, temp);
        ::close(fd);
        ::unlink(temp.c_str());
        return error;
    };
    if (existed && ::fchown(fd, old.st_uid, old.st_gid) != 0) return fail("cannot keep the owner of");
    if (::fchmod(fd, existed ? old.st_mode & 07777 : 0644) != 0) return fail("cannot keep the mode of");
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return fail("cannot write");
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) return fail("cannot flush");
    ::close(fd);
    if (::rename(temp.c_str(), file.c_str()) != 0) {
        const Status error = unwritable("cannot replace", file);
        ::unlink(temp.c_str());
        return error;
    }
    return Ok{};
}

}  // namespace

Result<SortingConfig> parse_sorting_config(const nlohmann::json& document, const arm::ArmConfig& arm) {
    if (!document.is_object() || !document.contains("poses"))
        return make_error("invalid_config", "poses: missing");
    auto poses = parse_poses(document.at("poses"), arm);
    if (!poses) return poses.error();
    auto settings = parse_sorting_settings(document.contains("sorting") ? document.at("sorting")
                                                                        : nlohmann::json::object());
    if (!settings) return settings.error();
    return SortingConfig{*poses, *settings};
}

Result<SortingConfig> load_sorting_config(const std::filesystem::path& file, const arm::ArmConfig& arm) {
    auto text = read_text(file);
    if (!text) return text.error();
    const auto document = nlohmann::json::parse(*text, nullptr, false);
    if (document.is_discarded()) return make_error("config_syntax", file.string() + " is not valid JSON");
    return parse_sorting_config(document, arm);
}

Status save_sorting_config(const std::filesystem::path& file, const SortingConfig& config) {
    auto text = read_text(file);
    if (!text) return text.error();
    auto with_poses = replace_section(*text, "poses", poses_to_json(config.poses));
    if (!with_poses) return with_poses.error();
    auto with_both = replace_section(*with_poses, "sorting", sorting_settings_to_json(config.settings));
    if (!with_both) return with_both.error();
    return write_atomically(file, *with_both);
}

}  // namespace armd::sorting

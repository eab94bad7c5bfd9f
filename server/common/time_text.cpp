#include "common/time_text.hpp"

#include <cstdio>
#include <ctime>

namespace armd {

using namespace std::chrono;

std::string iso_text(UtcTime t) {
    const auto seconds = floor<std::chrono::seconds>(t);
    const auto millis = duration_cast<milliseconds>(t - seconds).count();
    const std::time_t tt = seconds.time_since_epoch().count();
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", tm.tm_year + 1900, tm.tm_mon + 1,
                  tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<long long>(millis));
    return buffer;
}

std::optional<UtcTime> parse_iso(std::string_view text) {
    const std::string s(text);
    std::tm tm{};
    double second = 0;
    char zone = 0;
    int used = 0;
    if (std::sscanf(s.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                    &tm.tm_min, &second, &zone, &used) != 7 ||
        zone != 'Z' || static_cast<std::size_t>(used) != s.size() || second < 0 || second >= 61) {
        return std::nullopt;
    }
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    tm.tm_sec = 0;
    const std::time_t base = timegm(&tm);
    if (base == -1) return std::nullopt;
    return UtcTime(microseconds(static_cast<long long>(base) * 1'000'000 +
                                         static_cast<long long>(second * 1e6 + 0.5)));
}

}  // namespace armd

#include "views/time_format.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace gnomon::views {

std::optional<std::int64_t> parse_utc_seconds(const std::string& text) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
  char z = 0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c%n", &y, &mo, &d, &h, &mi, &s, &z,
                  &consumed) != 7 ||
      z != 'Z' || static_cast<std::size_t>(consumed) != text.size() || text.size() != 20) {
    return std::nullopt;
  }
  using namespace std::chrono;
  const year_month_day ymd{year{y}, month{static_cast<unsigned>(mo)},
                           day{static_cast<unsigned>(d)}};
  if (!ymd.ok() || h > 23 || mi > 59 || s > 59) return std::nullopt;
  const auto days = sys_days{ymd}.time_since_epoch().count();
  return static_cast<std::int64_t>(days) * 86400 + std::int64_t{h} * 3600 + std::int64_t{mi} * 60 +
         s;
}

std::string utc_iso8601(std::int64_t epoch_unix_s, double offset_s) {
  using namespace std::chrono;
  const auto total_ms =
      static_cast<std::int64_t>(std::llround(offset_s * 1000.0)) + epoch_unix_s * 1000;
  const std::int64_t ms_in_day = 86400000;
  std::int64_t days = total_ms / ms_in_day;
  std::int64_t rem = total_ms % ms_in_day;
  if (rem < 0) {
    rem += ms_in_day;
    --days;
  }
  const year_month_day ymd{sys_days{std::chrono::days{days}}};
  return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}.{:03d}Z", int(ymd.year()),
                     unsigned(ymd.month()), unsigned(ymd.day()), rem / 3600000, rem / 60000 % 60,
                     rem / 1000 % 60, rem % 1000);
}

}  // namespace gnomon::views

#include "machine_info.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "version.hpp"

namespace sphwall::bench {

namespace {

std::string first_line_with(const char* path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      const auto colon = line.find(':');
      std::string value = colon == std::string::npos ? line : line.substr(colon + 1);
      const auto start = value.find_first_not_of(" \t\"=");
      const auto end = value.find_last_not_of(" \t\"");
      return start == std::string::npos ? "" : value.substr(start, end - start + 1);
    }
  }
  return "unknown";
}

std::string os_name() {
  std::ifstream in("/etc/os-release");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      std::string v = line.substr(12);
      if (!v.empty() && v.front() == '"') v = v.substr(1, v.size() - 2);
      return v;
    }
  }
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double one_minute = -1.0;
  in >> one_minute;
  return one_minute;
}

}  // namespace

nlohmann::json machine_info() {
  utsname u{};
  uname(&u);
  return {{"date", utc_now()},
          {"cpu", first_line_with("/proc/cpuinfo", "model name")},
          {"architecture", u.machine},
          {"logical_cores", std::thread::hardware_concurrency()},
          {"os", os_name()},
          {"kernel", u.release},
          {"compiler", std::string("g++ ") + __VERSION__},
#ifdef NDEBUG
          {"build", "Release (NDEBUG)"},
#else
          {"build", "assertions on"},
#endif
          {"sphwall_version", kVersion},
          {"git_sha", kGitSha},
          // Other work on the machine makes the figures slower: the one-minute load average
          // when the benchmark started says how quiet it was.
          {"load_average_at_start", load_average()}};
}

}  // namespace sphwall::bench

// Headless Chromium driven over its DevTools protocol on a pipe (--remote-debugging-pipe: the
// browser reads commands on its file descriptor 3 and writes replies and events on 4, each a
// JSON message ended by a NUL byte). Unlike --dump-dom, the page then runs in real time for
// as long as a script needs, and the test waits for exactly what it asked. (With --dump-dom's
// --virtual-time-budget, a 1600×900 VP9 movie loads, readyState 4, but its currentTime stays
// at 0 after play(), while a 320×180 one advances with the virtual clock.)
#pragma once

#include <sys/types.h>

#include <deque>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sphwall::testing {

class DevtoolsBrowser {
 public:
  // Starts `chromium` with a fresh profile in `profile`; started() tells whether it runs.
  explicit DevtoolsBrowser(const std::filesystem::path& profile);
  ~DevtoolsBrowser();  // closes the browser (Browser.close), killing it after 10 s
  DevtoolsBrowser(const DevtoolsBrowser&) = delete;
  DevtoolsBrowser& operator=(const DevtoolsBrowser&) = delete;

  bool started() const { return child_ > 0; }

  // Sends `method` (to the page session `session`, or to the browser when empty) and returns
  // its "result", or its "error" as {"error": ...}; nullopt when no reply came in `seconds`.
  std::optional<nlohmann::json> call(const std::string& method, const nlohmann::json& params,
                                     const std::string& session = "", double seconds = 60.0);

  // Waits for the event `method` of `session`; false when none came in `seconds`.
  bool wait_for_event(const std::string& method, const std::string& session, double seconds);

 private:
  // The next message, waiting at most until `deadline` (steady clock, s); nullopt at the end.
  std::optional<nlohmann::json> next_message(double deadline);

  pid_t child_ = -1;
  int to_browser_ = -1;
  int from_browser_ = -1;
  int next_id_ = 1;
  std::string buffer_;
  std::deque<nlohmann::json> events_;
};

}  // namespace sphwall::testing

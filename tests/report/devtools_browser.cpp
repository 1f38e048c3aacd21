#include "devtools_browser.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

namespace sphwall::testing {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

DevtoolsBrowser::DevtoolsBrowser(const std::filesystem::path& profile) {
  int commands[2], replies[2];
  if (::pipe(commands) != 0) return;
  if (::pipe(replies) != 0) {
    ::close(commands[0]);
    ::close(commands[1]);
    return;
  }
  const std::string profile_flag = "--user-data-dir=" + profile.string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: the pipe ends on descriptors 3 and 4 (by way of free ones above them, so that
    // neither dup2 overwrites the other), output silenced, then the browser.
    const int in = ::fcntl(commands[0], F_DUPFD, 10);
    const int out = ::fcntl(replies[1], F_DUPFD, 10);
    ::dup2(in, 3);
    ::dup2(out, 4);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    for (int fd = 5; fd < 64; ++fd) ::close(fd);
    std::vector<std::string> args{"chromium",
                                  "--headless",
                                  "--no-sandbox",
                                  "--disable-gpu",
                                  "--remote-debugging-pipe",
                                  "--no-first-run",
                                  "--disable-background-networking",
                                  "--disable-component-update",
                                  "--disable-sync",
                                  "--disable-extensions",
                                  "--autoplay-policy=no-user-gesture-required",
                                  profile_flag,
                                  "about:blank"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp("chromium", argv.data());
    ::_exit(127);
  }
  ::close(commands[0]);
  ::close(replies[1]);
  if (pid < 0) {
    ::close(commands[1]);
    ::close(replies[0]);
    return;
  }
  child_ = pid;
  to_browser_ = commands[1];
  from_browser_ = replies[0];
  ::signal(SIGPIPE, SIG_IGN);  // a browser that died makes writes fail, not the test
}

DevtoolsBrowser::~DevtoolsBrowser() {
  if (child_ <= 0) return;
  call("Browser.close", nlohmann::json::object(), "", 5.0);
  ::close(to_browser_);
  const double deadline = now_seconds() + 10.0;
  int status = 0;
  while (::waitpid(child_, &status, WNOHANG) == 0) {
    if (now_seconds() > deadline) {
      ::kill(child_, SIGKILL);
      ::waitpid(child_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::close(from_browser_);
}

std::optional<nlohmann::json> DevtoolsBrowser::next_message(double deadline) {
  for (;;) {
    const std::size_t end = buffer_.find('\0');
    if (end != std::string::npos) {
      auto message = nlohmann::json::parse(buffer_.substr(0, end), nullptr, false);
      buffer_.erase(0, end + 1);
      if (!message.is_discarded()) return message;
      continue;
    }
    const double left = deadline - now_seconds();
    if (left <= 0.0) return std::nullopt;
    pollfd ready{from_browser_, POLLIN, 0};
    if (::poll(&ready, 1, static_cast<int>(left * 1000.0) + 1) <= 0) continue;
    char chunk[65536];
    const ssize_t got = ::read(from_browser_, chunk, sizeof chunk);
    if (got <= 0) return std::nullopt;  // the browser closed its end
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

std::optional<nlohmann::json> DevtoolsBrowser::call(const std::string& method,
                                                    const nlohmann::json& params,
                                                    const std::string& session, double seconds) {
  if (child_ <= 0) return std::nullopt;
  const int id = next_id_++;
  nlohmann::json command{{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) command["sessionId"] = session;
  const std::string text = command.dump() + '\0';
  if (::write(to_browser_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    return std::nullopt;
  }
  const double deadline = now_seconds() + seconds;
  while (auto message = next_message(deadline)) {
    if (message->contains("id") && (*message)["id"] == id) {
      if (message->contains("error")) return nlohmann::json{{"error", (*message)["error"]}};
      return (*message)["result"];
    }
    if (message->contains("method")) events_.push_back(std::move(*message));
  }
  return std::nullopt;
}

bool DevtoolsBrowser::wait_for_event(const std::string& method, const std::string& session,
                                     double seconds) {
  const auto matches = [&](const nlohmann::json& m) {
    return m.value("method", "") == method && m.value("sessionId", "") == session;
  };
  for (auto it = events_.begin(); it != events_.end(); ++it) {
    if (matches(*it)) {
      events_.erase(it);
      return true;
    }
  }
  const double deadline = now_seconds() + seconds;
  while (auto message = next_message(deadline)) {
    if (matches(*message)) return true;
    if (message->contains("method")) events_.push_back(std::move(*message));
  }
  return false;
}

}  // namespace sphwall::testing

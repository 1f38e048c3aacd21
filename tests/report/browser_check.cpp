#include "browser_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "devtools_browser.hpp"
#include "report_checks.hpp"

namespace sphwall::testing {

namespace fs = std::filesystem;

namespace {

// Records failed loads (capturing 'error' events reach <img> and <link> failures), script
// errors and console.error/warn calls; after 'load', writes them and the images that did not
// decode into <pre id="sphwall-probe"> as JSON.
constexpr const char* kProbe = R"(<script>
(function () {
  var found = {errors: [], broken_images: [], images: 0, links: []};
  window.addEventListener('error', function (e) {
    var t = e.target;
    found.errors.push(t && t !== window ? 'failed to load ' + t.tagName + ' ' + (t.src || t.href)
                                        : 'script error: ' + e.message);
  }, true);
  ['error', 'warn'].forEach(function (level) {
    var original = console[level];
    console[level] = function () {
      found.errors.push('console.' + level + ': ' + Array.prototype.join.call(arguments, ' '));
      original.apply(console, arguments);
    };
  });
  window.addEventListener('load', function () {
    var images = document.querySelectorAll('img');
    found.images = images.length;
    images.forEach(function (i) {
      if (!i.complete || i.naturalWidth === 0) found.broken_images.push(i.getAttribute('src'));
    });
    document.querySelectorAll('a[href]').forEach(function (a) { found.links.push(a.getAttribute('href')); });
    var pre = document.createElement('pre');
    pre.id = 'sphwall-probe';
    pre.textContent = JSON.stringify(found);
    document.body.appendChild(pre);
  });
})();
</script>)";

// The movie probe, evaluated in the loaded page (a promise of a JSON string): takes the first
// <video> (its src replaced by SOURCE when that is not empty) and reloads it with its listeners
// in place; once it has current data (readyState >= 2) records readyState and duration and
// plays it muted; "played" as soon as currentTime is a quarter of a second past where play()
// left it,
// "error" on a media error, "stalled" when neither happened in 20 s (real time).
constexpr const char* kMovieProbe = R"(new Promise(function (resolve) {
  var found = {outcome: 'no video', error_code: 0, ready_state: 0, duration: 0,
               start_time: 0, later_time: 0};
  function report(outcome) { found.outcome = outcome; resolve(JSON.stringify(found)); }
  var video = document.querySelector('video');
  if (!video) { report('no video'); return; }
  var source = SOURCE;
  if (source) video.setAttribute('src', source);
  video.muted = true;
  var begun = Date.now();
  video.addEventListener('error', function () {
    found.error_code = video.error ? video.error.code : -1;
    report('error');
  });
  video.addEventListener('loadeddata', function () {
    found.ready_state = video.readyState;
    found.duration = video.duration;
    video.play().then(function () {
      found.start_time = video.currentTime;
      (function watch() {
        found.later_time = video.currentTime;
        if (found.later_time >= found.start_time + 0.25) report('played');
        else if (Date.now() - begun > 20000) report('stalled');
        else setTimeout(watch, 50);
      })();
    }, function (e) { report('play() refused: ' + e); });
  });
  setTimeout(function () { found.ready_state = video.readyState; report('stalled'); }, 30000);
  video.load();
}))";

struct Output {
  int status;
  std::string text;
};

Output run(const std::string& command) {
  Output out{-1, {}};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out.text += buffer;
  out.status = pclose(pipe);
  return out;
}

std::string chromium_command(const fs::path& profile) {
  // A fresh profile and no network, sync, updates or first-run UI: the page alone.
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
         "--no-first-run --disable-background-networking --disable-component-update "
         "--disable-sync --disable-extensions --allow-file-access-from-files --user-data-dir='" +
         profile.string() + "' ";
}

std::string unescape_html_text(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities{
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

}  // namespace

BrowserResult load_in_chromium(const fs::path& report, const fs::path& screenshot) {
  BrowserResult result;
  if (run("command -v chromium >/dev/null 2>&1").status != 0) {
    result.failure = "chromium is not installed (scripts/setup.sh installs it)";
    return result;
  }
  const fs::path folder = fs::absolute(report).parent_path();
  const fs::path probe = folder / "_browser_probe.html";
  std::string html = read_text(report);
  const std::size_t head = html.find("<head>");
  if (head == std::string::npos) {
    result.failure = "the report has no <head>";
    return result;
  }
  html.insert(head + 6, kProbe);
  std::ofstream(probe) << html;
  // A profile of its own per screenshot: tests that load reports run in parallel, and a
  // shared profile folder removed by one while the other's Chromium uses it crashes it.
  const fs::path profile =
      screenshot.parent_path() / (screenshot.stem().string() + "-chromium-profile");
  fs::remove_all(profile);
  const Output dom = run(chromium_command(profile) + "--dump-dom --virtual-time-budget=10000 'file://" +
                         probe.string() + "' 2>/dev/null");
  fs::remove(probe);
  const std::regex pre("<pre id=\"sphwall-probe\">([\\s\\S]*?)</pre>");
  std::smatch m;
  if (!std::regex_search(dom.text, m, pre)) {
    result.failure = "the probe did not report (chromium exit status " +
                     std::to_string(dom.status) + ")";
    return result;
  }
  const auto found = nlohmann::json::parse(unescape_html_text(m[1].str()));
  result.errors = found["errors"].get<std::vector<std::string>>();
  result.broken_images = found["broken_images"].get<std::vector<std::string>>();
  result.images = found["images"].get<int>();
  result.links = found["links"].get<std::vector<std::string>>();

  fs::remove_all(profile);
  fs::create_directories(screenshot.parent_path());
  const Output shot = run(chromium_command(profile) + "--enable-logging=stderr --v=1 "
                          "--hide-scrollbars --window-size=1280,6000 --screenshot='" +
                          screenshot.string() + "' 'file://" + fs::absolute(report).string() +
                          "' 2>&1");
  std::istringstream lines(shot.text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") != std::string::npos) result.console.push_back(line);
  }
  fs::remove_all(profile);
  result.ran = fs::exists(screenshot);
  if (!result.ran) result.failure = "no screenshot was written";
  return result;
}

MoviePlayback play_movie_in_chromium(const fs::path& report, const fs::path& profile,
                                     const std::string& source) {
  MoviePlayback result;
  if (run("command -v chromium >/dev/null 2>&1").status != 0) {
    result.failure = "chromium is not installed (scripts/setup.sh installs it)";
    return result;
  }
  fs::remove_all(profile);
  std::optional<nlohmann::json> value;
  {
    DevtoolsBrowser browser(profile);
    if (!browser.started()) {
      result.failure = "chromium did not start";
      return result;
    }
    // A page of its own, attached to, loaded; then the probe, awaited (a loaded 2-core
    // machine may take seconds to start the browser: the limits are generous).
    const auto target = browser.call("Target.createTarget", {{"url", "about:blank"}});
    if (!target || !target->contains("targetId")) {
      result.failure = "no page: " + (target ? target->dump() : std::string("no reply"));
      return result;
    }
    const auto attached = browser.call("Target.attachToTarget",
                                       {{"targetId", (*target)["targetId"]}, {"flatten", true}});
    if (!attached || !attached->contains("sessionId")) {
      result.failure = "cannot attach to the page";
      return result;
    }
    const std::string session = (*attached)["sessionId"];
    browser.call("Page.enable", nlohmann::json::object(), session);
    browser.call("Page.navigate", {{"url", "file://" + fs::absolute(report).string()}}, session);
    if (!browser.wait_for_event("Page.loadEventFired", session, 60.0)) {
      result.failure = "the report did not load in 60 s";
      return result;
    }
    std::string probe = kMovieProbe;
    probe.replace(probe.find("SOURCE"), 6, nlohmann::json(source).dump());
    value = browser.call("Runtime.evaluate",
                         {{"expression", probe}, {"awaitPromise", true}, {"returnByValue", true}},
                         session, 60.0);
  }
  fs::remove_all(profile);
  if (!value || !value->contains("result") || !(*value)["result"].contains("value")) {
    result.failure = "the movie probe did not report: " + (value ? value->dump() : "no reply");
    return result;
  }
  const auto found = nlohmann::json::parse((*value)["result"]["value"].get<std::string>());
  result.ran = true;
  result.outcome = found["outcome"].get<std::string>();
  result.error_code = found["error_code"].get<int>();
  result.ready_state = found["ready_state"].get<int>();
  result.duration = found["duration"].is_number() ? found["duration"].get<double>() : 0.0;
  result.start_time = found["start_time"].get<double>();
  result.later_time = found["later_time"].get<double>();
  return result;
}

void expect_clean_load(const BrowserResult& result, const fs::path& folder) {
  ASSERT_TRUE(result.ran) << result.failure;
  for (const auto& e : result.errors) ADD_FAILURE() << e;
  for (const auto& c : result.console) ADD_FAILURE() << "console: " << c;
  for (const auto& b : result.broken_images) ADD_FAILURE() << "image did not load: " << b;
  for (const auto& l : result.links) EXPECT_TRUE(fs::exists(folder / l)) << "link: " << l;
}

}  // namespace sphwall::testing

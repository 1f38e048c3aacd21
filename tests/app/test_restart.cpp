// Checkpoint and restart, and determinism: a run killed mid-way (SIGKILL) and resumed, a run
// stopped by SIGTERM and resumed, and runs on 1 and 2 threads all give bit-identical output to
// one uninterrupted run. The scene is the rigid wall on sand (wall effect state, contact springs,
// Drucker–Prager soil), coarse so that each run takes a few seconds.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "contract/run_folder.hpp"
#include "run_command.hpp"
#include "run_folder_compare.hpp"
#include "summary_file.hpp"

namespace sphwall {
namespace {

namespace keys = contract::summary;
namespace fs = std::filesystem;
using testing::run_sphwall;

const std::string kSets =
    " --quiet --set sph.dx=0.1 --set time.end=1.5 --set time.checkpoint_interval=0.05";

std::string scene() {
  return (testing::source_dir() / "cases" / "verification" / "wall_earth_pressure.toml").string();
}

// The run every other is compared with. Each test runs in its own process, so it is made once
// per build of the executable (stamped with its modification time) and shared through the
// scratch folder. Tests run in parallel: the first to need it makes it while holding a lock on
// the folder beside it, and the others wait for the lock, so none replaces the reference while
// another reads it (under a temporary name and renamed, so a test killed while making it
// leaves no half reference).
fs::path reference_run() {
  const fs::path parent = fs::path(SPHWALL_TEST_OUTPUT_DIR) / "restart";
  const fs::path dir = parent / "reference";
  fs::create_directories(parent);
  const int lock = open((parent / "reference.lock").c_str(), O_CREAT | O_RDWR, 0644);
  EXPECT_GE(lock, 0) << "cannot open the reference's lock file";
  if (lock >= 0) flock(lock, LOCK_EX);
  const std::string stamp =
      std::to_string(fs::last_write_time(SPHWALL_EXECUTABLE).time_since_epoch().count());
  if (testing::file_bytes(dir / "stamp") != stamp) {
    const fs::path tmp =
        testing::scratch_dir("restart/reference.tmp-" + std::to_string(getpid()));
    const auto r = run_sphwall("run " + scene() + " -o " + tmp.string() + kSets + " --threads 1");
    EXPECT_EQ(r.exit_code, contract::kOk) << r.output;
    std::ofstream(tmp / "stamp") << stamp;
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::rename(tmp, dir, ec);
    EXPECT_FALSE(ec) << "cannot put the reference run in place: " << ec.message();
  }
  if (lock >= 0) close(lock);  // releases the lock
  return dir;
}

pid_t start_run(const fs::path& out) {
  const std::string command = "exec " + std::string(SPHWALL_EXECUTABLE) + " run " + scene() +
                              " -o " + out.string() + kSets + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Simulated time of the last row in series.csv (flushed with each frame), or −1.
double last_series_time(const fs::path& out) {
  std::ifstream in(out / contract::kSeriesCsv);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  try {
    return std::stod(last.substr(0, last.find(',')));
  } catch (...) {
    return -1.0;
  }
}

// Starts a run, waits until it has passed `time` (after the wall's release at 0.4 s), sends
// `signal` and returns the wait status.
int interrupt_run(const fs::path& out, double time, int signal) {
  const pid_t pid = start_run(out);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;  // ended on its own: too fast
    if (last_series_time(out) >= time) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, signal);
  waitpid(pid, &status, 0);
  return status;
}

TEST(Restart, KilledMidwayAndResumedIsBitIdentical) {
  const fs::path reference = reference_run();
  const fs::path out = testing::scratch_dir("restart/killed");
  const int status = interrupt_run(out, 0.6, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the run ended before it could be killed";
  EXPECT_FALSE(fs::exists(out / contract::kSummary));
  ASSERT_TRUE(fs::exists(out / contract::kCheckpoint));

  const auto resumed = run_sphwall("run --resume " + out.string() + " --quiet");
  ASSERT_EQ(resumed.exit_code, contract::kOk) << resumed.output;
  const auto summary = testing::read_summary(out);
  EXPECT_GT(summary["resumed_from"]["time"].get<double>(), 0.4);  // after the wall's release
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(contract::kTemporaryMarker), std::string::npos)
        << e.path();
  }
  testing::expect_identical_runs(reference, out);
}

TEST(Restart, SigtermWritesACheckpointAndStopsCleanly) {
  const fs::path reference = reference_run();
  const fs::path out = testing::scratch_dir("restart/sigterm");
  const int status = interrupt_run(out, 0.5, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << "SIGTERM must end the run through its own exit";
  EXPECT_EQ(WEXITSTATUS(status), contract::signal_exit_code(SIGTERM));
  const auto stopped = testing::read_summary(out);
  EXPECT_EQ(stopped[keys::kStatus], keys::status::kInterrupted);
  EXPECT_EQ(stopped["signal"], SIGTERM);
  EXPECT_LT(stopped[keys::kSimulatedTime].get<double>(), 1.5);

  const auto resumed = run_sphwall("run --resume " + out.string() + " --quiet --threads 2");
  ASSERT_EQ(resumed.exit_code, contract::kOk) << resumed.output;
  EXPECT_NEAR(testing::read_summary(out)["resumed_from"]["time"].get<double>(),
              stopped[keys::kSimulatedTime].get<double>(), 1e-12);
  testing::expect_identical_runs(reference, out);
}

// Ctrl-C does the same as SIGTERM, with its own exit status.
TEST(Restart, SigintStopsWithStatus130) {
  const fs::path out = testing::scratch_dir("restart/sigint");
  const int status = interrupt_run(out, 0.3, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), contract::signal_exit_code(SIGINT));
  EXPECT_EQ(testing::read_summary(out)[keys::kStatus], keys::status::kInterrupted);
  EXPECT_TRUE(fs::exists(out / contract::kCheckpoint));
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  const fs::path reference = reference_run();
  const fs::path out = testing::scratch_dir("restart/two_threads");
  const auto r = run_sphwall("run " + scene() + " -o " + out.string() + kSets + " --threads 2");
  ASSERT_EQ(r.exit_code, contract::kOk) << r.output;
  EXPECT_EQ(testing::read_summary(out)[keys::kThreads], 2);
  testing::expect_identical_runs(reference, out);
}

// The comparison itself can fail: another friction gives other frames and series.
TEST(Determinism, TheComparisonSeesADifferentRun) {
  const fs::path reference = reference_run();
  const fs::path out = testing::scratch_dir("restart/other");
  const auto r = run_sphwall("run " + scene() + " -o " + out.string() + kSets +
                             " --set walls.retaining.base_friction=0.14");
  ASSERT_EQ(r.exit_code, contract::kOk) << r.output;
  EXPECT_NE(testing::file_bytes(reference / contract::vtu_frame(10)),
            testing::file_bytes(out / contract::vtu_frame(10)));
  const std::string wall_dx = contract::wall_columns(0).dx;
  EXPECT_NE(testing::series_dataset(reference / contract::kSeriesHdf5, wall_dx),
            testing::series_dataset(out / contract::kSeriesHdf5, wall_dx));
}

// --resume refuses, with exit 2 and the file named, whatever it cannot continue from.
class ResumeRefusal : public ::testing::Test {
 protected:
  fs::path copy_of_reference(const std::string& name) {
    const fs::path out = testing::scratch_dir("restart/refuse_" + name);
    fs::copy(reference_run(), out, fs::copy_options::recursive);
    return out;
  }
  void expect_refused(const fs::path& out, const std::string& file, const std::string& text) {
    const auto before = testing::file_bytes(out / contract::kSummary);
    const auto r = run_sphwall("run --resume " + out.string() + " --quiet");
    EXPECT_EQ(r.exit_code, contract::kBadInput) << r.output;
    EXPECT_NE(r.output.find((out / file).string() + ":1:1: error: "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
    EXPECT_EQ(testing::file_bytes(out / contract::kSummary), before) << "nothing may be rewritten";
  }
};

TEST_F(ResumeRefusal, MissingCheckpoint) {
  const fs::path out = copy_of_reference("missing");
  fs::remove(out / contract::kCheckpoint);
  expect_refused(out, contract::kCheckpoint, "missing");
}

TEST_F(ResumeRefusal, HalfWrittenCheckpoint) {
  const fs::path out = copy_of_reference("half_written");
  const auto bytes = testing::file_bytes(out / contract::kCheckpoint);
  std::ofstream(out / contract::kCheckpoint, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  expect_refused(out, contract::kCheckpoint, "half-written");
}

TEST_F(ResumeRefusal, CheckpointOfAnotherScene) {
  const fs::path out = copy_of_reference("other_scene");
  const fs::path other = testing::scratch_dir("restart/refuse_other_source");
  ASSERT_EQ(run_sphwall("run " +
                        (testing::source_dir() / "tests" / "scenes" / "tiny_block.toml").string() +
                        " -o " + other.string() + " --quiet")
                .exit_code,
            contract::kOk);
  fs::copy_file(other / contract::kCheckpoint, out / contract::kCheckpoint,
                fs::copy_options::overwrite_existing);
  expect_refused(out, contract::kCheckpoint, "another scene");
}

TEST_F(ResumeRefusal, EditedResolvedScene) {
  const fs::path out = copy_of_reference("edited");
  std::ofstream(out / contract::kResolvedScene, std::ios::app) << "# edited\n";
  expect_refused(out, contract::kCheckpoint, "was edited");
}

// The design's form `run SCENE -o OUT --resume`: the scene (with its --set) must be the run's.
TEST_F(ResumeRefusal, AnotherSceneFile) {
  const fs::path out = copy_of_reference("another_scene_file");
  const fs::path tiny = testing::source_dir() / "tests" / "scenes" / "tiny_block.toml";
  const auto r = run_sphwall("run " + tiny.string() + " -o " + out.string() + " --resume --quiet");
  EXPECT_EQ(r.exit_code, contract::kBadInput) << r.output;
  EXPECT_NE(r.output.find(tiny.string() + ":1:1: error: differs from the scene of the run"),
            std::string::npos)
      << r.output;
}

TEST_F(ResumeRefusal, SameSceneFileAndSetsAreAccepted) {
  const fs::path out = copy_of_reference("same_scene_file");
  const auto r = run_sphwall("run " + scene() + " -o " + out.string() + kSets + " --resume");
  EXPECT_EQ(r.exit_code, contract::kOk) << r.output;
  const auto other = run_sphwall("run " + scene() + " -o " + out.string() + kSets +
                                 " --set time.cfl=0.1 --resume");
  EXPECT_EQ(other.exit_code, contract::kBadInput) << other.output;
}

TEST_F(ResumeRefusal, SetWithoutSceneFile) {
  const fs::path out = copy_of_reference("set_alone");
  const auto r = run_sphwall("run --resume " + out.string() + " --set time.end=3");
  EXPECT_EQ(r.exit_code, contract::kBadInput) << r.output;
  EXPECT_NE(r.output.find("give no --set with --resume"), std::string::npos) << r.output;
}

// A strength-reduction trial (docs/method.md §24) killed after the reduction began and resumed
// gives the run it would have given uninterrupted: the monitored particles' positions at t_r,
// their displacement and the reduced strength (a function of time) all carry over.
TEST(Restart, AStrengthReductionTrialResumesBitIdentical) {
  const std::string trial =
      (testing::source_dir() / "cases" / "fos" / "vertical_cut.toml").string() +
      " --quiet --threads 1 --set time.end=3.0 --set fos.reduce_time=1.0 --set fos.ramp_time=1.0"
      " --set fos.window=0.5 --set fos.factor=1.6 --set time.checkpoint_interval=0.1"
      " --set time.output_interval=0.5";
  const fs::path reference = testing::scratch_dir("restart/fos_reference");
  const auto r = run_sphwall("run " + trial + " -o " + reference.string());
  ASSERT_EQ(r.exit_code, contract::kOk) << r.output;

  const fs::path out = testing::scratch_dir("restart/fos_killed");
  const std::string command = "exec " + std::string(SPHWALL_EXECUTABLE) + " run " + trial +
                              " -o " + out.string() + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && waitpid(pid, &status, WNOHANG) != pid) {
    if (last_series_time(out) >= 1.5) break;  // mid-ramp: F(1.5 s) = 1.3
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the trial ended before it could be killed";
  const auto resumed = run_sphwall("run --resume " + out.string() + " --quiet --threads 1");
  ASSERT_EQ(resumed.exit_code, contract::kOk) << resumed.output;
  EXPECT_GT(testing::read_summary(out)["resumed_from"]["time"].get<double>(), 1.0);  // after t_r
  testing::expect_identical_runs(reference, out);
}

}  // namespace
}  // namespace sphwall

// One run per output folder (a second is refused, naming the holder), and
// signals that end a run through RunInterrupted rather than mid-write.

#include "runner/run/output_lock.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "runner/run/interrupt.h"
#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

TEST(OutputLockTest, ASecondHolderIsRefusedWithThePidAndTheFolderIsFreedAfter) {
  const std::string dir = ::testing::TempDir() + "/output_lock_test";
  auto first = std::make_unique<OutputLock>(dir);
  try {
    OutputLock second(dir);
    FAIL() << "the folder was locked twice";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "output folder " + dir + " is in use by another run (pid " +
                                         std::to_string(::getpid()) +
                                         "): wait for it to finish or choose another --out");
  }
  first.reset();
  EXPECT_NO_THROW(OutputLock again(dir));
  EXPECT_TRUE(std::filesystem::exists(dir));
}

TEST(OutputLockTest, ARunIntoAFolderInUseIsRefusedAndDeletesNothing) {
  const std::string dir = ::testing::TempDir() + "/output_in_use";
  std::filesystem::create_directories(dir);
  const std::string report = dir + "/report.json";
  {
    std::FILE* f = std::fopen(report.c_str(), "w");
    std::fputs("{}\n", f);
    std::fclose(f);
  }
  const OutputLock held(dir);  // this process plays the other run
  const testing::CommandResult r = testing::RunCli(
      "run --no-render " + std::string(TESTBED_SCENARIOS_DIR) + "/smoke_panda.yaml --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is in use by another run (pid " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(report)) << "the other run's report was deleted";
}

TEST(InterruptTest, ASignalBecomesRunInterruptedAtTheNextCheck) {
  // In a child process: the flag would otherwise stop every later test.
  EXPECT_EXIT(
      {
        InstallInterruptHandlers();
        ThrowIfInterrupted();  // nothing yet
        std::raise(SIGTERM);   // handled: the process lives on
        try {
          ThrowIfInterrupted();
        } catch (const RunInterrupted& e) {
          std::exit(e.signal() == SIGTERM && InterruptSignal() == SIGTERM ? 0 : 1);
        }
        std::exit(2);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace testbed::runner

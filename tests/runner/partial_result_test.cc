// partial.json as `testbed merge` reads it: what a hand-edited or damaged
// file may hold is refused with the file's name before anything is sized
// from it (found by the partial fuzzer: a shard count of 2^31 - 1 asked for
// 16 GB, a negative one threw a length_error, a point of 2^31 - 1 overflowed
// the job number).

#include "runner/run/partial_result.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

std::string Seed() {
  std::ifstream in(std::string(TESTBED_SCENARIOS_DIR) +
                   "/../tests/fuzz/seeds/partial/one_shard.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class PartialResultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("testbed_partial_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The message ReadPartial (then MergePartials) gives for `text`.
  std::string Refusal(const std::string& text) {
    std::ofstream(dir_ / "partial.json") << text;
    try {
      Partial p = ReadPartial(dir_.string());
      p.request.file = std::string(TESTBED_SCENARIOS_DIR) + "/smoke_panda.yaml";
      // The seed's "*": the study's own fingerprint (it holds absolute paths).
      if (p.fingerprint == "*") p.fingerprint = StudyFingerprint(PlanStudy(p.request));
      Study study;
      MergePartials({p}, &study);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST_F(PartialResultTest, TheSeedMerges) { EXPECT_EQ(Refusal(Seed()), ""); }

TEST_F(PartialResultTest, AShardOutsideWhatShardWritesIsRefusedByTheReader) {
  for (const char* count : {"2147483647", "-1", "0", "1000000"}) {
    const std::string why =
        Refusal(Replace(Seed(), "\"count\": 1", std::string("\"count\": ") + count));
    EXPECT_NE(why.find("partial.json: shard 0/" + std::string(count) +
                       " is not one --shard writes (0 <= index < count <= 999999)"),
              std::string::npos)
        << why;
  }
  const std::string why = Refusal(Replace(Seed(), "\"index\": 0", "\"index\": 1"));
  EXPECT_NE(why.find("shard 1/1 is not one --shard writes"), std::string::npos) << why;
}

TEST_F(PartialResultTest, ATrialOutsideTheStudyIsRefusedWithoutOverflow) {
  for (const char* point : {"2147483647", "-2147483648", "1"}) {
    const std::string why =
        Refusal(Replace(Seed(), "\"point\": 0", std::string("\"point\": ") + point));
    EXPECT_NE(
        why.find("holds a trial that does not belong to its shard (point " + std::string(point)),
        std::string::npos)
        << why;
  }
}

TEST_F(PartialResultTest, IntegersAreReadCheckedNotConverted) {
  for (const auto& [from, to, key] :
       {std::tuple{"\"seed\": 1,", "\"seed\": 18446744073709551616,", "seed"},
        std::tuple{"\"trials\": 1,", "\"trials\": 2.5,", "trials"},
        std::tuple{"\"point\": 0", "\"point\": 2147483648", "point"},
        std::tuple{"\"trial\": 0", "\"trial\": -2147483649", "trial"}}) {
    const std::string why = Refusal(Replace(Seed(), from, to));
    EXPECT_NE(why.find("partial.json: not a readable partial result: expected \"" +
                       std::string(key) + "\" to be an integer in ["),
              std::string::npos)
        << why;
  }
}

TEST_F(PartialResultTest, ManyMissingShardsListTwentyReruns) {
  const std::string why = Refusal(Replace(Seed(), "\"count\": 1", "\"count\": 999999"));
  EXPECT_NE(why.find("merge: 999998 of 999999 shards did not finish: 1/999999, 2/999999"),
            std::string::npos)
      << why.substr(0, 300);
  EXPECT_NE(why.find("20/999999 and 999978 more"), std::string::npos) << why.substr(0, 2000);
  EXPECT_LT(why.size(), 20000u);
}

}  // namespace
}  // namespace testbed::runner

#include "runner/run/partial_result.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "runner/run/random_streams.h"

namespace testbed::runner {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kPartialFormat = 1;
// The most shards --shard takes (six digits, study_runner.cc's ParseShard).
constexpr int kMaxShardCount = 999999;
// Rerun commands a merge with missing shards prints; the rest are counted.
constexpr int kListedReruns = 20;

Json TablesJson(const std::vector<Table>& tables) {
  Json j = Json::array();
  for (const Table& t : tables)
    j.push_back({{"title", t.title}, {"columns", t.columns}, {"rows", t.rows}});
  return j;
}

Json ResultJson(const TrialResult& r) {
  Json j;
  j["point"] = r.point;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["metrics"] = Json::object();
  for (const auto& [name, value] : r.metrics) j["metrics"][name] = value;
  j["estimations"] = Json::object();
  for (const auto& [step, e] : r.estimations) {
    j["estimations"][step] = {
        {"errors", std::vector<double>(e.errors.data(), e.errors.data() + e.errors.size())},
        {"crlb_variances", std::vector<double>(e.crlb_variances.data(),
                                               e.crlb_variances.data() + e.crlb_variances.size())}};
  }
  j["ratios"] = Json::object();
  for (const auto& [name, s] : r.ratios) j["ratios"][name] = {s.numerator_ms, s.denominator_ms};
  j["tables"] = TablesJson(r.tables);
  j["mujoco_warnings"] = {{"count", r.mujoco_warning_count}, {"first", r.mujoco_warnings}};
  if (r.failed()) j["failure"] = {{"step", r.failed_step}, {"reason", r.failure}};
  return j;
}

// A field nlohmann would convert without a word: get<int>() of a float
// (undefined behaviour past the type's range) or of a number out of range
// (wrapped). The message names the key; ReadPartial adds the file.
class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class T>
T IntegerAt(const Json& j, const char* key) {
  const Json& v = j.at(key);
  bool fits = false;
  if (v.is_number_unsigned()) {
    fits = std::cmp_less_equal(v.get<std::uint64_t>(), std::numeric_limits<T>::max());
  } else if (v.is_number_integer()) {
    const std::int64_t x = v.get<std::int64_t>();
    fits = std::cmp_greater_equal(x, std::numeric_limits<T>::min()) &&
           std::cmp_less_equal(x, std::numeric_limits<T>::max());
  }
  if (!fits) {
    throw FieldError("expected \"" + std::string(key) + "\" to be an integer in [" +
                     std::to_string(std::numeric_limits<T>::min()) + ", " +
                     std::to_string(std::numeric_limits<T>::max()) + "], got " + v.dump());
  }
  return v.is_number_unsigned() ? static_cast<T>(v.get<std::uint64_t>())
                                : static_cast<T>(v.get<std::int64_t>());
}

Eigen::VectorXd ToVector(const Json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TrialResult ResultFromJson(const Json& j) {
  TrialResult r;
  r.point = IntegerAt<int>(j, "point");
  r.trial = IntegerAt<int>(j, "trial");
  r.seed = IntegerAt<std::uint64_t>(j, "seed");
  for (const auto& [name, value] : j.at("metrics").items()) r.metrics[name] = value.get<double>();
  for (const auto& [step, e] : j.at("estimations").items()) {
    r.estimations[step] = {ToVector(e.at("errors")), ToVector(e.at("crlb_variances"))};
  }
  for (const auto& [name, s] : j.at("ratios").items()) {
    r.ratios[name] = {s.at(0).get<double>(), s.at(1).get<double>()};
  }
  for (const Json& t : j.at("tables")) {
    r.tables.push_back({t.at("title").get<std::string>(),
                        t.at("columns").get<std::vector<std::string>>(),
                        t.at("rows").get<std::vector<std::vector<std::string>>>()});
  }
  r.mujoco_warning_count = IntegerAt<int>(j.at("mujoco_warnings"), "count");
  r.mujoco_warnings = j.at("mujoco_warnings").at("first").get<std::vector<std::string>>();
  if (j.contains("failure")) {
    r.failed_step = j.at("failure").at("step").get<std::string>();
    r.failure = j.at("failure").at("reason").get<std::string>();
  }
  return r;
}

std::string Describe(const Partial& p) {
  return p.path + " (scenario " + p.scenario + ", seed " + std::to_string(p.seed) + ", " +
         std::to_string(p.trials) + " trials, shard " + std::to_string(p.shard.index) + "/" +
         std::to_string(p.shard.count) + ")";
}

// Single-quotes `arg` for a POSIX shell unless it needs no quoting.
std::string ShellQuoted(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=/.,:@%") == std::string::npos;
  if (plain) return arg;
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Where shard `index` was expected: the unfinished folder named shard_<index>,
// else a sibling of the partials' folders when they follow that pattern, else
// a placeholder.
std::string ExpectedShardDir(int index, const std::vector<Partial>& partials,
                             const std::vector<std::string>& unfinished) {
  namespace fs = std::filesystem;
  const std::string name = "shard_" + std::to_string(index);
  for (const std::string& dir : unfinished) {
    if (fs::path(dir).lexically_normal().filename() == name ||
        fs::path(dir).lexically_normal().parent_path().filename() == name) {
      return dir;
    }
  }
  const fs::path first = fs::path(partials.front().path).parent_path();
  if (first.filename() == "shard_" + std::to_string(partials.front().shard.index)) {
    return (first.parent_path() / name).string();
  }
  return "DIR";
}

}  // namespace

std::string StudyFingerprint(const Study& study) {
  std::string text = std::string(TESTBED_VERSION) + "\n" + std::to_string(study.trials) + "\n";
  for (const StudyPoint& p : study.points) {
    text += std::to_string(p.seed) + "\n" + p.scenario.resolved_document;
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(StreamSeed(0, text)));
  return hex;
}

std::string PartialJson(const Study& study, const Shard& shard,
                        const std::vector<TrialResult>& results) {
  Json j;
  j["testbed_partial"] = kPartialFormat;
  j["scenario"] = study.base.name;
  j["seed"] = study.request.seed.value_or(study.base.seed);
  j["trials"] = study.trials;
  j["fingerprint"] = StudyFingerprint(study);
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  Json request;
  request["file"] = std::filesystem::absolute(study.request.file).lexically_normal().string();
  request["overrides"] = study.request.overrides;
  request["sweeps"] = study.request.sweeps;
  request["seed"] = study.request.seed ? Json(*study.request.seed) : Json(nullptr);
  request["trials"] = study.request.trials ? Json(*study.request.trials) : Json(nullptr);
  j["request"] = request;
  j["results"] = Json::array();
  for (const TrialResult& r : results) j["results"].push_back(ResultJson(r));
  return j.dump(1) + "\n";
}

bool HasPartial(const std::string& dir) {
  return std::filesystem::exists(std::filesystem::path(dir) / "partial.json");
}

std::string RerunCommand(const StudyRequest& request, const Shard& shard, const std::string& out) {
  std::string command = "testbed run " + ShellQuoted(request.file) + " --no-render --shard " +
                        std::to_string(shard.index) + "/" + std::to_string(shard.count);
  if (request.seed) command += " --seed " + std::to_string(*request.seed);
  if (request.trials) command += " --trials " + std::to_string(*request.trials);
  for (const std::string& o : request.overrides) command += " --set " + ShellQuoted(o);
  for (const std::string& s : request.sweeps) command += " --sweep " + ShellQuoted(s);
  return command + " --out " + ShellQuoted(out);
}

Partial ReadPartial(const std::string& dir) {
  Partial p;
  p.path = (std::filesystem::path(dir) / "partial.json").string();
  std::ifstream in(p.path);
  if (!in) throw std::invalid_argument(p.path + ": no partial result here (run --shard i/N first)");
  try {
    const Json j = Json::parse(in);
    if (IntegerAt<int>(j, "testbed_partial") != kPartialFormat) {
      throw std::invalid_argument(p.path + ": not a partial result of this testbed version");
    }
    p.scenario = j.at("scenario").get<std::string>();
    p.seed = IntegerAt<std::uint64_t>(j, "seed");
    p.trials = IntegerAt<int>(j, "trials");
    p.fingerprint = j.at("fingerprint").get<std::string>();
    p.shard = {IntegerAt<int>(j.at("shard"), "index"), IntegerAt<int>(j.at("shard"), "count")};
    if (p.shard.count < 1 || p.shard.count > kMaxShardCount || p.shard.index < 0 ||
        p.shard.index >= p.shard.count) {
      throw std::invalid_argument(p.path + ": shard " + std::to_string(p.shard.index) + "/" +
                                  std::to_string(p.shard.count) +
                                  " is not one --shard writes (0 <= index < count <= " +
                                  std::to_string(kMaxShardCount) + ")");
    }
    const Json& request = j.at("request");
    p.request.file = request.at("file").get<std::string>();
    p.request.overrides = request.at("overrides").get<std::vector<std::string>>();
    p.request.sweeps = request.at("sweeps").get<std::vector<std::string>>();
    if (!request.at("seed").is_null()) p.request.seed = IntegerAt<std::uint64_t>(request, "seed");
    if (!request.at("trials").is_null()) p.request.trials = IntegerAt<int>(request, "trials");
    for (const Json& r : j.at("results")) p.results.push_back(ResultFromJson(r));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(p.path + ": not a readable partial result: " + e.what());
  } catch (const FieldError& e) {
    throw std::invalid_argument(p.path + ": not a readable partial result: " + e.what());
  }
  return p;
}

std::vector<TrialResult> MergePartials(const std::vector<Partial>& partials, Study* study,
                                       const std::vector<std::string>& unfinished) {
  if (partials.empty()) {
    throw std::invalid_argument(unfinished.empty()
                                    ? std::string("merge: no partial results given")
                                    : unfinished.front() +
                                          ": no partial result here, nor in any other "
                                          "folder given (run --shard i/N first)");
  }
  const Partial& first = partials.front();
  std::vector<const Partial*> by_shard(static_cast<size_t>(first.shard.count), nullptr);
  for (const Partial& p : partials) {
    if (p.scenario != first.scenario || p.seed != first.seed || p.trials != first.trials ||
        p.shard.count != first.shard.count || p.fingerprint != first.fingerprint ||
        p.shard.index < 0 || p.shard.index >= p.shard.count) {
      throw std::invalid_argument("merge: " + Describe(p) + " is not a part of the same run as " +
                                  Describe(first) +
                                  " (every partial must come from one scenario, seed, trial "
                                  "count, sweep and shard count)");
    }
    const Partial*& slot = by_shard[static_cast<size_t>(p.shard.index)];
    if (slot != nullptr) {
      throw std::invalid_argument("merge: shard " + std::to_string(p.shard.index) +
                                  " is given twice: " + slot->path + " and " + p.path);
    }
    slot = &p;
  }
  std::string missing;
  std::string reruns;
  int missing_count = 0;
  for (size_t i = 0; i < by_shard.size(); ++i) {
    if (by_shard[i] != nullptr) continue;
    const Shard shard{static_cast<int>(i), first.shard.count};
    const std::string dir = ExpectedShardDir(shard.index, partials, unfinished);
    const bool given = std::find(unfinished.begin(), unfinished.end(), dir) != unfinished.end();
    if (missing_count++ < kListedReruns) {
      missing += std::string(missing_count > 1 ? ", " : "") + std::to_string(i) + "/" +
                 std::to_string(shard.count) + (given ? " (" + dir + " has no partial.json)" : "");
      reruns += "\n  " + RerunCommand(first.request, shard, dir);
    }
  }
  if (missing_count > 0) {
    const std::string more = missing_count > kListedReruns
                                 ? " and " + std::to_string(missing_count - kListedReruns) + " more"
                                 : std::string();
    throw std::invalid_argument(
        "merge: " + std::to_string(missing_count) + " of " + std::to_string(first.shard.count) +
        " shards did not finish: " + missing + more + ". Rerun each, then merge again:" + reruns +
        (more.empty() ? "" : "\n  (and so on for the other shards)"));
  }
  *study = PlanStudy(first.request);
  if (StudyFingerprint(*study) != first.fingerprint) {
    throw std::invalid_argument("merge: " + first.request.file +
                                " (or the testbed) changed since the partials were written: it "
                                "no longer gives the same study");
  }
  std::vector<TrialResult> results(static_cast<size_t>(study->jobs()));
  std::vector<bool> seen(results.size(), false);
  for (const Partial& p : partials) {
    for (const TrialResult& r : p.results) {
      // Point and trial in range first: the job number of any other would overflow.
      const bool in_study = r.point >= 0 && r.point < static_cast<int>(study->points.size()) &&
                            r.trial >= 0 && r.trial < study->trials;
      const int job = in_study ? r.Job(*study) : -1;
      if (!in_study || job % p.shard.count != p.shard.index || seen[static_cast<size_t>(job)]) {
        throw std::invalid_argument("merge: " + p.path +
                                    " holds a trial that does not belong to "
                                    "its shard (point " +
                                    std::to_string(r.point) + ", trial " + std::to_string(r.trial) +
                                    ")");
      }
      seen[static_cast<size_t>(job)] = true;
      results[static_cast<size_t>(job)] = r;
    }
  }
  for (size_t job = 0; job < seen.size(); ++job) {
    if (!seen[job]) {
      throw std::invalid_argument("merge: trial " + std::to_string(job % study->trials) +
                                  " of point " + std::to_string(job / study->trials) +
                                  " is in no partial (a shard did not finish?)");
    }
  }
  return results;
}

}  // namespace testbed::runner

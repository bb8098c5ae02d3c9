// `fieldlens analyse` in-process over the 8 corpus games: the JSON's keys, the JSON and the CSV
// agree shot by shot, three shards summarised with --from-csv give the summary of one run
// over all files, and a log that fails is reported while the others are analysed.
#include "app/cli/analyse_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fieldlens::cli {
namespace {

const std::string kCorpus = std::string(FIELDLENS_FIXTURES_DIR) + "/corpus";
const std::string kOut = std::string(FIELDLENS_TEST_OUTPUT_DIR);

struct Outcome {
  int code = 0;
  std::string out, err;
};

Outcome run(const AnalyseOptions& o) {
  std::ostringstream out, err;
  Outcome r;
  r.code = run_analyse(o, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Analyse, JsonCsvAndShardsAgree) {
  if (!std::filesystem::is_directory(kCorpus)) GTEST_SKIP() << "corpus fixtures missing: " << kCorpus;
  AnalyseOptions all;
  all.inputs = {kCorpus};
  all.json = true;
  all.jobs = 2;
  all.csv_path = kOut + "/analyse_all.csv";
  const Outcome whole = run(all);
  ASSERT_EQ(whole.code, 0) << whole.err;
  const nlohmann::json j = nlohmann::json::parse(whole.out);
  for (const char* key : {"games", "shots", "summary", "d_unit"}) EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["games"].size(), 8u);
  for (const char* key : {"file", "teams", "score", "shots", "goals"}) EXPECT_TRUE(j["games"][0].contains(key)) << key;
  int goals = 0;
  for (const auto& g : j["games"]) goals += g["goals"].get<int>();
  EXPECT_EQ(goals, 43);  // every goal of the corpus is a shot with outcome goal
  ASSERT_GT(j["shots"].size(), 43u);
  EXPECT_EQ(j["shots"][0].size(), 15u);
  for (const char* key : {"file", "cycle", "side", "unum", "x", "y", "d", "alpha", "xi", "f", "fmax", "s", "xg",
                          "outcome", "goal"})
    EXPECT_TRUE(j["shots"][0].contains(key)) << key;
  const nlohmann::json& s = j["summary"];
  for (const char* key : {"shots", "goals", "auc", "brier", "log_loss", "reliability", "fit", "baselines"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["reliability"].size(), 10u);
  for (const char* key : {"d_unit", "log_loss", "threshold"}) EXPECT_TRUE(s["fit"].contains(key)) << key;
  for (const char* key : {"distance", "distance_angle", "log_s", "xg"}) {
    EXPECT_TRUE(s["baselines"][key].contains("auc")) << key;
    EXPECT_TRUE(s["baselines"][key].contains("log_loss")) << key;
  }

  // The CSV holds the same shots in the same order.
  std::string why;
  const auto rows = parse_csv(read(all.csv_path), &why);
  ASSERT_TRUE(rows) << why;
  ASSERT_EQ(rows->size(), j["shots"].size());
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const auto& js = j["shots"][i];
    EXPECT_EQ((*rows)[i].file, js["file"].get<std::string>());
    EXPECT_EQ((*rows)[i].cycle, js["cycle"].get<int>());
    EXPECT_EQ((*rows)[i].s, js["s"].get<double>());
    EXPECT_EQ((*rows)[i].outcome, js["outcome"].get<std::string>());
  }

  // Three shards, then --from-csv over their CSVs: the same summary, number for number.
  std::vector<std::string> parts;
  std::size_t shard_shots = 0;
  for (int k = 0; k < 3; ++k) {
    AnalyseOptions shard = all;
    shard.shard = std::to_string(k) + "/3";
    shard.csv_path = kOut + "/analyse_shard" + std::to_string(k) + ".csv";
    const Outcome r = run(shard);
    ASSERT_EQ(r.code, 0) << r.err;
    shard_shots += nlohmann::json::parse(r.out)["shots"].size();
    parts.push_back(shard.csv_path);
  }
  EXPECT_EQ(shard_shots, j["shots"].size());
  AnalyseOptions merged;
  merged.from_csv = parts;
  merged.json = true;
  const Outcome m = run(merged);
  ASSERT_EQ(m.code, 0) << m.err;
  const nlohmann::json mj = nlohmann::json::parse(m.out);
  EXPECT_EQ(mj["summary"], j["summary"]);
  EXPECT_EQ(mj["shots"], j["shots"]);
}

TEST(Analyse, AFailingLogIsReportedAndTheOthersAnalysed) {
  const std::string log = kCorpus + "/corpus01_v6.rcg.gz";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "corpus fixture missing: " << log;
  const std::string junk = kOut + "/analyse_not_a_log.rcg";
  std::ofstream(junk) << "this is not a game log\n";
  AnalyseOptions o;
  o.inputs = {log, junk, kOut + "/analyse_no_such_file.rcg"};
  o.json = true;
  const Outcome r = run(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("analyse_not_a_log.rcg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("analyse_no_such_file.rcg: no such file"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["games"].size(), 1u);
  EXPECT_EQ(j["games"][0]["goals"].get<int>(), 7);
}

// assets/xg/default.json is compiled in, loads by default, and is the xG model fitted on the
// corpus (regenerate it with `fieldlens analyse CORPUS --save-model assets/xg/default.json`).
TEST(Analyse, BundledXgModelIsTheCorpusFitAndLoadsByDefault) {
  const auto bundled = bundled_xg_model();
  ASSERT_TRUE(bundled) << "assets/xg/default.json missing from the build or not a valid model";
  EXPECT_EQ(bundled->features, model::feature_names(model::FeatureSet::Xg));
  if (!std::filesystem::is_directory(kCorpus)) GTEST_SKIP() << "corpus fixtures missing: " << kCorpus;
  AnalyseOptions o;
  o.inputs = {kCorpus};
  o.json = true;
  o.save_model = kOut + "/analyse_refit.json";
  const Outcome r = run(o);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto refit = model::parse_xg_model(read(o.save_model));
  ASSERT_TRUE(refit);
  EXPECT_EQ(refit->shots, bundled->shots);
  EXPECT_EQ(refit->goals, bundled->goals);
  EXPECT_NEAR(refit->intercept, bundled->intercept, 1e-9);
  for (std::size_t i = 0; i < refit->coefficients.size(); ++i) {
    EXPECT_NEAR(refit->coefficients[i], bundled->coefficients[i], 1e-9) << refit->features[i];
    ASSERT_EQ(bundled->lower.size(), refit->coefficients.size()) << "the bundled model has no range";
    EXPECT_NEAR(refit->lower[i], bundled->lower[i], 1e-9) << refit->features[i];
    EXPECT_NEAR(refit->upper[i], bundled->upper[i], 1e-9) << refit->features[i];
  }
  for (const auto& shot : nlohmann::json::parse(r.out)["shots"]) {
    ASSERT_TRUE(shot["xg"].is_number());
    EXPECT_GT(shot["xg"].get<double>(), 0.0);
    EXPECT_LT(shot["xg"].get<double>(), 1.0);
  }
}

TEST(AnalyseCsv, BadTextIsAnErrorNamingTheLine) {
  std::string why;
  EXPECT_FALSE(parse_csv("", &why));
  EXPECT_NE(why.find("line 1"), std::string::npos) << why;
  EXPECT_FALSE(parse_csv("a,b,c\n", &why));
  EXPECT_NE(why.find("header"), std::string::npos) << why;
  const std::string header = std::string(kCsvHeader) + "\n";
  EXPECT_FALSE(parse_csv(header + "x.rcg,12,l,9\n", &why));
  EXPECT_NE(why.find("line 2: 4 fields"), std::string::npos) << why;
  EXPECT_FALSE(parse_csv(header + "\"x.rcg,12\n", &why));
  EXPECT_NE(why.find("not closed"), std::string::npos) << why;
  // One good row, then the same with a side that is neither l nor r.
  ShotRow r;
  r.file = "a \"quoted\", name.rcg";
  r.outcome = "saved";
  r.xg = 0.25;
  std::ostringstream good;
  write_csv(good, {r});
  const auto rows = parse_csv(good.str(), &why);
  ASSERT_TRUE(rows) << why;
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].file, r.file);
  EXPECT_EQ((*rows)[0].xg, 0.25);
  std::string bad = good.str();
  bad.replace(bad.find(",l,"), 3, ",x,");
  EXPECT_FALSE(parse_csv(bad, &why));
  EXPECT_NE(why.find("line 2"), std::string::npos) << why;
}

TEST(Analyse, BadArgumentsAreUsageErrors) {
  AnalyseOptions o;
  o.inputs = {kCorpus};
  o.shard = "3/3";
  EXPECT_EQ(run(o).code, 2);
  o.shard = "";
  o.d_unit = -1;
  EXPECT_EQ(run(o).code, 2);
  AnalyseOptions none;
  EXPECT_EQ(run(none).code, 2);
}

}  // namespace
}  // namespace fieldlens::cli

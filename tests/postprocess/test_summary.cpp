// summary.json: valid JSON with the documented keys in a fixed order, nulls for missing or
// non-finite numbers, strings escaped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "summary.hpp"

namespace bfsph::post {
namespace {

using Json = nlohmann::ordered_json;

TEST(SummaryJson, NullsForMissingAndNonFiniteNumbersAndEscapedStrings) {
  SummaryData d;
  d.case_name = "q\"\\\n\t\x01 é";  // quote, backslash, newline, tab, a control byte, UTF-8
  d.run.status = "running or killed";
  d.first_time = std::numeric_limits<double>::infinity();
  d.last_time = -std::numeric_limits<double>::infinity();
  d.density_error_last = std::nan("");
  GaugeResult g;
  g.name = "G1";
  g.x = 0.1;
  g.max_depth = std::nan("");
  g.reference_label = "m";
  g.reference_file = "f.csv";  // no measured point in the simulated range: NaN scores
  g.comparison = {0, std::nan(""), std::nan("")};
  g.comparison_top = {0, std::nan(""), std::nan("")};
  d.gauges.push_back(g);
  const auto text = summary_json(d);
  ASSERT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find("NaN"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  EXPECT_EQ(text.find("inf"), std::string::npos) << text;
  const auto j = Json::parse(text);
  EXPECT_EQ(j["case"], d.case_name);
  EXPECT_NE(text.find(R"("case": "q\"\\\n\t\u0001 é")"), std::string::npos) << text;
  for (const char* key :
       {"first_time_s", "last_time_s", "steps", "process_steps", "wall_seconds",
        "particle_steps_per_second", "ppe_solve_share", "peak_rss_bytes", "column_width_m"})
    EXPECT_TRUE(j.at(key).is_null()) << key << "\n" << text;
  // No fluid particle at the start: no relative change.
  EXPECT_TRUE(j["volume_drift"]["relative_change"].is_null()) << text;
  EXPECT_TRUE(j["volume_drift"]["density_error_mean_first"].is_null()) << text;
  EXPECT_TRUE(j["volume_drift"]["density_error_mean_last"].is_null()) << text;
  const auto& gauge = j["gauges"].at(0);
  for (const char* key : {"max_depth_m", "arrival_sim_s", "rmse_m", "mean_diff_m", "rmse_top_m",
                          "mean_diff_top_m", "arrival_exp_s"})
    EXPECT_TRUE(gauge.at(key).is_null()) << key << "\n" << text;
  EXPECT_EQ(gauge["reference_points"], 0);
  EXPECT_EQ(gauge["x_m"], 0.1);
  EXPECT_TRUE(j["fronts"].is_array() && j["fronts"].empty()) << text;
  EXPECT_FALSE(j.contains("cavity")) << text;
}

TEST(SummaryJson, ABytePastUtf8IsReplacedNotFatal) {
  SummaryData d;
  d.run.status = "failed: \xff\xfe at step 3";
  const auto j = Json::parse(summary_json(d));
  EXPECT_EQ(j["status"], "failed: \xef\xbf\xbd\xef\xbf\xbd at step 3");  // U+FFFD each
}

TEST(SummaryJson, HasTheDocumentedKeysInOrder) {
  SummaryData d;
  d.case_name = "c";
  d.run.status = "completed";
  d.run.steps = 10;
  d.run.wall_seconds = 2;
  d.run.peak_rss_bytes = 123456789;
  d.fluid_initial = d.fluid_final = 100;
  GaugeResult g;
  g.name = "G1";
  g.reference_label = "m";
  g.reference_file = "f.csv";
  g.comparison = {3, 0.01, 0.002};
  g.comparison_top = {3, 0.03, 0.025};
  d.gauges.push_back(g);
  d.fronts.push_back({"k", "z.csv", {4, 0.05, -0.01}});
  const auto json = summary_json(d);
  for (const char* key :
       {"\"fluid_particles\": 100", "\"steps\": 10", "\"wall_seconds\": 2",
        "\"particle_steps_per_second\": 500", "\"ppe_solve_share\": null", "\"volume_drift\"",
        "\"relative_change\": 0", "\"rmse_m\": 0.01", "\"arrival_sim_s\": null",
        "\"arrival_exp_s\": null", "\"rmse_Z\": 0.05", "\"mean_diff_Z\": -0.01",
        "\"peak_rss_bytes\": 123456789", "\"depth_definition\": \"vol\"", "\"mean_diff_m\": 0.002",
        "\"rmse_top_m\": 0.03", "\"mean_diff_top_m\": 0.025"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;

  const auto j = Json::parse(json);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "case", "status", "snapshots", "first_time_s", "last_time_s",
                      "fluid_particles", "steps", "process_steps", "wall_seconds",
                      "particle_steps_per_second", "ppe_solve_share", "peak_rss_bytes",
                      "volume_drift", "gauge_depth_note", "gauges", "column_width_m", "fronts"}));
  // Counts are integers, measured values numbers.
  EXPECT_TRUE(j["fluid_particles"].is_number_integer());
  EXPECT_TRUE(j["steps"].is_number_integer());
  EXPECT_TRUE(j["peak_rss_bytes"].is_number_integer());
  EXPECT_TRUE(j["gauges"][0]["reference_points"].is_number_integer());
  EXPECT_TRUE(j["wall_seconds"].is_number_float());
  EXPECT_EQ(j["wall_seconds"], 2.0);
  EXPECT_EQ(j["particle_steps_per_second"], 500.0);
  EXPECT_EQ(j["volume_drift"]["relative_change"], 0.0);
  EXPECT_EQ(j["fronts"][0]["reference_label"], "k");
  EXPECT_EQ(j["fronts"][0]["mean_diff_Z"], -0.01);
}

TEST(SummaryJson, NumbersKeepFullPrecision) {
  SummaryData d;
  d.run.wall_seconds = 1.0 / 3.0;
  d.density_error_first = 1.2345678901234567e-7;
  const auto j = Json::parse(summary_json(d));
  EXPECT_EQ(j["wall_seconds"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["volume_drift"]["density_error_mean_first"].get<double>(), 1.2345678901234567e-7);
}

TEST(SummaryJson, TheRateOfARestartedRunDividesItsLastProcessSteps) {
  SummaryData d;
  d.run.status = "completed";
  d.run.steps = 100;         // from step 0
  d.run.process_steps = 40;  // the restart's own, which wall_seconds timed
  d.run.wall_seconds = 2;
  d.fluid_initial = d.fluid_final = 100;
  const auto json = summary_json(d);
  for (const char* key :
       {"\"steps\": 100", "\"process_steps\": 40", "\"particle_steps_per_second\": 2000"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

}  // namespace
}  // namespace bfsph::post

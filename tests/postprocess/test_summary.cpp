// The hand-written JSON: valid structure, nulls for missing or non-finite numbers, escaping.
#include <gtest/gtest.h>

#include <cmath>

#include "summary.hpp"

namespace bfsph::post {
namespace {

TEST(JsonWriter, NestsAndEscapes) {
  JsonWriter j;
  j.begin_object()
      .value("a", 1.5)
      .value("n", std::int64_t{3})
      .value("s", std::string("q\"\\\n"))
      .value("nan", std::nan(""))
      .value("none", std::optional<double>{})
      .begin_array("list")
      .begin_object()
      .value("x", 2.0)
      .end_object()
      .end_array()
      .begin_array("empty")
      .end_array()
      .end_object();
  EXPECT_EQ(j.str(),
            "{\n  \"a\": 1.5,\n  \"n\": 3,\n  \"s\": \"q\\\"\\\\\\n\",\n  \"nan\": null,\n"
            "  \"none\": null,\n  \"list\": [\n    {\n      \"x\": 2\n    }\n  ],\n"
            "  \"empty\": []\n}\n");
}

TEST(SummaryJson, HasTheDocumentedKeys) {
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

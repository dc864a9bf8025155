// The study's convergence measures: the observed order of a power law, the Richardson fit of
// differences from a finest run, and the dam break's runs against their finest, on made-up runs
// whose errors are known.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sph/runner/converged_reference.hpp"
#include "sph/runner/observed_order.hpp"

namespace sph {
namespace {

TEST(ObservedOrder, IsTheExponentOfAPowerLawAndNoneFromOnePoint) {
  const std::vector<double> dp{0.1, 0.05, 0.025};
  std::vector<double> error;
  for (const double h : dp) error.push_back(3.0 * std::pow(h, 1.7));
  ASSERT_TRUE(observed_order(dp, error));
  EXPECT_NEAR(*observed_order(dp, error), 1.7, 1e-12);
  error[1] = 0.0;  // not a point: an error of zero has no logarithm
  EXPECT_NEAR(*observed_order(dp, error), 1.7, 1e-12);
  error[2] = std::nan("");
  EXPECT_FALSE(observed_order(dp, error));
}

// u_k = u* + C dp_k^p: the differences from the finest are C (dp_k^p - dp_f^p).
TEST(RichardsonFit, RecoversTheOrderAndTheFinestRunsErrorFromTwoOrThreeDifferences) {
  for (const std::vector<double>& dp : {std::vector<double>{4.0, 2.0}, std::vector<double>{8.0, 4.0, 2.0}}) {
    const double finest = 1.0, C = 0.01, p = 1.6;
    std::vector<double> d;
    for (const double h : dp) d.push_back(C * (std::pow(h, p) - std::pow(finest, p)));
    const auto fit = richardson_fit(dp, d, finest);
    ASSERT_TRUE(fit);
    EXPECT_NEAR(fit->order, p, 1e-6);
    EXPECT_NEAR(fit->finest_error, C, 1e-7);
  }
  // Differences that do not fall: no order, no estimate.
  EXPECT_FALSE(richardson_fit({4.0, 2.0}, {0.1, 0.1}, 1.0));
  EXPECT_FALSE(richardson_fit({4.0}, {0.1}, 1.0));
}

// Three dam-break runs whose front, height and far-wall pressure are off a common answer by
// C dp^2: each run's RMS difference from the finest, and the finest's own error estimated.
TEST(ConvergedReference, ComparesEachRunWithTheFinestAndEstimatesItsError) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sph2d_converged_reference";
  fs::remove_all(dir);
  const std::vector<double> dps{0.04, 0.02, 0.01};
  const double C = 5.0;
  std::vector<ResolvedRun> runs;
  for (const double dp : dps) {
    const fs::path run = dir / ("dp" + std::to_string(dp));
    fs::create_directories(run);
    const double off = C * dp * dp;
    std::ofstream table(run / "dam_break_validation.csv");
    table << "T,Z,tau,H\n";
    std::ofstream probes(run / "probes.csv");
    probes << "t,far_wall_p_0.1L,far_wall_p_0.3L\n";
    // The coarser runs sample at other times: the reference is interpolated (linear in T).
    const double step = dp > 0.015 ? 0.05 : 0.02;
    for (double T = 0.0; T < 2.0 + 1e-9; T += step) {
      table << T << "," << 1.0 + T + off << "," << T << "," << 1.0 - 0.1 * T - off << "\n";
      probes << T << "," << (T < 0.5 ? std::string("nan") : std::to_string(1000.0 * (1.0 + off))) << ",0\n";
    }
    runs.push_back({run, dp});
  }
  const std::vector<Json::Value> out = converged_dam_break_errors({runs[2], runs[0], runs[1]});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0]["front_rms"].asDouble(), 0.0);  // the finest
  EXPECT_NEAR(out[1]["front_rms"].asDouble(), C * (0.04 * 0.04 - 0.01 * 0.01), 1e-9);
  EXPECT_NEAR(out[2]["height_rms"].asDouble(), C * (0.02 * 0.02 - 0.01 * 0.01), 1e-9);
  // Relative to the reference's RMS pressure, from the first far-wall probe, where both are given.
  EXPECT_NEAR(out[1]["far_wall_pressure_rms"].asDouble(), C * (0.04 * 0.04 - 0.01 * 0.01) / (1.0 + C * 1e-4), 1e-6);
  const Json::Value& estimate = out[1]["reference"]["front_rms"];
  EXPECT_EQ(estimate["reference"].asString(), runs[2].dir.filename().string());
  EXPECT_NEAR(estimate["order"].asDouble(), 2.0, 1e-5);
  EXPECT_NEAR(estimate["reference_error"].asDouble(), C * 0.01 * 0.01, 1e-8);
  // One run with files: nothing to compare with.
  EXPECT_TRUE(converged_dam_break_errors({runs[0], {dir / "missing", 0.005}})[0].isNull());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sph

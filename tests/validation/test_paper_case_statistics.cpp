// Issue 4, item 4: the paper's case at u_sf = 0.20 m/s (the embedded default case, fluctuations
// on) runs to a steady state and reports every statistic of summary.json finite, with the
// pressure and the granular temperature known to better than 10% (batch-means standard error).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lfb/embedded_cases.hpp"
#include "lfb/io/case_reader.hpp"
#include "lfb/io/initial_state.hpp"
#include "lfb/io/report_files.hpp"
#include "lfb/sim/bed_measurement.hpp"

namespace lfb {

TEST(PaperCaseStatistics, SteadyFiniteAndPressureAndTemperatureWithin10Percent) {
  const Case c = parse_case(kDefaultCaseToml, "default case");
  ASSERT_NEAR(c.liquid.superficial_velocity_m_s, 0.20, 1e-12);
  ASSERT_NE(c.liquid.fluctuations, FluctuationProcess::off);
  Simulation sim(c, make_initial_particles(c, "."));
  BedMeasurement meters(sim, c.measure.sample_interval_s);
  meters.observe(sim);
  const auto steps =
      static_cast<std::uint64_t>(std::llround(c.time.duration_s / c.time.time_step_s));
  while (sim.step_index() < steps) {
    sim.step();
    meters.observe(sim);
  }
  const BedReport r = meters.report();
  EXPECT_TRUE(r.steady);
  EXPECT_TRUE(r.valid);
  for (const auto& w : r.warnings)
    ADD_FAILURE() << "warning: " << w;
  const nlohmann::json j = report_json(r);
  const std::vector<std::vector<std::string>> keys = {{"bed", "height_m"},
                                                      {"bed", "solid_fraction"},
                                                      {"bed", "liquid_fraction"},
                                                      {"bed", "height_from_mean_m"},
                                                      {"granular_temperature_m2_s2"},
                                                      {"wall_collision_frequency_hz"},
                                                      {"granular_pressure_pa", "direct"},
                                                      {"granular_pressure_pa", "eq19"},
                                                      {"granular_pressure_pa", "eq19_mean_speed"},
                                                      {"granular_pressure_pa", "collisional"},
                                                      {"granular_pressure_pa", "enduring"},
                                                      {"models_pa", "batchelor"},
                                                      {"models_pa", "ding_gidaspow"},
                                                      {"models_pa", "wang_ge"},
                                                      {"voidage_diagnostics", "wave_amplitude"}};
  auto at = [&](const std::vector<std::string>& path) {
    const nlohmann::json* v = &j;
    for (const auto& k : path)
      v = &v->at(k);
    return *v;
  };
  for (const auto& path : keys) {
    const nlohmann::json v = at(path);
    std::string name;
    for (const auto& k : path)
      name += (name.empty() ? "" : ".") + k;
    ASSERT_TRUE(v.at("mean").is_number() && v.at("stderr").is_number()) << name;
    const double mean = v.at("mean").get<double>(), se = v.at("stderr").get<double>();
    EXPECT_TRUE(std::isfinite(mean) && std::isfinite(se)) << name;
    std::printf("%-36s %.6g +- %.3g (%.1f%%)\n", name.c_str(), mean, se, 100 * se / mean);
  }
  for (const Estimate& e : {r.pressure_direct_pa, r.granular_temperature_m2_s2}) {
    EXPECT_GT(e.mean, 0.0);
    EXPECT_LT(e.standard_error, 0.1 * e.mean);
  }
  std::printf("steady from %.2f s, averaged over %.2f s in %zu blocks of %zu samples\n",
              r.steady_state_from_s, r.averaged_over_s, r.blocks, r.block_length_samples);
  std::printf("eq19 / direct = %.3f, eq19 / collisional = %.3f, eq19_mean_speed / direct = %.3f\n",
              r.pressure_eq19_pa.mean / r.pressure_direct_pa.mean,
              r.pressure_eq19_pa.mean / r.pressure_collisional_pa.mean,
              r.pressure_eq19_mean_speed_pa.mean / r.pressure_direct_pa.mean);
}

}  // namespace lfb

#include "sim/budget/budget_factors.hpp"

#include <algorithm>
#include <set>

#include "tracker/core/strict_yaml.hpp"

namespace sim {

const std::vector<BudgetFactor>& budgetFactors() {
  static const std::vector<BudgetFactor> factors = {
      {"launcher",
       "trigger jitter, muzzle speed spread and drop, dispersion and barrel wear",
       {"shooter.speed_std=0", "shooter.dispersion_mrad=0", "shooter.trigger_jitter_ms=0",
        "shooter.speed_drop_per_shot=0", "shooter.dispersion_growth_mrad_per_100=0",
        "shooter.barrel_wear_shots=0"}},
      {"heat", "the referee's barrel heat limit (refused shots)", {"shooter.heat.limit=0"}},
      {"armor_sensor",
       "hits the referee's armor module does not count (too slow, glancing, too soon)",
       {"armor_sensor.min_normal_speed=0", "armor_sensor.ricochet_incidence_deg=90",
        "armor_sensor.min_hit_interval_ms=0"}},
      {"mechanics",
       "torque ripple, recoil, chassis vibration, drive compliance and backlash",
       {"mechanics.torque_ripple=0", "mechanics.recoil_impulse=0", "mechanics.vibration_torque=0",
        "mechanics.drive_resonance_hz=0", "mechanics.backlash_mrad=0"}},
      {"calibration",
       "intrinsics, camera-barrel, stamp and muzzle-speed errors the tracker does not know",
       {"calibration_error.focal_rel={mean: 0, std: 0}",
        "calibration_error.principal_px={mean: [0, 0], std: 0}",
        "calibration_error.camera_barrel_mrad={mean: [0, 0], std: 0}",
        "calibration_error.imu_camera_offset_ms={mean: 0, std: 0}",
        "calibration_error.muzzle_speed_bias={mean: 0, std: 0}", "camera.clock_offset_ms=0",
        "camera.mount_error_rad=[0,0,0]"}},
      {"imu",
       "gyro and accelerometer noise, bias walk and residual bias",
       {"imu.gyro_noise_density=0", "imu.gyro_bias_walk=0", "imu.gyro_turn_on_bias=0",
        "imu.accel_noise_density=0", "imu.accel_bias_walk=0", "imu.accel_turn_on_bias=0"}},
      {"timing",
       "compute, serial and frame delivery jitter, dropped frames",
       {"link.compute_jitter_ms=0", "link.serial_jitter_ms=0", "camera.jitter_ms=0",
        "camera.drop_rate=0"}},
      {"evasion",
       "evasive spin and dodging (off: constant spin at enemy.spin.rate, standing still)",
       {"enemy.spin.kind=constant", "enemy.translation.kind=static"}},
      {"obstacles", "field elements that hide plates and stop projectiles", {"arena.obstacles=[]"}},
      {"second_enemy",
       "a second enemy robot in view (target selection)",
       {"second_enemy.enabled=false"}},
      {"tracers",
       "our own glowing projectiles in the camera's view",
       {"shooter.tracer.enabled=false"}},
      {"terrain",
       "ramps and bumps that tilt the enemy's chassis",
       {"arena.ramps=[]", "arena.bumps=[]"}},
  };
  return factors;
}

std::vector<BudgetFactor> selectBudgetFactors(const std::vector<std::string>& names,
                                              const std::string& option) {
  const std::vector<BudgetFactor>& all = budgetFactors();
  if (names.empty()) return all;
  std::string known;
  for (const BudgetFactor& f : all) known += (known.empty() ? "" : ", ") + f.name;
  std::vector<BudgetFactor> chosen;
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const BudgetFactor& f) { return f.name == name; });
    if (it == all.end())
      throw tracker::ConfigError(option, "",
                                 "unknown factor \"" + name + "\" (known: " + known + ")");
    if (!seen.insert(name).second)
      throw tracker::ConfigError(option, "", "factor \"" + name + "\" given twice");
    chosen.push_back(*it);
  }
  return chosen;
}

}  // namespace sim

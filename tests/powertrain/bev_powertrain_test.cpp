// Each equation of the powertrain (paper eqs 1.1-1.16) against values worked out by hand on the
// round-number vehicle of support/simple_vehicle.hpp.
#include "powertrain/bev_powertrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/simple_vehicle.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

constexpr double kTol = 1e-9;

struct Stepper {
  BevParams p = test::simple_vehicle();
  BevState s;
  PowertrainDiagnostics d;
  BevStepSignals step(double v0, double v1, double dt = 1.0) {
    return bev_step(p, s, v0, v1, dt, d);
  }
};

TEST(BevPowertrain, MotoringBelowTorqueLimit) {
  Stepper t;
  t.s.soc_pct = 50;
  // v 10 -> 11 m/s in 1 s: V = 10.5, dV/dt = 1.
  const auto r = t.step(10, 11);
  EXPECT_NEAR(r.mean_speed_mps, 10.5, kTol);
  EXPECT_NEAR(r.mg_speed_radps, 210.0, kTol);   // (1.1) 10.5 * 10 / 0.5
  EXPECT_NEAR(r.wheel_torque_nm, 550.0, kTol);  // (1.2)-(1.4) 1*1000*0.5 + 0.5*100
  EXPECT_NEAR(r.mg_torque_nm, 55.0, kTol);      // (1.5) 550 / 10
  EXPECT_NEAR(r.friction_brake_torque_nm, 0.0, kTol);
  EXPECT_NEAR(r.mg_power_w, 12833.333333333333, 1e-6);  // (1.10) 55 * 210 / 0.9
  // (1.13): I = (400 - sqrt(400^2 - 4 * 0.1 * 12833.33)) / (2 * 0.1) = 32.344881 A
  EXPECT_NEAR(r.battery_current_a, 32.344881167772, 1e-9);
  EXPECT_NEAR(r.battery_power_w, 12937.952467109, 1e-6);  // (1.15) 100 * I * 4.0
  EXPECT_NEAR(r.soc_pct, 50 - 0.017969378426540, 1e-12);  // (1.14) I / (50 * 1 * 3600) * 100
  EXPECT_NEAR(r.distance_m, 10.5, kTol);
  EXPECT_EQ(t.d.motor_torque_saturated, 0);
}

TEST(BevPowertrain, MotoringExactlyAtTheTorqueLimitIsNotSaturated) {
  Stepper t;
  // dV/dt = 4: T_whl = 4*1000*0.5 + 50 = 2050 N m = T_mgMax * g exactly.
  const auto r = t.step(10, 14);
  EXPECT_NEAR(r.mg_torque_nm, 205.0, kTol);
  EXPECT_EQ(t.d.motor_torque_saturated, 0);
}

TEST(BevPowertrain, MotoringAboveTheTorqueLimitSaturatesAndCounts) {
  Stepper t;
  t.s.soc_pct = 50;
  // dV/dt = 5, V = 12.5: T_whl = 2550 N m wants 255 N m at the MG; saturated at 205.
  const auto r = t.step(10, 15);
  EXPECT_NEAR(r.wheel_torque_nm, 2550.0, kTol);
  EXPECT_NEAR(r.mg_torque_nm, 205.0, kTol);
  EXPECT_NEAR(r.mg_power_w, 205.0 * 250.0 / 0.9, 1e-6);  // w = 12.5 * 20 = 250 rad/s
  EXPECT_NEAR(r.battery_current_a, 147.824102425594, 1e-9);
  EXPECT_EQ(t.d.motor_torque_saturated, 1);
  // The commanded speed is still followed (backward model).
  EXPECT_NEAR(r.distance_m, 12.5, kTol);
}

TEST(BevPowertrain, RegenerationWithinLimits) {
  Stepper t;
  t.s.soc_pct = 50;
  // v 20 -> 19: V = 19.5, T_whl = -500 + 50 = -450, T_whlBrk = 450, w = 390 rad/s.
  // (1.7) 450 / 10 = 45 N m < 100, F_reg = 1 above 10 m/s and SOC <= 90 %.
  const auto r = t.step(20, 19);
  EXPECT_NEAR(r.wheel_torque_nm, -450.0, kTol);
  EXPECT_NEAR(r.mg_torque_nm, -45.0, kTol);
  EXPECT_NEAR(r.friction_brake_torque_nm, 0.0, kTol);    // (1.9) 450 - 45 * 10
  EXPECT_NEAR(r.mg_power_w, -45.0 * 390.0 * 0.9, 1e-6);  // (1.10) generating: times eta
  EXPECT_NEAR(r.battery_current_a, -39.105195913149, 1e-9);
  EXPECT_NEAR(r.soc_pct, 50 + 0.021725108840638, 1e-12);  // charging raises SOC
  EXPECT_EQ(t.d.regen_torque_limited, 0);
}

TEST(BevPowertrain, RegenerationBeyondTheTorqueLimitGoesToTheFrictionBrakes) {
  Stepper t;
  // v 20 -> 17: T_whl = -1500 + 50 = -1450; wants 145 N m, limited to 100; friction takes
  // 1450 - 100 * 10 = 450 N m at the wheels.
  const auto r = t.step(20, 17);
  EXPECT_NEAR(r.mg_torque_nm, -100.0, kTol);
  EXPECT_NEAR(r.friction_brake_torque_nm, 450.0, kTol);
  EXPECT_EQ(t.d.regen_torque_limited, 1);
}

TEST(BevPowertrain, RegenerationBeyondThePowerLimit) {
  Stepper t;
  t.p.regen_power_max_w = 18500;
  // v 20 -> 17: V = 18.5, w = 370 rad/s: T_mgRegLim = min(100, 18500 / 370) = 50 N m.
  const auto r = t.step(20, 17);
  EXPECT_NEAR(r.mg_torque_nm, -50.0, kTol);
  EXPECT_NEAR(r.friction_brake_torque_nm, 1450.0 - 500.0, kTol);
}

TEST(BevPowertrain, BrakeDemandBeyondTheBrakeLimitIsSaturated) {
  Stepper t;
  // v 20 -> 5: T_whl = -15 * 500 + 50 = -7450 beyond T_brkMax = 5000.
  t.step(20, 5);
  EXPECT_EQ(t.d.brake_torque_saturated, 1);
}

TEST(BevPowertrain, FrictionBlendingAtLowSpeed) {
  Stepper t;
  t.s.soc_pct = 50;
  // v 3 -> 2: V = 2.5, F_reg = 0.25 from the speed fade. T_whlBrk = 500 - 50 = 450,
  // T_mgReg = 0.25 * 45 = 11.25 N m, friction = 450 - 112.5 = 337.5 N m.
  const auto r = t.step(3, 2);
  EXPECT_NEAR(r.mg_torque_nm, -11.25, kTol);
  EXPECT_NEAR(r.friction_brake_torque_nm, 337.5, kTol);
}

TEST(BevPowertrain, RegenDeratesAtHighSoc) {
  // Same braking as RegenerationWithinLimits (45 N m wanted) at three SOCs.
  for (const auto& [soc, expected] :
       {std::pair{90.0, -45.0}, {94.0, -22.5}, {98.0, 0.0}, {99.0, 0.0}}) {
    Stepper t;
    t.s.soc_pct = soc;
    const auto r = t.step(20, 19);
    EXPECT_NEAR(r.mg_torque_nm, expected, kTol) << "SOC " << soc;
    EXPECT_NEAR(r.friction_brake_torque_nm, 450.0 + expected * 10.0, kTol) << "SOC " << soc;
  }
}

TEST(BevPowertrain, BatteryQuadraticTakesTheSmallerRootAndSatisfiesEq1_11) {
  Stepper t;
  t.p.cell_resistance_ohm = 0.01;  // (Ns/Np) R = 1, Ns V_oc = 400: roots of I^2 - 400 I + P = 0
  // Cruise at 10 m/s: T_whl = 50, T_mg = 5 N m, w = 200, P_mg = 1000 / 0.9 = 1111.11 W.
  const auto r = t.step(10, 10);
  const double P = 1000.0 / 0.9;
  const double small_root = (400.0 - std::sqrt(400.0 * 400.0 - 4.0 * P)) / 2.0;  // 2.79734 A
  EXPECT_NEAR(r.battery_current_a, small_root, 1e-9);
  EXPECT_NEAR(r.battery_current_a, 2.7973406, 1e-6);
  // (1.11): P_mg = Ns V_oc I - (Ns/Np) R I^2
  const double I = r.battery_current_a;
  EXPECT_NEAR(400.0 * I - 1.0 * I * I, P, 1e-9);
}

TEST(BevPowertrain, BatteryWithZeroResistanceIsPOverVoc) {
  Stepper t;
  t.p.cell_resistance_ohm = 0.0;
  const auto r = t.step(10, 10);
  EXPECT_NEAR(r.battery_current_a, (1000.0 / 0.9) / 400.0, 1e-12);
}

TEST(BevPowertrain, NegativeDiscriminantIsAnErrorNamingTheStepAndValues) {
  Stepper t;
  t.p.cell_resistance_ohm = 0.1;  // the pack delivers at most 400^2 / (4 * 10) = 4 kW
  t.step(10, 10);                 // 1.1 kW is fine
  try {
    t.step(10, 11);  // 12.8 kW is not
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 1"), std::string::npos) << m;
    EXPECT_NE(m.find("discriminant"), std::string::npos) << m;
    EXPECT_NE(m.find("12833.3"), std::string::npos) << m;
  }
}

TEST(BevPowertrain, NonFiniteOrNegativeInputsAreErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [v0, v1, dt] : {std::tuple{nan, 1.0, 1.0},
                                   {1.0, inf, 1.0},
                                   {1.0, 1.0, 0.0},
                                   {-1.0, 1.0, 1.0},
                                   {1.0, 1.0, nan}}) {
    Stepper t;
    EXPECT_THROW(t.step(v0, v1, dt), Error) << v0 << " " << v1 << " " << dt;
  }
}

TEST(BevPowertrain, SocAndEnergyIntegrateOverSteps) {
  Stepper t;
  t.s.soc_pct = 60;
  // 100 s of cruise at 10 m/s: I = 2.779709 A each step (worked out as in the quadratic test with
  // (Ns/Np) R = 0.1), P_batt = 100 * I * 4 = 1111.88 W.
  for (int k = 0; k < 100; ++k) t.step(10, 10);
  EXPECT_NEAR(t.s.energy_j, 100 * 1111.8837895870777, 1e-6);
  EXPECT_NEAR(t.s.soc_pct, 60 - 100 * 0.0015442830410931634, 1e-9);
  EXPECT_NEAR(t.s.distance_m, 1000.0, kTol);
  EXPECT_EQ(t.s.step, 100);
  EXPECT_EQ(t.d.steps, 100);
}

TEST(BevPowertrain, AnyTimeStepIsAccepted) {
  // Two half-second steps of cruise equal one full second.
  Stepper a, b;
  a.step(10, 10, 1.0);
  b.step(10, 10, 0.5);
  b.step(10, 10, 0.5);
  EXPECT_NEAR(a.s.energy_j, b.s.energy_j, 1e-9);
  EXPECT_NEAR(a.s.soc_pct, b.s.soc_pct, 1e-12);
  EXPECT_NEAR(a.s.distance_m, b.s.distance_m, 1e-12);
}

TEST(BevPowertrain, DrivelineEfficiencyDividesMotoringAndMultipliesRegen) {
  Stepper t;
  t.p.driveline_efficiency = 0.8;
  EXPECT_NEAR(t.step(10, 11).mg_torque_nm, 55.0 / 0.8, kTol);
  // Braking 450 N m at the wheel gives 45 * 0.8 = 36 N m at the MG; friction 450 - 36 * 10 / 0.8.
  const auto r = t.step(20, 19);
  EXPECT_NEAR(r.mg_torque_nm, -36.0, kTol);
  EXPECT_NEAR(r.friction_brake_torque_nm, 0.0, kTol);
}

TEST(BevPowertrain, OffMapLookupsAreCountedAndClamped) {
  Stepper t;
  t.s.soc_pct = 120;  // outside the OCV axis [0, 1]
  const auto r = t.step(10, 10);
  EXPECT_EQ(t.d.off_map_ocv, 1);
  EXPECT_TRUE(std::isfinite(r.battery_current_a));
}

TEST(Mpge, ConversionOf150WhPerKmIs139_6) {
  // 150 Wh/km over 1 km: E = 150 * 3600 J; MPGe = 1000 / 540000 * 75395.94 = 139.62.
  EXPECT_NEAR(*mpge(1000.0, 150.0 * 3600.0), 139.62, 0.005);
  EXPECT_NEAR(kMpgeGamma, 75395.94, 0.01);
  EXPECT_NEAR(*wh_per_km(1000.0, 150.0 * 3600.0), 150.0, 1e-12);
}

TEST(Mpge, UndefinedWithoutNetEnergy) {
  EXPECT_FALSE(mpge(100.0, 0.0).has_value());
  EXPECT_FALSE(mpge(100.0, -5.0).has_value());
  EXPECT_FALSE(wh_per_km(0.0, 5.0).has_value());
}

}  // namespace
}  // namespace ecosim

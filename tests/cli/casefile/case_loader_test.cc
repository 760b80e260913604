// Case files (cli/casefile/case_loader.h, docs/design.md §4, docs/case-files.md): every key
// arrives with its
// value, omitted keys take their documented defaults, and every kind of bad input is reported
// with file, 1-based line, dotted key and what was expected. Numbers read from YAML text are
// compared exactly (they are parsed, not computed); derived values to 1e-12 relative.
#include "case_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include "case_diagnostics.h"

namespace rotorwake::cli {
namespace {

using solver::Case;

const std::string kCases = std::string(ROTORWAKE_TEST_DATA_DIR) + "/cases";
constexpr double kPi = std::numbers::pi;

LoadedCase Load(const std::string& yaml) { return LoadCaseText(yaml, "test.yaml", kCases); }

std::string AllErrors(const LoadedCase& loaded) {
  std::string text;
  for (const CaseError& e : loaded.errors) text += FormatCaseError(e) + "\n";
  return text;
}

// The error at `key`; fails the test if there is none.
CaseError ErrorAt(const LoadedCase& loaded, const std::string& key) {
  for (const CaseError& e : loaded.errors) {
    if (e.key == key) return e;
  }
  ADD_FAILURE() << "no error at " << key << "; errors:\n" << AllErrors(loaded);
  return {};
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A valid case; each test breaks one line of it. Line numbers are those of this text.
const std::string kValid =
    "case: demo\n"             // 1
    "rotors:\n"                // 2
    "  - name: main\n"         // 3
    "    blades: 4\n"          // 4
    "    radius_m: 8.18\n"     // 5
    "    chord_m: 0.527\n"     // 6
    "    omega_rad_s: 27.0\n"  // 7
    "numerics:\n"              // 8
    "  dpsi_deg: 5\n"          // 9
    "  dzeta_deg: 10\n"        // 10
    "trim: {mode: none}\n";    // 11

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(CaseLoader, ValidBaseCaseLoads) {
  const LoadedCase loaded = Load(kValid);
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
}

TEST(CaseLoader, EveryKeyParsesWithItsValue) {
  const LoadedCase loaded = LoadCaseFile(kCases + "/full.yaml");
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  const Case& c = loaded.resolved;
  EXPECT_EQ(c.name, "full-coaxial");
  EXPECT_EQ(c.atmosphere.density_kg_m3, 1.1);
  EXPECT_EQ(c.atmosphere.speed_of_sound_m_s, 330.0);
  EXPECT_EQ(c.atmosphere.kinematic_viscosity_m2_s, 1.5e-5);

  ASSERT_EQ(c.rotors.size(), 2u);
  const solver::RotorCase& u = c.rotors[0];
  EXPECT_EQ(u.name, "upper");
  EXPECT_EQ(u.blades, 2);
  EXPECT_EQ(u.radius_m, 3.81);
  EXPECT_NEAR(solver::Solidity(u), 0.048, 1e-15);
  EXPECT_NEAR(u.chord_m, 0.048 * kPi * 3.81 / 2.0, 1e-12);  // c = σ π R / N_b
  EXPECT_EQ(u.taper_ratio, 0.39);
  EXPECT_EQ(u.root_cutout, 0.15);
  EXPECT_EQ(u.twist_deg, -8.0);
  EXPECT_EQ(u.omega_rad_s, 40.0);
  EXPECT_EQ(u.rotation, solver::Rotation::kCw);
  EXPECT_EQ(u.hinge_offset, 0.05);
  EXPECT_EQ(u.lock_number, 5.5);
  EXPECT_EQ(u.flap_frequency, 1.04);
  ASSERT_EQ(u.airfoil.size(), 1u);
  EXPECT_EQ(u.airfoil[0].name, "naca0012");
  EXPECT_EQ(u.hub_m, Eigen::Vector3d(0, 0, 0.7));
  EXPECT_EQ(u.shaft_tilt_deg, 3.0);
  EXPECT_EQ(c.rotors[1].chord_m, 0.287);
  EXPECT_NEAR(solver::Solidity(c.rotors[1]), 2 * 0.287 / (kPi * 3.81), 1e-15);

  ASSERT_EQ(c.controls.size(), 2u);
  EXPECT_EQ(c.controls[0].rotor, "upper");
  EXPECT_EQ(c.controls[0].collective_deg.base, 9.5);
  EXPECT_EQ(c.controls[0].cyclic_c_deg.base, 0.5);
  EXPECT_EQ(c.controls[0].cyclic_s_deg.base, -1.25);
  ASSERT_TRUE(c.controls[1].collective_deg.schedule.has_value());
  const auto& ramp = std::get<solver::RampSchedule>(*c.controls[1].collective_deg.schedule);
  EXPECT_EQ(ramp.from, 0.0);
  EXPECT_EQ(ramp.to, 12.0);
  EXPECT_EQ(ramp.rate_per_s, 200.0);
  EXPECT_EQ(ramp.start_s, 0.1);
  EXPECT_EQ(c.controls[1].cyclic_c_deg.base, 0.0);  // not given: default
  EXPECT_EQ(c.controls[1].cyclic_s_deg.base, 0.75);

  EXPECT_EQ(c.flight.velocity_m_s[0].base, 10.0);
  EXPECT_EQ(c.flight.velocity_m_s[1].base, -1.0);
  const auto& doublet = std::get<solver::HalfDoubletSchedule>(*c.flight.velocity_m_s[2].schedule);
  EXPECT_EQ(doublet.amplitude, 2.0);
  EXPECT_EQ(doublet.duration_s, 1.5);
  EXPECT_EQ(doublet.start_s, 0.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.flight.attitude_deg[i].base, 1.0 + i);
    EXPECT_EQ(c.flight.rates_deg_s[i].base, 4.0 + i);
  }
  ASSERT_TRUE(c.ground.has_value());
  EXPECT_EQ(c.ground->height_m, 4.2);

  EXPECT_EQ(c.trim.mode, solver::TrimMode::kTorqueBalance);
  EXPECT_EQ(c.trim.thrust_coefficient, 0.016);
  EXPECT_EQ(c.trim.tolerance, 2.0e-6);
  EXPECT_EQ(c.trim.flapping_tolerance_deg, 0.02);
  EXPECT_EQ(c.trim.max_iterations, 30);
  EXPECT_EQ(c.trim.revolutions_per_iteration, 3);
  EXPECT_EQ(c.trim.measured_revolutions, 2);

  ASSERT_EQ(c.maneuver.size(), 7u);  // in file order
  const auto entry = [&](std::size_t i) -> const solver::ChannelScheduleCase& {
    return std::get<solver::ChannelScheduleCase>(c.maneuver[i]);
  };
  EXPECT_EQ(entry(0).channel.quantity, solver::ChannelQuantity::kCollectiveDeg);
  EXPECT_EQ(entry(0).channel.rotor_index, 0);
  EXPECT_EQ(std::get<solver::ConstantSchedule>(entry(0).schedule).value, 7.0);
  EXPECT_EQ(entry(1).channel.quantity, solver::ChannelQuantity::kCyclicCDeg);
  EXPECT_EQ(entry(1).channel.rotor_index, 1);
  const auto& harmonic = std::get<solver::HarmonicSchedule>(entry(1).schedule);
  EXPECT_EQ(harmonic.amplitude, 1.5);
  EXPECT_EQ(harmonic.frequency_hz, 12.5);
  EXPECT_EQ(harmonic.phase_deg, 30.0);
  EXPECT_EQ(harmonic.start_s, 0.2);
  EXPECT_EQ(harmonic.blade_phase_deg, 90.0);
  EXPECT_EQ(entry(2).channel.quantity, solver::ChannelQuantity::kTailCollectiveDeg);
  const auto& pulses = std::get<solver::PulsesSchedule>(entry(2).schedule);
  EXPECT_EQ(pulses.amplitude, 3.0);
  EXPECT_EQ(pulses.width_s, 0.25);
  EXPECT_EQ(pulses.period_s, 1.0);
  EXPECT_EQ(pulses.start_s, 0.5);
  EXPECT_EQ(pulses.count, 3);
  EXPECT_EQ(entry(3).channel.quantity, solver::ChannelQuantity::kRatesDegS);
  EXPECT_EQ(entry(3).channel.component, 0);
  const auto& table = std::get<solver::TableSchedule>(entry(3).schedule);
  EXPECT_EQ(table.column, "p_deg_s");
  EXPECT_EQ(table.time_column, "time_s");
  EXPECT_EQ(table.time_unit, solver::TableTimeUnit::kSeconds);
  EXPECT_EQ(table.interpolation, solver::TableInterpolation::kCubic);
  EXPECT_EQ(table.time, (std::vector<double>{0, 0.5, 1, 2}));  // roll_rate.csv
  EXPECT_EQ(table.value, (std::vector<double>{0, 22.5, 45, 45}));
  EXPECT_EQ(table.second_derivative.size(), 4u);  // spline prepared at load
  EXPECT_EQ(entry(4).channel.quantity, solver::ChannelQuantity::kAttitudeDeg);
  const auto& phi = std::get<solver::TableSchedule>(entry(4).schedule);
  EXPECT_EQ(phi.time_unit, solver::TableTimeUnit::kRevolutions);
  EXPECT_EQ(phi.value, (std::vector<double>{0, 5.625, 22.5, 67.5}));
  EXPECT_EQ(entry(5).channel.quantity, solver::ChannelQuantity::kVelocityMS);
  EXPECT_EQ(entry(5).channel.component, 2);
  EXPECT_EQ(std::get<solver::RampSchedule>(entry(5).schedule).rate_per_s, 1.5);
  const auto& roll = std::get<solver::RollManeuverCase>(c.maneuver[6]);
  EXPECT_EQ(roll.max_rate_deg_s, 30.0);
  EXPECT_EQ(roll.max_bank_deg, 45.0);
  EXPECT_EQ(roll.duration_revs, 8.0);
  EXPECT_EQ(roll.start_s, 1.0);

  const solver::NumericsCase& n = c.numerics;
  EXPECT_EQ(n.dpsi_deg, 2.5);
  EXPECT_EQ(n.dzeta_deg, 7.5);
  EXPECT_EQ(n.wake_turns, 6.0);
  EXPECT_EQ(n.spanwise_panels, 20);
  EXPECT_EQ(n.spacing, solver::SpanwiseSpacing::kCosine);
  EXPECT_EQ(n.near_wake_deg, 15.0);
  EXPECT_EQ(n.far_wake.model, solver::FarWakeModel::kTipRoot);
  EXPECT_EQ(n.far_wake.trailers, 7);
  EXPECT_TRUE(n.coupling_corrector);
  EXPECT_EQ(n.core.model, solver::CoreModel::kLambOseen);
  EXPECT_EQ(n.core.initial_radius_chords, 0.1);
  EXPECT_EQ(n.core.lattice_radius_chords, 0.02);
  EXPECT_EQ(n.core.a1, 1.0e-4);
  EXPECT_EQ(c.run.revolutions, 12.5);

  const solver::OutputCase& o = c.output;
  EXPECT_EQ(o.every_deg, 45.0);
  EXPECT_EQ(o.spanwise_every_deg, 15.0);
  EXPECT_TRUE(o.bvi);
  const std::vector<FrameCase>& frames = loaded.frames;
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].what, FigureKind::kLift);
  EXPECT_EQ(frames[0].view, FrameView::kTop);
  EXPECT_EQ(frames[0].every_deg, 15.0);
  EXPECT_EQ(frames[1].what, FigureKind::kWake);
  EXPECT_EQ(frames[1].view, FrameView::kIso);  // default
  EXPECT_EQ(frames[1].every_deg, 45.0);        // default: output.every_deg
  ASSERT_EQ(o.probes.size(), 3u);
  EXPECT_EQ(o.probes[0].name, "below");
  EXPECT_EQ(o.probes[0].type, solver::ProbeType::kPoint);
  EXPECT_EQ(o.probes[0].point_m, Eigen::Vector3d(0, 1, -2));
  EXPECT_EQ(o.probes[0].frame, solver::ProbeFrame::kInertial);
  EXPECT_EQ(o.probes[0].average, solver::ProbeAverage::kRevolution);
  EXPECT_EQ(o.probes[1].type, solver::ProbeType::kLine);
  EXPECT_EQ(o.probes[1].from_m, Eigen::Vector3d(0, 0, -0.76));
  EXPECT_EQ(o.probes[1].to_m, Eigen::Vector3d(3.81, 0, -0.76));
  EXPECT_EQ(o.probes[1].n, 10);
  EXPECT_EQ(o.probes[1].rotor, "lower");
  EXPECT_EQ(o.probes[2].type, solver::ProbeType::kPlane);
  EXPECT_EQ(o.probes[2].origin_m, Eigen::Vector3d(-4, 0, -4));
  EXPECT_EQ(o.probes[2].u_m, Eigen::Vector3d(8, 0, 0));
  EXPECT_EQ(o.probes[2].v_m, Eigen::Vector3d(0, 0, 6));
  EXPECT_EQ(o.probes[2].nu, 21);
  EXPECT_EQ(o.probes[2].nv, 16);
  EXPECT_EQ(o.probes[2].rotor, "upper");  // default: the first rotor
}

TEST(CaseLoader, OmittedKeysTakeDocumentedDefaults) {
  const LoadedCase loaded = LoadCaseFile(kCases + "/minimal.yaml");
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  const Case& c = loaded.resolved;
  EXPECT_EQ(c.atmosphere.density_kg_m3, 1.225);
  EXPECT_EQ(c.atmosphere.speed_of_sound_m_s, 340.3);
  EXPECT_EQ(c.atmosphere.kinematic_viscosity_m2_s, 1.46e-5);
  const solver::RotorCase& r = c.rotors.at(0);
  // σ = N_b c / (π R) → c = 0.082 π 8.18 / 4 = 0.52681 m.
  EXPECT_NEAR(r.chord_m, 0.082 * kPi * 8.18 / 4.0, 1e-12);
  EXPECT_EQ(r.taper_ratio, 1.0);
  EXPECT_EQ(r.root_cutout, 0.2);
  EXPECT_EQ(r.twist_deg, 0.0);
  EXPECT_EQ(r.rotation, solver::Rotation::kCcw);
  EXPECT_EQ(r.hinge_offset, 0.0);
  EXPECT_EQ(r.lock_number, 8.0);
  EXPECT_EQ(r.flap_frequency, 1.0);
  ASSERT_EQ(r.airfoil.size(), 1u);
  EXPECT_EQ(r.airfoil[0].name, "naca0012");
  EXPECT_EQ(r.hub_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.shaft_tilt_deg, 0.0);
  ASSERT_EQ(c.controls.size(), 1u);  // every rotor gets controls, zero by default
  EXPECT_EQ(c.controls[0].rotor, "main");
  EXPECT_EQ(c.controls[0].collective_deg.base, 0.0);
  EXPECT_FALSE(c.controls[0].collective_deg.schedule.has_value());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c.flight.velocity_m_s[i].base, 0.0);
  EXPECT_FALSE(c.ground.has_value());
  EXPECT_EQ(c.trim.mode, solver::TrimMode::kNone);
  EXPECT_EQ(c.trim.tolerance, 1e-5);
  EXPECT_EQ(c.trim.flapping_tolerance_deg, 0.01);
  EXPECT_EQ(c.trim.max_iterations, 20);
  EXPECT_EQ(c.trim.revolutions_per_iteration, 3);
  EXPECT_EQ(c.trim.measured_revolutions, 2);
  EXPECT_TRUE(c.maneuver.empty());
  EXPECT_EQ(c.numerics.dpsi_deg, 5.0);
  EXPECT_EQ(c.numerics.dzeta_deg, 5.0);
  EXPECT_EQ(c.numerics.wake_turns, 4.0);
  EXPECT_EQ(c.numerics.spanwise_panels, 24);
  EXPECT_EQ(c.numerics.spacing, solver::SpanwiseSpacing::kCosineTip);
  EXPECT_EQ(c.numerics.near_wake_deg, 30.0);
  EXPECT_EQ(c.numerics.far_wake.model, solver::FarWakeModel::kTrailers);
  EXPECT_EQ(c.numerics.far_wake.trailers, 4);
  EXPECT_FALSE(c.numerics.coupling_corrector);
  EXPECT_EQ(c.numerics.core.model, solver::CoreModel::kVatistas2);
  EXPECT_FALSE(c.numerics.core.initial_radius_chords.has_value());  // resolution-aware default
  EXPECT_EQ(c.numerics.core.lattice_radius_chords, 0.0);            // the classical lattice
  EXPECT_EQ(c.numerics.core.a1, 2.0e-4);
  EXPECT_EQ(c.run.revolutions, 10.0);
  EXPECT_EQ(c.output.every_deg, 90.0);
  EXPECT_EQ(c.output.spanwise_every_deg, 90.0);  // = every_deg
  EXPECT_FALSE(c.output.bvi);
  EXPECT_TRUE(loaded.frames.empty());
  EXPECT_TRUE(c.output.probes.empty());
}

TEST(CaseLoader, SolidityDerivedFromChordAndDzetaFromDpsi) {
  const LoadedCase loaded = Load(Replace(kValid, "  dzeta_deg: 10\n", ""));
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  // UH-60A: σ = 4 · 0.527 / (π · 8.18) = 0.08203 (docs/references.md quotes ≈ 0.082).
  EXPECT_NEAR(solver::Solidity(loaded.resolved.rotors[0]), 4 * 0.527 / (kPi * 8.18), 1e-15);
  EXPECT_NEAR(solver::Solidity(loaded.resolved.rotors[0]), 0.082, 5e-5);
  EXPECT_EQ(loaded.resolved.numerics.dzeta_deg, 5.0);  // Δζ defaults to Δψ
}

TEST(CaseLoader, WrongTypesNameKeyLineAndExpectedType) {
  LoadedCase loaded = Load(Replace(kValid, "blades: 4", "blades: four"));
  CaseError e = ErrorAt(loaded, "rotors.main.blades");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.source, "test.yaml");
  EXPECT_EQ(e.message, "expected an integer in [1, 12], got `four`");
  EXPECT_EQ(FormatCaseError(e),
            "test.yaml:4: rotors.main.blades: expected an integer in [1, 12], got `four`");

  loaded = Load(Replace(kValid, "blades: 4", "blades: 4.5"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "rotors.main.blades").message, "integer"));

  loaded = Load(Replace(kValid, "radius_m: 8.18", "radius_m: [8.18]"));
  e = ErrorAt(loaded, "rotors.main.radius_m");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.message, "expected a number > 0, got a list");

  loaded = Load(kValid + "output: {bvi: maybe}\n");
  e = ErrorAt(loaded, "output.bvi");
  EXPECT_EQ(e.line, 12);
  EXPECT_EQ(e.message, "expected true or false, got `maybe`");

  loaded = Load(kValid + "atmosphere: 1.2\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "atmosphere").message, "expected a mapping"));

  loaded = Load(kValid + "flight: {velocity_m_s: [1, 2]}\n");
  EXPECT_EQ(ErrorAt(loaded, "flight.velocity_m_s").message,
            "expected a list of 3 values [forward, side, climb], got a list of 2");

  loaded = Load(kValid + "flight: {rates_deg_s: [0, x, 0]}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "flight.rates_deg_s[1]").message, "a number or a schedule"));

  loaded = Load(
      Replace(kValid, "    omega_rad_s: 27.0\n", "    omega_rad_s: 27.0\n    hub_m: [0, 0]\n"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "rotors.main.hub_m").message, "list of 3 numbers"));
}

TEST(CaseLoader, OutOfRangeValuesNameTheRange) {
  LoadedCase loaded = Load(Replace(kValid, "radius_m: 8.18", "radius_m: -8.18"));
  EXPECT_EQ(ErrorAt(loaded, "rotors.main.radius_m").message, "expected a number > 0, got -8.18");
  loaded = Load(Replace(kValid, "blades: 4", "blades: 0"));
  EXPECT_EQ(ErrorAt(loaded, "rotors.main.blades").message,
            "expected an integer in [1, 12], got `0`");
  loaded = Load(
      Replace(kValid, "    omega_rad_s: 27.0\n", "    omega_rad_s: 27.0\n    root_cutout: 1\n"));
  EXPECT_EQ(ErrorAt(loaded, "rotors.main.root_cutout").message,
            "expected a number in [0, 1), got 1");
  loaded = Load(Replace(kValid, "dpsi_deg: 5", "dpsi_deg: .nan"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "numerics.dpsi_deg").message, "(0, 45]"));
  loaded = Load(
      Replace(kValid, "    omega_rad_s: 27.0\n", "    omega_rad_s: 27.0\n    hinge_offset: 0.3\n"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "rotors.main.hinge_offset").message, "inboard"));
}

TEST(CaseLoader, UnknownKeysSuggestTheNearestValidKey) {
  LoadedCase loaded = Load(Replace(kValid, "radius_m", "raduis_m"));
  CaseError e = ErrorAt(loaded, "rotors.main.raduis_m");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.message, "unknown key `raduis_m` (did you mean `radius_m`?)");
  EXPECT_EQ(ErrorAt(loaded, "rotors.main.radius_m").message, "missing required key `radius_m`");

  loaded = Load(kValid + "numercs: {}\n");
  EXPECT_EQ(ErrorAt(loaded, "numercs").message, "unknown key `numercs` (did you mean `numerics`?)");
  loaded = Load(kValid + "output: {frames: [{what: wake, veiw: top}]}\n");
  EXPECT_EQ(ErrorAt(loaded, "output.frames[0].veiw").message,
            "unknown key `veiw` (did you mean `view`?)");
  loaded = Load(Replace(kValid, "  dzeta_deg: 10\n", "  dzeta_deg: 10\n  core: {modle: scully}\n"));
  EXPECT_EQ(ErrorAt(loaded, "numerics.core.modle").message,
            "unknown key `modle` (did you mean `model`?)");
  loaded = Load(kValid + "maneuver: [{chanel: main.collective_deg, constant: {value: 1}}]\n");
  EXPECT_EQ(ErrorAt(loaded, "maneuver[0].chanel").message,
            "unknown key `chanel` (did you mean `channel`?)");
  loaded = Load(kValid +
                "maneuver: [{channel: main.collective_deg, ramp: {from: 0, too: 1, "
                "rate_deg_s: 5}}]\n");
  EXPECT_EQ(ErrorAt(loaded, "maneuver[0].ramp.too").message,
            "unknown key `too` (did you mean `to`?)");
  // Nothing near: the valid keys are listed instead.
  loaded = Load(kValid + "run: {zzzzzzzz: 1}\n");
  EXPECT_EQ(ErrorAt(loaded, "run.zzzzzzzz").message,
            "unknown key `zzzzzzzz` (valid keys: revolutions)");
}

TEST(CaseLoader, MissingRequiredCaseName) {
  const LoadedCase loaded = Load(Replace(kValid, "case: demo\n", "\n"));
  EXPECT_EQ(ErrorAt(loaded, "case").message, "missing required key `case`");
}

TEST(CaseLoader, ChordAndSolidityAreExclusive) {
  LoadedCase loaded =
      Load(Replace(kValid, "    chord_m: 0.527\n", "    chord_m: 0.527\n    solidity: 0.08\n"));
  const CaseError e = ErrorAt(loaded, "rotors.main.solidity");
  EXPECT_EQ(e.line, 7);
  EXPECT_TRUE(Contains(e.message, "not both")) << e.message;
  loaded = Load(Replace(kValid, "    chord_m: 0.527\n", ""));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "rotors.main").message, "`chord_m` or `solidity`"));
}

TEST(CaseLoader, ControlsMustNameExistingRotors) {
  const LoadedCase loaded = Load(kValid + "controls:\n  mian: {collective_deg: 8}\n");
  const CaseError e = ErrorAt(loaded, "controls.mian");
  EXPECT_EQ(e.line, 13);
  EXPECT_EQ(e.message, "no rotor named `mian` (did you mean `main`?)");
}

TEST(CaseLoader, BadEnumListsAllowedValues) {
  LoadedCase loaded = Load(Replace(kValid, "{mode: none}", "{mode: thurst}"));
  CaseError e = ErrorAt(loaded, "trim.mode");
  EXPECT_EQ(e.line, 11);
  EXPECT_EQ(e.message,
            "expected one of none, thrust, torque_balance, got `thurst` (did you mean `thrust`?)");
  loaded = Load(Replace(kValid, "  dzeta_deg: 10\n", "  dzeta_deg: 10\n  spacing: log\n"));
  EXPECT_EQ(ErrorAt(loaded, "numerics.spacing").message,
            "expected one of uniform, cosine, cosine_tip, got `log`");
  loaded =
      Load(Replace(kValid, "  dzeta_deg: 10\n", "  dzeta_deg: 10\n  core: {model: vatistas}\n"));
  EXPECT_EQ(ErrorAt(loaded, "numerics.core.model").message,
            "expected one of vatistas2, scully, lamb_oseen, rankine, got `vatistas` (did you mean "
            "`vatistas2`?)");
}

TEST(CaseLoader, WakeGridMustLineUpWithTimeSteps) {
  LoadedCase loaded = Load(Replace(kValid, "dzeta_deg: 10", "dzeta_deg: 7.5"));
  CaseError e = ErrorAt(loaded, "numerics.dzeta_deg");
  EXPECT_EQ(e.line, 10);
  EXPECT_EQ(e.message, "must be an integer multiple of dpsi_deg = 5 (got 1.5 × dpsi_deg)");
  loaded =
      Load(Replace(Replace(kValid, "dpsi_deg: 5", "dpsi_deg: 7"), "dzeta_deg: 10", "dzeta_deg: 7"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "numerics.dpsi_deg").message, "must divide 360"));
  loaded =
      Load(Replace(kValid, "dzeta_deg: 10", "dzeta_deg: 35"));  // 7 Δψ, but 360/35 is not whole
  EXPECT_EQ(ErrorAt(loaded, "numerics.dzeta_deg").message, "must divide 360");
  loaded = Load(Replace(kValid, "dzeta_deg: 10", "dzeta_deg: 10\n  wake_turns: 2.01"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "numerics.wake_turns").message, "whole number"));
  loaded = Load(kValid + "output: {every_deg: 12}\n");
  EXPECT_EQ(ErrorAt(loaded, "output.every_deg").message,
            "must be a multiple of numerics.dpsi_deg = 5");
  // 2.5° steps: decimal inputs still count as whole multiples.
  loaded = Load(
      Replace(Replace(kValid, "dpsi_deg: 5", "dpsi_deg: 2.5"), "dzeta_deg: 10", "dzeta_deg: 7.5"));
  EXPECT_TRUE(loaded.ok()) << AllErrors(loaded);
}

TEST(CaseLoader, CollectsEveryErrorWithItsLine) {
  const std::string yaml =
      "case: demo\n"                                               // 1
      "rotors:\n"                                                  // 2
      "  - name: main\n"                                           // 3
      "    blades: 40\n"                                           // 4
      "    radius_m: 8.18\n"                                       // 5
      "    chord_m: 0.527\n"                                       // 6
      "    omega_rad_s: fast\n"                                    // 7
      "trim: {mode: torque_balance, thrust_coefficient: 0.008}\n"  // 8
      "run: {revolutons: 3}\n";                                    // 9
  const LoadedCase loaded = Load(yaml);
  ASSERT_EQ(loaded.errors.size(), 4u) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].line, 4);
  EXPECT_EQ(loaded.errors[0].key, "rotors.main.blades");
  EXPECT_EQ(loaded.errors[1].line, 7);
  EXPECT_EQ(loaded.errors[1].key, "rotors.main.omega_rad_s");
  EXPECT_EQ(loaded.errors[2].line, 8);
  EXPECT_EQ(loaded.errors[2].key, "trim.mode");
  EXPECT_TRUE(Contains(loaded.errors[2].message, "exactly 2 rotors"));
  EXPECT_EQ(loaded.errors[3].line, 9);
  EXPECT_EQ(loaded.errors[3].message, "unknown key `revolutons` (did you mean `revolutions`?)");
}

TEST(CaseLoader, FileErrorsNameTheFileAndLine) {
  const std::string path = kCases + "/misspelt.yaml";
  const LoadedCase loaded = LoadCaseFile(path);
  const CaseError e = ErrorAt(loaded, "rotors.main.raduis_m");
  EXPECT_EQ(FormatCaseError(e),
            path + ":6: rotors.main.raduis_m: unknown key `raduis_m` (did you mean `radius_m`?)");
  const LoadedCase missing = LoadCaseFile(kCases + "/no_such_case.yaml");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_TRUE(Contains(missing.errors[0].message, "cannot open"));
}

TEST(CaseLoader, YamlSyntaxErrorGivesLine) {
  const LoadedCase loaded = Load("case: demo\nrotors: [\n  {name: main\n");
  ASSERT_EQ(loaded.errors.size(), 1u);
  EXPECT_GT(loaded.errors[0].line, 1);
  EXPECT_TRUE(Contains(loaded.errors[0].message, "not valid YAML"));
}

TEST(CaseLoader, TrimNeedsTargetAndTwoCounterRotatingRotorsForTorqueBalance) {
  LoadedCase loaded = Load(Replace(kValid, "{mode: none}", "{mode: thrust}"));
  EXPECT_EQ(ErrorAt(loaded, "trim.thrust_coefficient").message,
            "missing required key `thrust_coefficient`");
  const std::string coaxial =
      Replace(kValid, "  - name: main\n",
              "  - {name: upper, blades: 2, radius_m: 3.81, solidity: 0.048, omega_rad_s: 27.0}\n"
              "  - name: main\n");
  loaded =
      Load(Replace(coaxial, "{mode: none}", "{mode: torque_balance, thrust_coefficient: 0.008}"));
  EXPECT_TRUE(Contains(ErrorAt(loaded, "trim.mode").message, "opposite senses"));
  loaded = Load(Replace(Replace(coaxial, "omega_rad_s: 27.0}", "omega_rad_s: 27.0, rotation: cw}"),
                        "{mode: none}", "{mode: torque_balance, thrust_coefficient: 0.008}"));
  EXPECT_TRUE(loaded.ok()) << AllErrors(loaded);
}

TEST(CaseLoader, RotorNamesAreUniqueIdentifiers) {
  LoadedCase loaded = Load(Replace(kValid, "  - name: main\n",
                                   "  - {name: main, blades: 2, radius_m: 1, chord_m: 0.1, "
                                   "omega_rad_s: 40}\n  - name: main\n"));
  EXPECT_TRUE(Contains(AllErrors(loaded), "duplicate rotor name `main`"));
  loaded = Load(Replace(kValid, "name: main", "name: main.rotor"));
  EXPECT_FALSE(loaded.ok());
  loaded = Load(Replace(kValid, "name: main", "name: flight"));
  EXPECT_TRUE(Contains(AllErrors(loaded), "reserved"));
}

TEST(CaseLoader, ManeuverChannelsAreValidatedWithSuggestions) {
  LoadedCase loaded =
      Load(kValid + "maneuver:\n  - {channel: main.colective_deg, constant: {value: 1}}\n");
  CaseError e = ErrorAt(loaded, "maneuver[0].channel");
  EXPECT_EQ(e.line, 13);
  EXPECT_EQ(e.message,
            "unknown channel `main.colective_deg` (did you mean `main.collective_deg`?)");
  loaded = Load(kValid + "maneuver:\n  - {channel: flight.rates_deg_s.x, constant: {value: 1}}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "maneuver[0].channel").message, "flight.rates_deg_s."));
  loaded = Load(kValid + "maneuver:\n  - {channel: main.collective_deg}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "maneuver[0]").message, "ramp"));
  loaded = Load(kValid +
                "maneuver:\n  - {channel: main.collective_deg, constant: {value: 1}, ramp: {}}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "maneuver[0].ramp").message, "one schedule kind"));
  loaded = Load(kValid + "maneuver:\n  - {roll: {max_bank_deg: 95}}\n");
  EXPECT_EQ(ErrorAt(loaded, "maneuver[0].roll.max_bank_deg").message,
            "expected a number in (0, 90), got 95");
  loaded =
      Load(kValid + "maneuver:\n  - {channel: main.collective_deg, ramp: {from: 0, to: 12}}\n");
  EXPECT_EQ(ErrorAt(loaded, "maneuver[0].ramp.rate_deg_s").message,
            "missing required key `rate_deg_s`");
  loaded = Load(kValid +
                "maneuver:\n  - {channel: main.collective_deg, pulses: {amplitude: 1, "
                "width_s: 0.5, count: 2}}\n");
  EXPECT_EQ(ErrorAt(loaded, "maneuver[0].pulses.period_s").message,
            "missing required key `period_s`");
}

TEST(CaseLoader, TableFilesAreReadAndCheckedAtLoad) {
  LoadedCase loaded = Load(kValid +
                           "maneuver:\n  - {channel: flight.rates_deg_s.p, table: "
                           "{file: roll_rate.csv, column: p_deg}}\n");
  CaseError e = ErrorAt(loaded, "maneuver[0].table.file");
  EXPECT_TRUE(Contains(e.message, "p_deg")) << e.message;
  loaded = Load(kValid +
                "maneuver:\n  - {channel: flight.rates_deg_s.p, table: "
                "{file: missing.csv, column: p_deg_s}}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "maneuver[0].table.file").message, "missing.csv"));
}

TEST(CaseLoader, ProbesCheckTheirGeometry) {
  LoadedCase loaded =
      Load(kValid + "output:\n  probes:\n    - {name: p, type: point, point: [0, 0, 0], n: 3}\n");
  EXPECT_EQ(ErrorAt(loaded, "output.probes.p.n").message,
            "`n` does not apply to a point probe (it takes point)");
  loaded = Load(kValid +
                "output:\n  probes:\n    - {name: s, type: plane, origin: [0, 0, 0], "
                "u: [1, 0, 0], v: [2, 0, 0], nu: 3, nv: 3}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "output.probes.s.v").message, "parallel"));
  loaded = Load(kValid +
                "output:\n  probes:\n    - {name: r, type: line, from: [0, 0, 0], "
                "to: [1, 0, 0], n: 5, rotor: tail}\n");
  EXPECT_TRUE(Contains(ErrorAt(loaded, "output.probes.r.rotor").message, "no rotor named `tail`"));
}

TEST(CaseLoader, DuplicateKeysAreErrors) {
  const LoadedCase loaded = Load(kValid + "run: {revolutions: 3, revolutions: 4}\n");
  EXPECT_EQ(ErrorAt(loaded, "run.revolutions").message, "duplicate key `revolutions`");
}

TEST(CaseLoader, NullGroundMeansNoGround) {
  LoadedCase loaded = Load(kValid + "ground: ~\n");
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_FALSE(loaded.resolved.ground.has_value());
  loaded = Load(kValid + "ground: {height_m: 0}\n");
  EXPECT_EQ(ErrorAt(loaded, "ground.height_m").message, "expected a number > 0, got 0");
}

TEST(CaseLoader, MeasuredRevolutionsMayNotExceedThoseRun) {
  // trim.measured_revolutions (docs/case-files.md): 1 … revolutions_per_iteration.
  LoadedCase loaded = Load(Replace(kValid, "trim: {mode: none}\n",
                                   "trim: {mode: none, revolutions_per_iteration: 2, "
                                   "measured_revolutions: 3}\n"));
  EXPECT_EQ(ErrorAt(loaded, "trim.measured_revolutions").message,
            "must not exceed revolutions_per_iteration (2)");
}

TEST(CaseLoader, BiotSavartOptionsAreReadAndChecked) {
  // numerics.biot_savart (docs/case-files.md): enums by name, θ in (0, 1], order 0…3.
  LoadedCase loaded = Load(Replace(
      kValid, "  dzeta_deg: 10\n",
      "  dzeta_deg: 10\n  biot_savart: {method: tree, precision: single, tree_opening_angle: 0.4, "
      "tree_tolerance: 5.0e-5, multipole_order: 2}\n"));
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  const solver::FieldOptions& f = loaded.resolved.numerics.biot_savart;
  EXPECT_EQ(f.method, solver::FieldMethod::kTree);
  EXPECT_EQ(f.precision, solver::FieldPrecision::kSingle);
  EXPECT_EQ(f.tree_opening_angle, 0.4);
  EXPECT_EQ(f.tree_tolerance, 5.0e-5);
  EXPECT_EQ(f.multipole_order, 2);
  loaded = Load(kValid);
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  EXPECT_EQ(loaded.resolved.numerics.biot_savart.method, solver::FieldMethod::kAuto);
  loaded = Load(Replace(kValid, "  dzeta_deg: 10\n",
                        "  dzeta_deg: 10\n  biot_savart: {method: fmm, tree_opening_angle: 0}\n"));
  EXPECT_EQ(ErrorAt(loaded, "numerics.biot_savart.method").message,
            "expected one of auto, direct, tree, got `fmm`");
  EXPECT_EQ(ErrorAt(loaded, "numerics.biot_savart.tree_opening_angle").message,
            "expected a number in (0, 1], got 0");
  loaded = Load(Replace(kValid, "  dzeta_deg: 10\n",
                        "  dzeta_deg: 10\n  biot_savart: {tree_tolerance: 1.5}\n"));
  EXPECT_EQ(ErrorAt(loaded, "numerics.biot_savart.tree_tolerance").message,
            "expected a number in [0, 1), got 1.5");
}

// The whole-case checks of solver::ValidateCase and of output.frames, located in the file: the
// key's own line where the file gives it, a --set argument where that put it there.
TEST(CaseLoader, WholeCaseChecksNameTheLineOfTheKey) {
  LoadedCase loaded = Load(
      Replace(kValid, "    omega_rad_s: 27.0\n", "    omega_rad_s: 27.0\n    airfoil: sc1095\n"));
  CaseError e = ErrorAt(loaded, "rotors.main.airfoil");
  EXPECT_EQ(e.line, 8);
  EXPECT_TRUE(Contains(e.message, "allowed: naca0012")) << e.message;
  loaded = Load(kValid + "output:\n  frames:\n    - {what: wake}\n    - {what: directivity}\n");
  e = ErrorAt(loaded, "output.frames[1].what");
  EXPECT_EQ(e.line, 15);
  EXPECT_TRUE(Contains(e.message, "output.bvi: true")) << e.message;
  // A figure of the finished run's files cannot be drawn during it (figure_kind.h).
  loaded = Load(kValid + "output:\n  frames:\n    - {what: profile}\n");
  e = ErrorAt(loaded, "output.frames[0].what");
  EXPECT_TRUE(Contains(e.message, "rotorwake render --what profile")) << e.message;
  loaded = LoadCaseText(kValid, "test.yaml", kCases, {"rotors.main.airfoil=sc1095"});
  e = ErrorAt(loaded, "rotors.main.airfoil");
  EXPECT_EQ(e.source, "--set rotors.main.airfoil=sc1095");
}

// A second YAML document is refused, not silently ignored.
TEST(CaseLoader, ASecondYamlDocumentIsAnError) {
  const LoadedCase loaded = Load(kValid + "---\ncase: other\n");
  ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
  EXPECT_TRUE(Contains(loaded.errors[0].message, "holds 2 YAML documents")) << AllErrors(loaded);
  EXPECT_EQ(loaded.errors[0].line, 13);
}

// Text the YAML parser makes no progress on (a flow indicator where a node should start) is
// refused on its line, rather than read as empty documents forever.
TEST(CaseLoader, AStrayCommaIsInvalidYamlNotAnEndlessParse) {
  for (const std::string& text : std::vector<std::string>{",", "# note\n, a\n"}) {
    const LoadedCase loaded = Load(text);
    ASSERT_EQ(loaded.errors.size(), 1u) << AllErrors(loaded);
    EXPECT_TRUE(Contains(loaded.errors[0].message, "not valid YAML")) << AllErrors(loaded);
    EXPECT_TRUE(Contains(loaded.errors[0].message, "`,`")) << AllErrors(loaded);
  }
  EXPECT_EQ(Load("# note\n, a\n").errors[0].line, 2);
}

// Valid but outside the models: a supersonic advancing tip (here the speed of sound of a unit
// slip) and an atmosphere no rotor flies in are warnings on their lines; the case still loads.
TEST(CaseLoader, SupersonicTipAndUnearthlyAtmosphereAreWarnings) {
  const LoadedCase loaded =
      Load(kValid + "atmosphere: {speed_of_sound_m_s: 0.001, density_kg_m3: 1.225}\n");
  ASSERT_TRUE(loaded.ok()) << AllErrors(loaded);
  ASSERT_EQ(loaded.warnings.size(), 2u);
  EXPECT_EQ(loaded.warnings[0].key, "rotors.main.omega_rad_s");
  EXPECT_EQ(loaded.warnings[0].line, 7);
  EXPECT_TRUE(Contains(loaded.warnings[0].message, "advancing tip Mach number 220"))
      << loaded.warnings[0].message;
  EXPECT_EQ(loaded.warnings[1].key, "atmosphere.speed_of_sound_m_s");
  EXPECT_TRUE(Load(kValid).warnings.empty());
}

}  // namespace
}  // namespace rotorwake::cli

#include "case_loader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "c81_table.h"
#include "case_overrides.h"
#include "number_format.h"
#include "read_file.h"
#include "rotorwake/solver/case_validation.h"
#include "run_directory.h"
#include "schedule_reader.h"
#include "suggest.h"
#include "yaml_reader.h"

namespace rotorwake::cli {
namespace {

namespace fs = std::filesystem;

// Where each YAML document of a text starts. Not YAML::LoadAll: in yaml-cpp 0.7 it never returns
// on some invalid text (a lone `,`: the parser hands back the same empty document without
// consuming the token, again and again, allocating each time; yaml-cpp bug 1040). Here a document
// that starts where the one before it did ends the count, and the text is refused as invalid.
struct DocumentStarts {
  std::vector<YAML::Mark> starts;
  std::vector<YAML::Mark> roots;  // where each document's first node is (its line in messages)
  bool stuck = false;  // the last two starts are at one position: the parser made no progress
};

DocumentStarts FindDocuments(const std::string& text) {
  class Handler final : public YAML::EventHandler {
   public:
    explicit Handler(DocumentStarts* documents) : documents_(documents) {}
    void OnDocumentStart(const YAML::Mark& mark) override {
      documents_->starts.push_back(mark);
      documents_->roots.push_back(mark);
      at_root_ = true;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  const std::string&) override {
      Node(mark);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
      Node(mark);
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
      Node(mark);
    }
    void OnMapEnd() override {}

   private:
    void Node(const YAML::Mark& mark) {
      if (at_root_) documents_->roots.back() = mark;
      at_root_ = false;
    }
    DocumentStarts* documents_;
    bool at_root_ = false;
  };
  DocumentStarts documents;
  std::istringstream in(text);
  YAML::Parser parser(in);
  Handler handler(&documents);
  while (parser.HandleNextDocument(handler)) {
    const std::size_t n = documents.starts.size();
    if (n >= 2 && documents.starts[n - 1].pos <= documents.starts[n - 2].pos) {
      documents.stuck = true;
      break;
    }
  }
  return documents;
}
using solver::Case;

constexpr double kPi = std::numbers::pi;
// The most points of one plane probe (a 1000 × 1000 grid): beyond it a probe's samples would
// take more memory than the wake.
constexpr long long kMaxPlanePoints = 1'000'000;

// Names that become output column prefixes and file names: a letter, then letters, digits, '_'
// or '-' (no '.', which separates keys and columns).
bool IsIdentifier(std::string_view name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name.front()))) return false;
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

// a / b is a whole number ≥ 1 (up to rounding of decimal inputs such as 2.5).
bool IsWholeMultiple(double a, double b) {
  if (!(b > 0.0) || !(a > 0.0)) return false;
  const double ratio = a / b;
  return std::round(ratio) >= 1.0 && std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
}

// Everything the section readers share.
struct Context {
  CaseDiagnostics* diagnostics;
  fs::path base_dir;
  Case* result;
  std::vector<FrameCase>* frames;
};

std::vector<std::string> RotorNames(const Case& c) {
  std::vector<std::string> names;
  for (const solver::RotorCase& rotor : c.rotors) names.push_back(rotor.name);
  return names;
}

int FindRotor(const Case& c, std::string_view name) {
  for (std::size_t i = 0; i < c.rotors.size(); ++i) {
    if (c.rotors[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Reads the items of a list key; null or absent is an empty list.
template <class ReadItem>
void ForEachItem(MapReader& parent, std::string_view key, ReadItem read_item) {
  const YAML::Node list = parent.Find(key);
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence()) {
    parent.Error(key, "expected a list, got " + DescribeNode(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    read_item(item, ItemPath(parent.KeyPath(key), item, i));
  }
}

void ReadName(MapReader& m, std::string_view what, std::vector<std::string>* taken,
              std::string* name) {
  if (!m.Require("name") || !m.Read("name", name)) return;
  if (!IsIdentifier(*name)) {
    m.Error("name", std::string(what) +
                        " names start with a letter and hold only letters, digits, `_` and `-`");
  }
  for (const std::string& other : *taken) {
    if (other == *name) m.Error("name", "duplicate " + std::string(what) + " name " + Quote(*name));
  }
  taken->push_back(*name);
}

void ReadAtmosphere(MapReader& top, Context& ctx) {
  MapReader m(top.Find("atmosphere"), "atmosphere", ctx.diagnostics);
  solver::AtmosphereCase& a = ctx.result->atmosphere;
  m.Read("density_kg_m3", &a.density_kg_m3, NumberRange::Positive());
  m.Read("speed_of_sound_m_s", &a.speed_of_sound_m_s, NumberRange::Positive());
  m.Read("kinematic_viscosity_m2_s", &a.kinematic_viscosity_m2_s, NumberRange::Positive());
  m.Finish();
}

// One section of `airfoil:`: {c81: FILE} or {name: naca0012}, with from_r in a list.
void ReadAirfoilSection(MapReader& m, Context& ctx, bool in_list, solver::AirfoilSection* s) {
  if (in_list && m.Require("from_r"))
    m.Read("from_r", &s->from_r, NumberRange::FromBelow(0.0, 1.0));
  if (m.Has("c81") && m.Has("name")) {
    m.Error("name", "give c81 (a table file) or name (a built-in airfoil), not both");
  } else if (m.Has("c81")) {
    std::string file;
    if (m.Read("c81", &file)) {
      s->c81_file = AbsoluteInputPath(ctx.base_dir, file);
      solver::AirfoilTable table;
      Status status = ReadC81File(s->c81_file, &table);
      if (!status.ok()) {
        m.Error("c81", status.message());
      } else {
        s->name = table.name;
        s->table = std::make_shared<const solver::AirfoilTable>(std::move(table));
      }
    }
  } else if (m.Read("name", &s->name) && !IsIdentifier(s->name)) {
    m.Error("name", "expected an airfoil name such as naca0012, got " + Quote(s->name));
  }
  if (m.Has("beddoes") && !m.Has("c81")) {
    m.Error("beddoes", "given Beddoes parameters replace a C81 table's fit: give c81 too");
  }
  // Ranges and order: solver::ValidateCase (rotors.X.airfoil.beddoes[j].KEY).
  ForEachItem(m, "beddoes", [&](const YAML::Node& item, const std::string& path) {
    MapReader b(item, path, ctx.diagnostics);
    if (!b.is_map()) return;
    solver::GivenBeddoesParameters g;
    for (const auto& [key, value] :
         {std::pair{"mach", &g.mach}, std::pair{"alpha0_deg", &g.alpha0_deg},
          std::pair{"cn_alpha_per_rad", &g.cn_alpha_per_rad}, std::pair{"cd0", &g.cd0}}) {
      if (b.Require(key)) b.Read(key, value);
    }
    b.Finish();
    s->beddoes.push_back(g);
  });
  m.Finish();
}

// airfoil: naca0012 | {c81: FILE} | [{from_r: 0, …}, {from_r: 0.8, …}] (docs/case-files.md).
void ReadAirfoil(MapReader& rotor, Context& ctx, solver::RotorCase* r) {
  const YAML::Node node = rotor.Find("airfoil");
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = rotor.KeyPath("airfoil");
  if (node.IsScalar()) {
    std::string name;
    if (rotor.Read("airfoil", &name) && !IsIdentifier(name)) {
      rotor.Error("airfoil",
                  "expected a built-in airfoil name such as naca0012, a mapping "
                  "{c81: FILE} or a list of sections, got " +
                      Quote(name));
    }
    r->airfoil = {solver::BuiltInAirfoil(name)};
  } else if (node.IsMap()) {
    MapReader m(node, path, ctx.diagnostics);
    r->airfoil = {solver::AirfoilSection{}};
    ReadAirfoilSection(m, ctx, false, &r->airfoil[0]);
  } else if (node.IsSequence() && node.size() > 0) {
    r->airfoil.assign(node.size(), solver::AirfoilSection{});
    for (std::size_t i = 0; i < node.size(); ++i) {
      MapReader m(node[i], path + "[" + std::to_string(i) + "]", ctx.diagnostics);
      if (!m.is_map()) {
        ctx.diagnostics->Error(node[i], m.path(),
                               "expected a section {from_r: …, c81: FILE} or "
                               "{from_r: …, name: naca0012}, got " +
                                   DescribeNode(node[i]));
        continue;
      }
      ReadAirfoilSection(m, ctx, true, &r->airfoil[i]);
    }
  } else {
    rotor.Error("airfoil", "expected an airfoil name, {c81: FILE} or a list of sections, got " +
                               DescribeNode(node));
  }
}

void ReadRotor(const YAML::Node& item, const std::string& path, Context& ctx,
               std::vector<std::string>* names) {
  MapReader m(item, path, ctx.diagnostics);
  if (!m.is_map()) return;
  solver::RotorCase r;
  ReadName(m, "rotor", names, &r.name);
  if (r.name == "flight") m.Error("name", "`flight` is reserved for the flight channels");
  const bool blades_ok = m.Require("blades") && m.Read("blades", &r.blades, IntRange{1, 12});
  const bool radius_ok =
      m.Require("radius_m") && m.Read("radius_m", &r.radius_m, NumberRange::Positive());
  // σ = N_b c / (π R): one of the two is given, the other derived below.
  const bool has_chord = m.Has("chord_m"), has_solidity = m.Has("solidity");
  bool chord_ok = false, solidity_ok = false;
  double solidity = 0.0;
  if (has_chord && has_solidity) {
    m.Error("solidity", "give chord_m or solidity, not both (σ = N_b c / (π R) ties them)");
  } else if (has_chord) {
    chord_ok = m.Read("chord_m", &r.chord_m, NumberRange::Positive());
  } else if (has_solidity) {
    solidity_ok = m.Read("solidity", &solidity, NumberRange::Open(0.0, 1.0));
  } else {
    ctx.diagnostics->Error(item, path, "missing `chord_m` or `solidity` (give one of the two)");
  }
  m.Read("taper_ratio", &r.taper_ratio, NumberRange::AboveUpTo(0.0, 10.0));
  const bool cutout_ok = m.Read("root_cutout", &r.root_cutout, NumberRange::FromBelow(0.0, 1.0)) ||
                         !m.Has("root_cutout");
  m.Read("twist_deg", &r.twist_deg, NumberRange::Closed(-45.0, 45.0));
  if (m.Require("omega_rad_s")) m.Read("omega_rad_s", &r.omega_rad_s, NumberRange::Positive());
  m.ReadEnumKey("rotation", &r.rotation);
  if (m.Read("hinge_offset", &r.hinge_offset, NumberRange::FromBelow(0.0, 0.5)) && cutout_ok &&
      r.hinge_offset > r.root_cutout) {
    m.Error("hinge_offset", "the flap hinge must lie inboard of the root cut-out (root_cutout = " +
                                FormatShortestDouble(r.root_cutout) + ")");
  }
  m.Read("lock_number", &r.lock_number, NumberRange::AboveUpTo(0.0, 100.0));
  m.Read("flap_frequency", &r.flap_frequency, NumberRange::Closed(1.0, 3.0));
  ReadAirfoil(m, ctx, &r);
  m.Read("hub_m", &r.hub_m);
  m.Read("shaft_tilt_deg", &r.shaft_tilt_deg, NumberRange::Closed(-90.0, 90.0));
  m.Finish();
  if (blades_ok && radius_ok) {
    if (solidity_ok) r.chord_m = solidity * kPi * r.radius_m / r.blades;
    const double span_m = r.radius_m * (1.0 - r.root_cutout);
    if ((chord_ok || solidity_ok) && cutout_ok && r.chord_m >= span_m) {
      m.Error(chord_ok ? "chord_m" : "solidity", "the chord (" + FormatShortestDouble(r.chord_m) +
                                                     " m) must be smaller than the blade span (" +
                                                     FormatShortestDouble(span_m) + " m)");
    }
  }
  ctx.result->rotors.push_back(std::move(r));
}

void ReadRotors(MapReader& top, Context& ctx) {
  if (!top.Require("rotors")) return;
  const YAML::Node list = top.Find("rotors");
  if (!list.IsSequence() || list.size() == 0) {
    top.Error("rotors", "expected a list of rotors (- name: main …), got " + DescribeNode(list));
    return;
  }
  std::vector<std::string> names;
  ForEachItem(top, "rotors", [&](const YAML::Node& item, const std::string& path) {
    ReadRotor(item, path, ctx, &names);
  });
}

void ReadControls(MapReader& top, Context& ctx) {
  Case& c = *ctx.result;
  for (const solver::RotorCase& rotor : c.rotors) {
    solver::RotorControlsCase controls;
    controls.rotor = rotor.name;
    c.controls.push_back(std::move(controls));
  }
  const YAML::Node node = top.Find("controls");
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap()) {
    top.Error("controls",
              "expected a mapping of rotor names to controls, got " + DescribeNode(node));
    return;
  }
  const std::vector<std::string> rotor_names = RotorNames(c);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
    const std::string path = "controls." + name;
    const int index = FindRotor(c, name);
    if (index < 0) {
      std::string message = "no rotor named " + Quote(name);
      if (const auto nearest = NearestName(name, rotor_names)) {
        message += " (did you mean " + Quote(*nearest) + "?)";
      } else {
        message += " (rotors: " + JoinNames(rotor_names) + ")";
      }
      ctx.diagnostics->Error(it->first, path, std::move(message));
      continue;
    }
    MapReader m(it->second, path, ctx.diagnostics);
    solver::RotorControlsCase& controls = c.controls[static_cast<std::size_t>(index)];
    const std::pair<std::string_view, solver::ScheduledValue*> channels[] = {
        {"collective_deg", &controls.collective_deg},
        {"cyclic_c_deg", &controls.cyclic_c_deg},
        {"cyclic_s_deg", &controls.cyclic_s_deg}};
    for (const auto& [key, channel] : channels) {
      const YAML::Node value = m.Find(key);
      if (!value.IsDefined()) continue;
      if (auto read = ReadScheduledValue(value, m.KeyPath(key), ctx.base_dir, ctx.diagnostics)) {
        *channel = std::move(*read);
      }
    }
    m.Finish();
  }
}

void ReadFlight(MapReader& top, Context& ctx) {
  MapReader m(top.Find("flight"), "flight", ctx.diagnostics);
  solver::FlightCase& f = ctx.result->flight;
  const std::tuple<std::string_view, std::array<solver::ScheduledValue, 3>*, std::string_view>
      vectors[] = {{"velocity_m_s", &f.velocity_m_s, "[forward, side, climb]"},
                   {"attitude_deg", &f.attitude_deg, "[roll, pitch, yaw]"},
                   {"rates_deg_s", &f.rates_deg_s, "[p, q, r]"}};
  for (const auto& [key, vector, meaning] : vectors) {
    const YAML::Node value = m.Find(key);
    if (!value.IsDefined()) continue;
    if (!value.IsSequence() || value.size() != 3) {
      const std::string got =
          value.IsSequence() ? "a list of " + std::to_string(value.size()) : DescribeNode(value);
      m.Error(key, "expected a list of 3 values " + std::string(meaning) + ", got " + got);
      continue;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string path = m.KeyPath(key) + "[" + std::to_string(i) + "]";
      if (auto read = ReadScheduledValue(value[i], path, ctx.base_dir, ctx.diagnostics)) {
        (*vector)[i] = std::move(*read);
      }
    }
  }
  m.Finish();
}

void ReadGround(MapReader& top, Context& ctx) {
  const YAML::Node node = top.Find("ground");
  if (!node.IsDefined() || node.IsNull()) return;  // no ground
  MapReader m(node, "ground", ctx.diagnostics);
  if (!m.is_map()) return;
  solver::GroundCase g;
  if (m.Require("height_m")) m.Read("height_m", &g.height_m, NumberRange::Positive());
  m.Finish();
  ctx.result->ground = g;
}

void ReadTrim(MapReader& top, Context& ctx) {
  MapReader m(top.Find("trim"), "trim", ctx.diagnostics);
  solver::TrimCase& t = ctx.result->trim;
  const bool mode_ok = m.ReadEnumKey("mode", &t.mode) || !m.Has("mode");
  if (t.mode != solver::TrimMode::kNone ? m.Require("thrust_coefficient")
                                        : m.Has("thrust_coefficient")) {
    m.Read("thrust_coefficient", &t.thrust_coefficient, NumberRange::Open(0.0, 0.1));
  }
  m.Read("tolerance", &t.tolerance, NumberRange::Positive());
  m.Read("flapping_tolerance_deg", &t.flapping_tolerance_deg, NumberRange::Positive());
  m.Read("max_iterations", &t.max_iterations, IntRange{1, 1000});
  m.Read("revolutions_per_iteration", &t.revolutions_per_iteration, IntRange{1, 100});
  if (m.Read("measured_revolutions", &t.measured_revolutions, IntRange{1, 100}) &&
      t.measured_revolutions > t.revolutions_per_iteration) {
    m.Error("measured_revolutions", "must not exceed revolutions_per_iteration (" +
                                        std::to_string(t.revolutions_per_iteration) + ")");
  }
  m.ReadEnumKey("during_maneuver", &t.during_maneuver);
  m.Read("retrim_every_deg", &t.retrim_every_deg, NumberRange::AboveUpTo(0.0, 3600.0));
  const std::vector<solver::RotorCase>& rotors = ctx.result->rotors;
  if (mode_ok && t.mode == solver::TrimMode::kTorqueBalance && !rotors.empty()) {
    if (rotors.size() != 2) {
      m.Error("mode", "torque_balance needs exactly 2 rotors (seed eqs. 2.87–2.89), the case has " +
                          std::to_string(rotors.size()));
    } else if (rotors[0].rotation == rotors[1].rotation) {
      m.Error("mode", "torque_balance needs the two rotors to turn in opposite senses");
    }
  }
  m.Finish();
}

void ReadNumerics(MapReader& top, Context& ctx) {
  MapReader m(top.Find("numerics"), "numerics", ctx.diagnostics);
  solver::NumericsCase& n = ctx.result->numerics;
  const bool dpsi_ok =
      m.Read("dpsi_deg", &n.dpsi_deg, NumberRange::AboveUpTo(0.0, 45.0)) || !m.Has("dpsi_deg");
  // Δζ defaults to Δψ, so that changing only dpsi_deg (e.g. by --set) stays consistent.
  const bool dzeta_given = m.Has("dzeta_deg");
  n.dzeta_deg = n.dpsi_deg;
  const bool dzeta_ok =
      m.Read("dzeta_deg", &n.dzeta_deg, NumberRange::AboveUpTo(0.0, 90.0)) || !dzeta_given;
  const bool turns_ok = m.Read("wake_turns", &n.wake_turns, NumberRange::AboveUpTo(0.0, 1000.0)) ||
                        !m.Has("wake_turns");
  m.Read("spanwise_panels", &n.spanwise_panels, IntRange{1, 500});
  m.ReadEnumKey("spacing", &n.spacing);
  m.Read("near_wake_deg", &n.near_wake_deg, NumberRange::FromBelow(0.0, 360.0));
  MapReader far(m.Find("far_wake"), m.KeyPath("far_wake"), ctx.diagnostics);
  far.ReadEnumKey("model", &n.far_wake.model);
  far.Read("trailers", &n.far_wake.trailers, IntRange{2, 64});
  far.Finish();
  m.Read("coupling_corrector", &n.coupling_corrector);
  MapReader core(m.Find("core"), m.KeyPath("core"), ctx.diagnostics);
  core.ReadEnumKey("model", &n.core.model);
  if (double rc = 0.0; core.Read("initial_radius_chords", &rc, NumberRange::AboveUpTo(0.0, 1.0))) {
    n.core.initial_radius_chords = rc;
  }
  core.Read("a1", &n.core.a1, NumberRange::NonNegative());
  // 0 is the classical, undesingularised Weissinger-L (its control points are off every segment).
  core.Read("lattice_radius_chords", &n.core.lattice_radius_chords, NumberRange::Closed(0.0, 1.0));
  core.Finish();
  MapReader field(m.Find("biot_savart"), m.KeyPath("biot_savart"), ctx.diagnostics);
  field.ReadEnumKey("method", &n.biot_savart.method);
  field.ReadEnumKey("precision", &n.biot_savart.precision);
  field.Read("tree_opening_angle", &n.biot_savart.tree_opening_angle,
             NumberRange::AboveUpTo(0.0, 1.0));
  field.Read("tree_tolerance", &n.biot_savart.tree_tolerance, NumberRange::FromBelow(0.0, 1.0));
  field.Read("multipole_order", &n.biot_savart.multipole_order, IntRange{0, 3});
  field.Finish();
  // The wake grid (seed §2.5.1): whole steps per revolution, Δζ a whole number of Δψ so the wake
  // ages line up with time levels, and a whole number of Δζ segments along the wake.
  if (dpsi_ok && !IsWholeMultiple(360.0, n.dpsi_deg)) {
    m.Error("dpsi_deg", "must divide 360 (360 / " + FormatShortestDouble(n.dpsi_deg) + " = " +
                            FormatShortestDouble(360.0 / n.dpsi_deg) + " steps per revolution)");
  }
  if (dpsi_ok && dzeta_ok) {
    if (!IsWholeMultiple(n.dzeta_deg, n.dpsi_deg)) {
      m.Error("dzeta_deg",
              "must be an integer multiple of dpsi_deg = " + FormatShortestDouble(n.dpsi_deg) +
                  " (got " + FormatShortestDouble(n.dzeta_deg / n.dpsi_deg) + " × dpsi_deg)");
    } else if (!IsWholeMultiple(360.0, n.dzeta_deg)) {
      m.Error("dzeta_deg", "must divide 360");
    } else if (turns_ok && !IsWholeMultiple(n.wake_turns * 360.0, n.dzeta_deg)) {
      m.Error("wake_turns", "must span a whole number of dzeta_deg segments (" +
                                FormatShortestDouble(n.wake_turns * 360.0 / n.dzeta_deg) + ")");
    }
  }
  m.Finish();
}

void ReadRun(MapReader& top, Context& ctx) {
  MapReader m(top.Find("run"), "run", ctx.diagnostics);
  m.Read("revolutions", &ctx.result->run.revolutions, NumberRange::AboveUpTo(0.0, 1e5));
  m.Finish();
}

// An output cadence: positive and a whole number of time steps.
bool ReadCadence(MapReader& m, std::string_view key, double dpsi_deg, double* every_deg) {
  if (!m.Read(key, every_deg, NumberRange::Positive())) return false;
  if (!IsWholeMultiple(*every_deg, dpsi_deg)) {
    m.Error(key, "must be a multiple of numerics.dpsi_deg = " + FormatShortestDouble(dpsi_deg));
    return false;
  }
  return true;
}

void ReadProbe(const YAML::Node& item, const std::string& path, Context& ctx,
               std::vector<std::string>* names) {
  MapReader m(item, path, ctx.diagnostics);
  if (!m.is_map()) return;
  const Case& c = *ctx.result;
  solver::ProbeCase p;
  ReadName(m, "probe", names, &p.name);
  const bool type_ok = m.Require("type") && m.ReadEnumKey("type", &p.type);
  m.ReadEnumKey("frame", &p.frame);
  m.ReadEnumKey("average", &p.average);
  if (!c.rotors.empty()) p.rotor = c.rotors.front().name;
  if (m.Read("rotor", &p.rotor) && FindRotor(c, p.rotor) < 0) {
    std::string message = "no rotor named " + Quote(p.rotor);
    if (const auto nearest = NearestName(p.rotor, RotorNames(c))) {
      message += " (did you mean " + Quote(*nearest) + "?)";
    }
    m.Error("rotor", std::move(message));
  }
  // The geometry keys of each probe type; the others are errors for that type.
  static const std::vector<std::string> kPointKeys = {"point"};
  static const std::vector<std::string> kLineKeys = {"from", "to", "n"};
  static const std::vector<std::string> kPlaneKeys = {"origin", "u", "v", "nu", "nv"};
  const std::vector<std::string>* const kTypeKeys[] = {&kPointKeys, &kLineKeys, &kPlaneKeys};
  if (type_ok) {
    const std::vector<std::string>& own = *kTypeKeys[static_cast<std::size_t>(p.type)];
    for (const std::vector<std::string>* keys : kTypeKeys) {
      if (keys == &own) continue;
      for (const std::string& key : *keys) {
        if (m.Has(key)) {
          m.Error(key, Quote(key) + " does not apply to a " + std::string(EnumName(p.type)) +
                           " probe (it takes " + JoinNames(own) + ")");
        }
      }
    }
    const IntRange kCount{2, 100000};
    switch (p.type) {
      case solver::ProbeType::kPoint:
        if (m.Require("point")) m.Read("point", &p.point_m);
        break;
      case solver::ProbeType::kLine: {
        const bool from_ok = m.Require("from") && m.Read("from", &p.from_m);
        const bool ends = m.Require("to") && m.Read("to", &p.to_m) && from_ok;
        if (m.Require("n")) m.Read("n", &p.n, kCount);
        if (ends && (p.to_m - p.from_m).norm() == 0.0) m.Error("to", "a line needs two ends apart");
        break;
      }
      case solver::ProbeType::kPlane: {
        if (m.Require("origin")) m.Read("origin", &p.origin_m);
        const bool u_ok = m.Require("u") && m.Read("u", &p.u_m);
        const bool ok = m.Require("v") && m.Read("v", &p.v_m) && u_ok;
        const bool nu_ok = m.Require("nu") && m.Read("nu", &p.nu, kCount);
        if (m.Require("nv") && m.Read("nv", &p.nv, kCount) && nu_ok &&
            static_cast<long long>(p.nu) * p.nv > kMaxPlanePoints) {
          // Each point holds its position, its velocity and a revolution mean (9 doubles and
          // more in the writers): memory is checked here, before the run starts.
          m.Error("nv", "nu × nv = " + std::to_string(static_cast<long long>(p.nu) * p.nv) +
                            " points (about " +
                            std::to_string(static_cast<long long>(p.nu) * p.nv * 9 * 8 >> 20) +
                            " MiB a sample); at most " + std::to_string(kMaxPlanePoints));
        }
        if (ok && p.u_m.cross(p.v_m).norm() == 0.0) {
          m.Error("v", "u and v must be non-zero and not parallel");
        }
        break;
      }
    }
  } else {
    for (const std::vector<std::string>* keys : kTypeKeys) {
      for (const std::string& key : *keys) m.Find(key);
    }
  }
  m.Finish();
  ctx.result->output.probes.push_back(std::move(p));
}

void ReadOutput(MapReader& top, Context& ctx) {
  MapReader m(top.Find("output"), "output", ctx.diagnostics);
  solver::OutputCase& o = ctx.result->output;
  const double dpsi_deg = ctx.result->numerics.dpsi_deg;
  ReadCadence(m, "every_deg", dpsi_deg, &o.every_deg);
  o.spanwise_every_deg = o.every_deg;
  ReadCadence(m, "spanwise_every_deg", dpsi_deg, &o.spanwise_every_deg);
  m.Read("checkpoint_every_revs", &o.checkpoint_every_revs, NumberRange::Closed(0.0, 1e5));
  m.Read("bvi", &o.bvi);
  m.Read("bvi_miss_distance_chords", &o.bvi_miss_distance_chords, NumberRange::Positive());
  m.Read("bvi_observer_below_radii", &o.bvi_observer_below_radii, NumberRange::Positive());
  m.ReadEnumKey("vtk_compression", &o.vtk_compression);
  ForEachItem(m, "frames", [&](const YAML::Node& item, const std::string& path) {
    MapReader f(item, path, ctx.diagnostics);
    if (!f.is_map()) return;
    FrameCase frame;
    frame.every_deg = o.every_deg;
    if (f.Require("what") && f.ReadEnumKey("what", &frame.what) && !DrawnDuringRun(frame.what)) {
      f.Error("what", Quote(EnumName(frame.what)) +
                          " needs the finished run's files; draw it with `rotorwake render "
                          "--what " +
                          std::string(EnumName(frame.what)) + "` after the run");
    }
    f.ReadEnumKey("view", &frame.view);
    ReadCadence(f, "every_deg", dpsi_deg, &frame.every_deg);
    f.Finish();
    ctx.frames->push_back(frame);
  });
  std::vector<std::string> probe_names;
  ForEachItem(m, "probes", [&](const YAML::Node& item, const std::string& path) {
    ReadProbe(item, path, ctx, &probe_names);
  });
  m.Finish();
}

// Every channel a maneuver entry may drive, for lookup and for suggestions.
std::vector<solver::Channel> ValidChannels(const Case& c) {
  using Q = solver::ChannelQuantity;
  std::vector<solver::Channel> channels;
  bool tail_is_rotor = false;
  for (std::size_t i = 0; i < c.rotors.size(); ++i) {
    const std::string& rotor = c.rotors[i].name;
    if (rotor.empty()) continue;
    tail_is_rotor = tail_is_rotor || rotor == "tail";
    const int index = static_cast<int>(i);
    channels.push_back({rotor + ".collective_deg", Q::kCollectiveDeg, index, -1});
    channels.push_back({rotor + ".cyclic_c_deg", Q::kCyclicCDeg, index, -1});
    channels.push_back({rotor + ".cyclic_s_deg", Q::kCyclicSDeg, index, -1});
  }
  if (!tail_is_rotor) channels.push_back({"tail.collective_deg", Q::kTailCollectiveDeg, -1, -1});
  const std::tuple<std::string, Q, std::array<const char*, 3>> vectors[] = {
      {"flight.velocity_m_s.", Q::kVelocityMS, {"forward", "side", "climb"}},
      {"flight.attitude_deg.", Q::kAttitudeDeg, {"roll", "pitch", "yaw"}},
      {"flight.rates_deg_s.", Q::kRatesDegS, {"p", "q", "r"}}};
  for (const auto& [prefix, quantity, components] : vectors) {
    for (int k = 0; k < 3; ++k) {
      channels.push_back({prefix + components[static_cast<std::size_t>(k)], quantity, -1, k});
    }
  }
  return channels;
}

void ReadManeuver(MapReader& top, Context& ctx) {
  const std::vector<solver::Channel> channels = ValidChannels(*ctx.result);
  ForEachItem(top, "maneuver", [&](const YAML::Node& item, const std::string& path) {
    MapReader m(item, path, ctx.diagnostics);
    if (!m.is_map()) return;
    if (m.Has("roll")) {
      // Idealised roll, seed eqs. 4.4–4.7 (the model itself lives in the solver).
      if (m.Has("channel"))
        m.Error("channel", "a roll entry drives the body itself; drop `channel`");
      MapReader r(m.Find("roll"), m.KeyPath("roll"), ctx.diagnostics);
      solver::RollManeuverCase roll;
      r.Read("max_rate_deg_s", &roll.max_rate_deg_s, NumberRange::Positive());
      r.Read("max_bank_deg", &roll.max_bank_deg, NumberRange::Open(0.0, 90.0));
      r.Read("duration_revs", &roll.duration_revs, NumberRange::Positive());
      r.Read("start_s", &roll.start_s);
      r.ReadEnumKey("sequence", &roll.sequence);
      r.Finish();
      m.Finish();
      ctx.result->maneuver.emplace_back(roll);
      return;
    }
    if (m.Has("vertical_dynamics")) {
      // Helicopter vertical dynamics, seed eqs. 4.2–4.3 (popup/popdown).
      if (m.Has("channel"))
        m.Error("channel", "a vertical_dynamics entry drives the body itself; drop `channel`");
      MapReader r(m.Find("vertical_dynamics"), m.KeyPath("vertical_dynamics"), ctx.diagnostics);
      solver::VerticalDynamicsCase vd;
      r.Read("vertical_drag_area_m2", &vd.vertical_drag_area_m2, NumberRange::NonNegative());
      r.Read("weight_n", &vd.weight_n, NumberRange::NonNegative());
      r.Read("gravity_m_s2", &vd.gravity_m_s2, NumberRange::Positive());
      r.Finish();
      m.Finish();
      ctx.result->maneuver.emplace_back(vd);
      return;
    }
    solver::ChannelScheduleCase entry;
    bool channel_ok = false;
    if (m.Require("channel") && m.Read("channel", &entry.channel.name)) {
      for (const solver::Channel& channel : channels) {
        if (channel.name == entry.channel.name) {
          entry.channel = channel;
          channel_ok = true;
        }
      }
      if (!channel_ok) {
        std::vector<std::string> names;
        for (const solver::Channel& channel : channels) names.push_back(channel.name);
        std::string message = "unknown channel " + Quote(entry.channel.name);
        if (const auto nearest = NearestName(entry.channel.name, names)) {
          message += " (did you mean " + Quote(*nearest) + "?)";
        } else {
          message +=
              " (channels: <rotor>.collective_deg|cyclic_c_deg|cyclic_s_deg, "
              "tail.collective_deg, flight.velocity_m_s.forward|side|climb, "
              "flight.attitude_deg.roll|pitch|yaw, flight.rates_deg_s.p|q|r)";
        }
        m.Error("channel", std::move(message));
      }
    }
    std::optional<solver::Schedule> schedule = ReadScheduleKind(&m, ctx.base_dir);
    m.Finish();
    if (channel_ok && schedule) {
      entry.schedule = std::move(*schedule);
      ctx.result->maneuver.emplace_back(std::move(entry));
    }
  });
}

void ReadCase(const YAML::Node& root, Context& ctx) {
  MapReader top(root, "", ctx.diagnostics);
  if (!top.is_map()) return;
  Case& c = *ctx.result;
  if (top.Require("case") && top.Read("case", &c.name) && !IsIdentifier(c.name)) {
    top.Error("case",
              "the case name is used in file names: start with a letter and use only "
              "letters, digits, `_` and `-`");
  }
  // Order matters: rotors first (controls, maneuver and probes name them), numerics before
  // output (cadences are multiples of Δψ).
  ReadAtmosphere(top, ctx);
  ReadRotors(top, ctx);
  ReadControls(top, ctx);
  ReadFlight(top, ctx);
  ReadGround(top, ctx);
  ReadTrim(top, ctx);
  ReadNumerics(top, ctx);
  ReadRun(top, ctx);
  ReadOutput(top, ctx);
  ReadManeuver(top, ctx);
  top.Finish();
}

// The node a dotted key path names ("rotors.main.airfoil", "output.frames[0].what"): list items
// by their `name` or by [index]. Where the path leaves the file (a default), the deepest node on
// it.
YAML::Node NodeAtKey(const YAML::Node& root, const std::string& key) {
  YAML::Node node = root;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    std::string part = key.substr(begin, end - begin);
    begin = end + 1;
    std::optional<std::size_t> index;
    if (const std::size_t open = part.find('['); open != std::string::npos) {
      index = std::strtoul(part.c_str() + open + 1, nullptr, 10);
      part.resize(open);
    }
    YAML::Node next;
    if (node.IsMap()) {
      next = node[part];
    } else if (node.IsSequence()) {
      for (const YAML::Node& item : node) {
        if (item.IsMap() && item["name"] && item["name"].IsScalar() &&
            item["name"].Scalar() == part) {
          next = item;
        }
      }
    }
    if (next.IsDefined() && index && next.IsSequence() && *index < next.size()) next = next[*index];
    if (!next.IsDefined()) break;
    node = next;
  }
  return node;
}

// Valid, but beyond what the models are for: a supersonic advancing tip (the Beddoes airfoil and
// Göthert's rule are subsonic) or an atmosphere far from any on Earth (a unit slip, e.g. ft/s).
void WarnOutsideTheModels(const YAML::Node& root, Context& ctx) {
  const Case& c = *ctx.result;
  const double a = c.atmosphere.speed_of_sound_m_s;
  const Eigen::Vector3d v(c.flight.velocity_m_s[0].base, c.flight.velocity_m_s[1].base,
                          c.flight.velocity_m_s[2].base);
  for (const solver::RotorCase& r : c.rotors) {
    const double tip_mach = (r.omega_rad_s * r.radius_m + v.norm()) / a;
    if (tip_mach > 1.0) {
      const std::string key = "rotors." + r.name + ".omega_rad_s";
      ctx.diagnostics->Warning(NodeAtKey(root, key), key,
                               "advancing tip Mach number " + FormatShortestDouble(tip_mach) +
                                   " (ΩR + V over a = " + FormatShortestDouble(a) +
                                   " m/s): the airfoil model is subsonic");
    }
  }
  struct Bound {
    const char* key;
    double value, low, high;
    const char* unit;
  };
  const auto& at = c.atmosphere;
  for (const Bound& b :
       {Bound{"atmosphere.density_kg_m3", at.density_kg_m3, 0.05, 2.0, "kg/m³"},
        Bound{"atmosphere.speed_of_sound_m_s", at.speed_of_sound_m_s, 250.0, 400.0, "m/s"},
        Bound{"atmosphere.kinematic_viscosity_m2_s", at.kinematic_viscosity_m2_s, 5e-6, 2e-4,
              "m²/s"}}) {
    if (b.value < b.low || b.value > b.high) {
      ctx.diagnostics->Warning(NodeAtKey(root, b.key), b.key,
                               FormatShortestDouble(b.value) + " " + b.unit +
                                   " lies outside the Earth's atmosphere (" +
                                   FormatShortestDouble(b.low) + " to " +
                                   FormatShortestDouble(b.high) + " " + b.unit + ")");
    }
  }
}

// The checks of a whole case that Simulation::Create (case_validation.h) and the frame recorder
// run, located in the file: `check` refuses what `run` would.
void ValidateWholeCase(const YAML::Node& root, Context& ctx) {
  std::vector<solver::CaseIssue> issues = solver::ValidateCase(*ctx.result);
  for (solver::CaseIssue& frame : ValidateOutputFrames(*ctx.result, *ctx.frames)) {
    issues.push_back(std::move(frame));
  }
  for (const solver::CaseIssue& issue : issues) {
    ctx.diagnostics->Error(NodeAtKey(root, issue.key), issue.key, issue.message);
  }
  if (issues.empty()) WarnOutsideTheModels(root, ctx);
}

}  // namespace

std::vector<solver::CaseIssue> ValidateOutputFrames(const Case& c,
                                                    const std::vector<FrameCase>& frames) {
  std::vector<solver::CaseIssue> issues;
  const auto& probes = c.output.probes;
  const bool plane_probe = std::any_of(probes.begin(), probes.end(), [](const auto& p) {
    return p.type == solver::ProbeType::kPlane;
  });
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameCase& frame = frames[i];
    const std::string key = "output.frames[" + std::to_string(i) + "].";
    if (frame.what == FigureKind::kDirectivity) {
      // Drawn from the bvi/ and directivity/ files of the step, written at output.every_deg.
      const double ratio = frame.every_deg / c.output.every_deg;
      if (!c.output.bvi) {
        issues.push_back({key + "what", "directivity frames need output.bvi: true"});
      } else if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0 - 1e-9) {
        issues.push_back({key + "every_deg",
                          "directivity frames need a multiple of "
                          "output.every_deg (" +
                              FormatShortestDouble(c.output.every_deg) +
                              "), the cadence of the BVI files they are drawn from"});
      }
    } else if (frame.what == FigureKind::kFlow && !plane_probe) {
      std::string names;
      for (const auto& p : probes) names += (names.empty() ? "" : ", ") + p.name;
      issues.push_back({key + "what", "flow frames need a plane probe in output.probes (probes: " +
                                          (names.empty() ? std::string("none") : names) + ")"});
    }
  }
  return issues;
}

// The case below `root` (a case file's document, or manifest.json's "case"): overrides,
// reading, validation; `diagnostics` may already hold the document's own errors.
static LoadedCase LoadCaseNode(YAML::Node root, CaseDiagnostics diagnostics,
                               const std::string& source, const fs::path& base_dir,
                               const std::vector<std::string>& set_arguments);

LoadedCase LoadCaseText(std::string_view yaml_text, const std::string& source,
                        const fs::path& base_dir, const std::vector<std::string>& set_arguments) {
  LoadedCase loaded;
  CaseDiagnostics diagnostics(source);
  YAML::Node root;
  try {
    // Every document, so that a second one (after `---`) is refused rather than ignored.
    const std::string text(yaml_text);
    const DocumentStarts documents = FindDocuments(text);
    if (documents.stuck) {
      const YAML::Mark& at = documents.starts.back();
      const std::size_t pos = static_cast<std::size_t>(std::max(at.pos, 0));
      diagnostics.ErrorAtLine(
          at.line + 1, "",
          "not valid YAML: unexpected " +
              (pos < text.size() ? "`" + text.substr(pos, 1) + "`" : std::string("end of file")));
      loaded.errors = diagnostics.TakeErrors();
      return loaded;
    }
    if (documents.starts.size() > 1) {
      diagnostics.ErrorAtLine(documents.roots[1].line + 1, "",
                              "holds " + std::to_string(documents.starts.size()) +
                                  " YAML documents; a case file is one (remove the `---`)");
      loaded.errors = diagnostics.TakeErrors();
      return loaded;
    }
    if (!documents.starts.empty()) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diagnostics.ErrorAtLine(e.mark.line < 0 ? 0 : e.mark.line + 1, "", "not valid YAML: " + e.msg);
    loaded.errors = diagnostics.TakeErrors();
    return loaded;
  }
  return LoadCaseNode(root, std::move(diagnostics), source, base_dir, set_arguments);
}

LoadedCase LoadRunCase(const fs::path& run_dir) {
  const fs::path path = RunDirectory(run_dir).manifest_json();
  const std::string source = path.string();
  CaseDiagnostics diagnostics(source);
  LoadedCase loaded;
  std::string text;
  if (Status s = ReadFileCapped(path, kMaxCaseFileBytes, "manifest", &text); !s.ok()) {
    diagnostics.ErrorAtLine(0, "", s.message() + " (not a run directory?)");
    loaded.errors = diagnostics.TakeErrors();
    return loaded;
  }
  YAML::Node manifest;
  try {
    manifest = YAML::Load(text);  // JSON is YAML: errors keep the manifest's line numbers
  } catch (const YAML::Exception& e) {
    diagnostics.ErrorAtLine(e.mark.line < 0 ? 0 : e.mark.line + 1, "", "not valid JSON: " + e.msg);
    loaded.errors = diagnostics.TakeErrors();
    return loaded;
  }
  if (!manifest.IsMap() || !manifest["case"] || !manifest["case"].IsMap()) {
    diagnostics.ErrorAtLine(0, "", "has no \"case\" object (not a run directory?)");
    loaded.errors = diagnostics.TakeErrors();
    return loaded;
  }
  // Its table files are named below the run directory (DIR/tables/, run_case.h).
  return LoadCaseNode(manifest["case"], std::move(diagnostics), source, run_dir, {});
}

static LoadedCase LoadCaseNode(YAML::Node root, CaseDiagnostics diagnostics,
                               const std::string& source, const fs::path& base_dir,
                               const std::vector<std::string>& set_arguments) {
  LoadedCase loaded;
  ApplySetOverrides(set_arguments, &root, &diagnostics);
  Context ctx{&diagnostics, base_dir.empty() ? fs::path(".") : base_dir, &loaded.resolved,
              &loaded.frames};
  ReadCase(root, ctx);
  if (!diagnostics.has_errors()) ValidateWholeCase(root, ctx);
  loaded.errors = diagnostics.TakeErrors();
  loaded.warnings = diagnostics.TakeWarnings();
  // File order for the file's errors (they are found section by section), then the --set ones.
  std::stable_sort(loaded.errors.begin(), loaded.errors.end(),
                   [&source](const CaseError& a, const CaseError& b) {
                     const bool a_set = a.source != source, b_set = b.source != source;
                     if (a_set != b_set) return b_set;
                     return !a_set && a.line < b.line;
                   });
  return loaded;
}

LoadedCase LoadCaseFile(const fs::path& path, const std::vector<std::string>& set_arguments) {
  auto refuse = [&path](std::string message) {
    LoadedCase loaded;
    loaded.errors.push_back({path.string(), 0, "", std::move(message)});
    return loaded;
  };
  std::string text;
  if (path == "-") {  // the case on standard input (`rotorwake check -`); tables from the cwd
    std::vector<char> buffer(kMaxCaseFileBytes + 1);
    std::cin.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto read = static_cast<std::size_t>(std::cin.gcount());
    if (read > kMaxCaseFileBytes) {
      return refuse("the case on standard input exceeds " +
                    std::to_string(kMaxCaseFileBytes >> 20) + " MiB");
    }
    return LoadCaseText(std::string_view(buffer.data(), read), "<stdin>", ".", set_arguments);
  }
  if (Status s = ReadFileCapped(path, kMaxCaseFileBytes, "case file", &text); !s.ok()) {
    return refuse(s.message());
  }
  return LoadCaseText(text, path.string(), path.parent_path(), set_arguments);
}

}  // namespace rotorwake::cli

#include "case_printer.h"

#include <yaml-cpp/yaml.h>

#include <variant>

#include "case_enums.h"
#include "number_format.h"

namespace rotorwake::cli {
namespace {

// Every builder is a template on the JSON type: nlohmann::json for the manifest, ordered_json
// (case-file key order) for the YAML text.
template <class Json, class E>
Json Name(E value) {
  return std::string(EnumName(value));
}

template <class Json>
Json Vector(const Eigen::Vector3d& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

template <class Json>
Json ScheduleParameters(const solver::ConstantSchedule& s) {
  return {{"value", s.value}};
}

template <class Json>
Json ScheduleParameters(const solver::RampSchedule& s) {
  return {{"from", s.from}, {"to", s.to}, {"rate_per_s", s.rate_per_s}, {"start_s", s.start_s}};
}

template <class Json>
Json ScheduleParameters(const solver::HarmonicSchedule& s) {
  return {{"amplitude", s.amplitude},
          {"frequency_hz", s.frequency_hz},
          {"phase_deg", s.phase_deg},
          {"start_s", s.start_s},
          {"blade_phase_deg", s.blade_phase_deg}};
}

template <class Json>
Json ScheduleParameters(const solver::HalfDoubletSchedule& s) {
  return {{"amplitude", s.amplitude}, {"duration_s", s.duration_s}, {"start_s", s.start_s}};
}

template <class Json>
Json ScheduleParameters(const solver::PulsesSchedule& s) {
  return {{"amplitude", s.amplitude},
          {"width_s", s.width_s},
          {"period_s", s.period_s},
          {"start_s", s.start_s},
          {"count", s.count}};
}

template <class Json>
Json ScheduleParameters(const solver::TableSchedule& s) {
  return {{"file", s.file},
          {"column", s.column},
          {"time_column", s.time_column},
          {"time_unit", Name<Json>(s.time_unit)},
          {"interpolation", Name<Json>(s.interpolation)}};
}

// {<kind>: {parameters}}, as written in a case file.
template <class Json>
Json ScheduleJson(const solver::Schedule& schedule) {
  Json parameters = std::visit([](const auto& s) { return ScheduleParameters<Json>(s); }, schedule);
  Json json = Json::object();
  json[std::string(kScheduleKindNames[schedule.index()])] = std::move(parameters);
  return json;
}

template <class Json>
Json ChannelJson(const solver::ScheduledValue& channel) {
  if (!channel.schedule) return channel.base;
  return ScheduleJson<Json>(*channel.schedule);
}

template <class Json>
Json ChannelsJson(const std::array<solver::ScheduledValue, 3>& channels) {
  Json json = Json::array();
  for (const solver::ScheduledValue& channel : channels) json.push_back(ChannelJson<Json>(channel));
  return json;
}

// A single built-in airfoil as its name, as case files write it; else its sections (tables by
// their file, from_r in a list).
template <class Json>
Json AirfoilJson(const std::vector<solver::AirfoilSection>& sections) {
  auto section = [](const solver::AirfoilSection& s) {
    Json json = Json::object();
    if (s.c81_file.empty()) {
      json["name"] = s.name;
    } else {
      json["c81"] = s.c81_file;
    }
    if (!s.beddoes.empty()) {
      Json given = Json::array();
      for (const solver::GivenBeddoesParameters& g : s.beddoes) {
        Json entry = Json::object();
        entry["mach"] = g.mach;
        entry["alpha0_deg"] = g.alpha0_deg;
        entry["cn_alpha_per_rad"] = g.cn_alpha_per_rad;
        entry["cd0"] = g.cd0;
        given.push_back(entry);
      }
      json["beddoes"] = given;
    }
    return json;
  };
  if (sections.size() == 1) {
    if (sections[0].c81_file.empty()) return Json(sections[0].name);
    return section(sections[0]);
  }
  Json list = Json::array();
  for (const solver::AirfoilSection& s : sections) {
    Json item = section(s);
    item["from_r"] = s.from_r;
    list.push_back(item);
  }
  return list;
}

template <class Json>
Json RotorJson(const solver::RotorCase& r) {
  return {{"name", r.name},
          {"blades", r.blades},
          {"radius_m", r.radius_m},
          {"chord_m", r.chord_m},
          {"taper_ratio", r.taper_ratio},
          {"root_cutout", r.root_cutout},
          {"twist_deg", r.twist_deg},
          {"omega_rad_s", r.omega_rad_s},
          {"rotation", Name<Json>(r.rotation)},
          {"hinge_offset", r.hinge_offset},
          {"lock_number", r.lock_number},
          {"flap_frequency", r.flap_frequency},
          {"airfoil", AirfoilJson<Json>(r.airfoil)},
          {"hub_m", Vector<Json>(r.hub_m)},
          {"shaft_tilt_deg", r.shaft_tilt_deg}};
}

template <class Json>
Json ProbeJson(const solver::ProbeCase& p) {
  Json json = {{"name", p.name}, {"type", Name<Json>(p.type)}};
  switch (p.type) {
    case solver::ProbeType::kPoint:
      json["point"] = Vector<Json>(p.point_m);
      break;
    case solver::ProbeType::kLine:
      json["from"] = Vector<Json>(p.from_m);
      json["to"] = Vector<Json>(p.to_m);
      json["n"] = p.n;
      break;
    case solver::ProbeType::kPlane:
      json["origin"] = Vector<Json>(p.origin_m);
      json["u"] = Vector<Json>(p.u_m);
      json["v"] = Vector<Json>(p.v_m);
      json["nu"] = p.nu;
      json["nv"] = p.nv;
      break;
  }
  json["frame"] = Name<Json>(p.frame);
  json["rotor"] = p.rotor;
  json["average"] = Name<Json>(p.average);
  return json;
}

template <class Json>
Json ManeuverJson(const solver::ManeuverEntry& entry) {
  if (const auto* roll = std::get_if<solver::RollManeuverCase>(&entry)) {
    return {{"roll",
             {{"max_rate_deg_s", roll->max_rate_deg_s},
              {"max_bank_deg", roll->max_bank_deg},
              {"duration_revs", roll->duration_revs},
              {"start_s", roll->start_s},
              {"sequence", Name<Json>(roll->sequence)}}}};
  }
  if (const auto* vd = std::get_if<solver::VerticalDynamicsCase>(&entry)) {
    return {{"vertical_dynamics",
             {{"vertical_drag_area_m2", vd->vertical_drag_area_m2},
              {"weight_n", vd->weight_n},
              {"gravity_m_s2", vd->gravity_m_s2}}}};
  }
  const auto& scheduled = std::get<solver::ChannelScheduleCase>(entry);
  Json json = {{"channel", scheduled.channel.name}};
  json.update(ScheduleJson<Json>(scheduled.schedule));
  return json;
}

// Lists of plain values print on one line ([0, 0, 0]); everything else in block style.
template <class Json>
void Emit(const Json& json, YAML::Emitter* out) {
  switch (json.type()) {
    case Json::value_t::object:
      *out << YAML::BeginMap;
      for (const auto& [key, value] : json.items()) {
        *out << YAML::Key << key << YAML::Value;
        Emit<Json>(value, out);
      }
      *out << YAML::EndMap;
      break;
    case Json::value_t::array: {
      bool flat = true;
      for (const Json& item : json) flat = flat && item.is_primitive();
      if (flat) *out << YAML::Flow;
      *out << YAML::BeginSeq;
      for (const Json& item : json) Emit<Json>(item, out);
      *out << YAML::EndSeq;
      break;
    }
    case Json::value_t::string:
      *out << json.template get<std::string>();
      break;
    case Json::value_t::boolean:
      *out << YAML::TrueFalseBool << json.template get<bool>();
      break;
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      *out << json.template get<std::int64_t>();
      break;
    case Json::value_t::number_float:
      *out << FormatShortestDouble(json.template get<double>());
      break;
    default:
      *out << YAML::Null;
      break;
  }
}

template <class Json>
Json BuildCaseJson(const solver::Case& c, const std::vector<FrameCase>& frame_list) {
  Json rotors = Json::array();
  for (const solver::RotorCase& rotor : c.rotors) rotors.push_back(RotorJson<Json>(rotor));
  Json controls = Json::object();
  for (const solver::RotorControlsCase& rc : c.controls) {
    controls[rc.rotor] = {{"collective_deg", ChannelJson<Json>(rc.collective_deg)},
                          {"cyclic_c_deg", ChannelJson<Json>(rc.cyclic_c_deg)},
                          {"cyclic_s_deg", ChannelJson<Json>(rc.cyclic_s_deg)}};
  }
  Json maneuver = Json::array();
  for (const solver::ManeuverEntry& entry : c.maneuver)
    maneuver.push_back(ManeuverJson<Json>(entry));
  Json frames = Json::array();
  for (const FrameCase& f : frame_list) {
    frames.push_back(
        {{"what", Name<Json>(f.what)}, {"view", Name<Json>(f.view)}, {"every_deg", f.every_deg}});
  }
  Json probes = Json::array();
  for (const solver::ProbeCase& p : c.output.probes) probes.push_back(ProbeJson<Json>(p));
  const solver::NumericsCase& n = c.numerics;
  const solver::TrimCase& t = c.trim;
  Json trim = {{"mode", Name<Json>(t.mode)},
               {"thrust_coefficient", t.thrust_coefficient},
               {"tolerance", t.tolerance},
               {"flapping_tolerance_deg", t.flapping_tolerance_deg},
               {"max_iterations", t.max_iterations},
               {"revolutions_per_iteration", t.revolutions_per_iteration},
               {"measured_revolutions", t.measured_revolutions},
               {"during_maneuver", Name<Json>(t.during_maneuver)},
               {"retrim_every_deg", t.retrim_every_deg}};
  // Without a trim there is no target: a case file may not give one (the loader refuses 0).
  if (t.mode == solver::TrimMode::kNone) trim.erase("thrust_coefficient");
  return {
      {"case", c.name},
      {"atmosphere",
       {{"density_kg_m3", c.atmosphere.density_kg_m3},
        {"speed_of_sound_m_s", c.atmosphere.speed_of_sound_m_s},
        {"kinematic_viscosity_m2_s", c.atmosphere.kinematic_viscosity_m2_s}}},
      {"rotors", std::move(rotors)},
      {"controls", std::move(controls)},
      {"flight",
       {{"velocity_m_s", ChannelsJson<Json>(c.flight.velocity_m_s)},
        {"attitude_deg", ChannelsJson<Json>(c.flight.attitude_deg)},
        {"rates_deg_s", ChannelsJson<Json>(c.flight.rates_deg_s)}}},
      {"ground", c.ground ? Json{{"height_m", c.ground->height_m}} : Json(nullptr)},
      {"trim", std::move(trim)},
      {"maneuver", std::move(maneuver)},
      {"numerics",
       {{"dpsi_deg", n.dpsi_deg},
        {"dzeta_deg", n.dzeta_deg},
        {"wake_turns", n.wake_turns},
        {"spanwise_panels", n.spanwise_panels},
        {"spacing", Name<Json>(n.spacing)},
        {"near_wake_deg", n.near_wake_deg},
        {"far_wake", {{"model", Name<Json>(n.far_wake.model)}, {"trailers", n.far_wake.trailers}}},
        {"coupling_corrector", n.coupling_corrector},
        {"core",
         {{"model", Name<Json>(n.core.model)},
          {"initial_radius_chords", solver::InitialCoreRadiusChords(c)},
          {"lattice_radius_chords", n.core.lattice_radius_chords},
          {"a1", n.core.a1}}},
        {"biot_savart",
         {{"method", Name<Json>(n.biot_savart.method)},
          {"precision", Name<Json>(n.biot_savart.precision)},
          {"tree_opening_angle", n.biot_savart.tree_opening_angle},
          {"tree_tolerance", n.biot_savart.tree_tolerance},
          {"multipole_order", n.biot_savart.multipole_order}}}}},
      {"run", {{"revolutions", c.run.revolutions}}},
      {"output",
       {{"every_deg", c.output.every_deg},
        {"spanwise_every_deg", c.output.spanwise_every_deg},
        {"checkpoint_every_revs", c.output.checkpoint_every_revs},
        {"bvi", c.output.bvi},
        {"bvi_miss_distance_chords", c.output.bvi_miss_distance_chords},
        {"bvi_observer_below_radii", c.output.bvi_observer_below_radii},
        {"vtk_compression", Name<Json>(c.output.vtk_compression)},
        {"frames", std::move(frames)},
        {"probes", std::move(probes)}}},
  };
}

}  // namespace

nlohmann::json CaseToJson(const solver::Case& resolved, const std::vector<FrameCase>& frames) {
  return BuildCaseJson<nlohmann::json>(resolved, frames);
}

std::string CaseToYaml(const solver::Case& resolved, const std::vector<FrameCase>& frames) {
  YAML::Emitter out;
  Emit(BuildCaseJson<nlohmann::ordered_json>(resolved, frames), &out);
  return std::string(out.c_str()) + "\n";
}

}  // namespace rotorwake::cli

#include "run_case.h"

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "atomic_file.h"
#include "c81_table.h"
#include "case_printer.h"
#include "csv_reader.h"
#include "read_file.h"
#include "run_schema.h"

namespace rotorwake::cli {
namespace {

// Every schedule of the case: the controls', the flight condition's and the maneuver's.
void ForEachSchedule(solver::Case* c, const std::function<void(solver::Schedule&)>& visit) {
  auto value = [&](solver::ScheduledValue& v) {
    if (v.schedule) visit(*v.schedule);
  };
  for (solver::RotorControlsCase& r : c->controls) {
    for (solver::ScheduledValue* v : {&r.collective_deg, &r.cyclic_c_deg, &r.cyclic_s_deg}) {
      value(*v);
    }
  }
  for (auto* group : {&c->flight.velocity_m_s, &c->flight.attitude_deg, &c->flight.rates_deg_s}) {
    for (solver::ScheduledValue& v : *group) value(v);
  }
  for (solver::ManeuverEntry& e : c->maneuver) {
    if (auto* channel = std::get_if<solver::ChannelScheduleCase>(&e)) visit(channel->schedule);
  }
}

// "tables/<name>" for a table file, unique among the names already given.
std::string TableName(const std::filesystem::path& source, const std::set<std::string>& taken) {
  const std::string stem = source.stem().string(), extension = source.extension().string();
  std::string name = stem + extension;
  for (int n = 2; taken.count(name); ++n) name = stem + "_" + std::to_string(n) + extension;
  return std::string(run_schema::kTablesDir) + "/" + name;
}

}  // namespace

Status PrepareRunCase(const solver::Case& resolved, const std::vector<FrameCase>& frames,
                      RunCaseFiles* out) {
  solver::Case copy = resolved;
  std::map<std::string, std::string> renamed;  // source path → path below DIR
  std::set<std::string> names;
  Status status = Status::Ok();
  // Copies a file the case reads to DIR/tables/ once and points *file there.
  auto copy_in = [&](std::string* file, std::size_t max_bytes, std::string_view what) {
    if (!status.ok()) return;
    if (!renamed.count(*file)) {
      const std::string target = TableName(*file, names);
      names.insert(std::filesystem::path(target).filename().string());
      std::string bytes;
      status = ReadFileCapped(*file, max_bytes, what, &bytes);
      out->tables.emplace_back(target, std::move(bytes));
      renamed[*file] = target;
    }
    *file = renamed[*file];
  };
  ForEachSchedule(&copy, [&](solver::Schedule& schedule) {
    if (auto* table = std::get_if<solver::TableSchedule>(&schedule)) {
      copy_in(&table->file, CsvTable::kMaxBytes, "table file");
    }
  });
  for (solver::RotorCase& rotor : copy.rotors) {
    for (solver::AirfoilSection& section : rotor.airfoil) {
      if (!section.c81_file.empty()) {
        copy_in(&section.c81_file, kMaxC81Bytes, "C81 airfoil table");
      }
    }
  }
  if (!status.ok()) return status;
  out->yaml = CaseToYaml(copy, frames);
  out->in_directory = std::move(copy);
  return Status::Ok();
}

Status WriteRunCase(const RunDirectory& dir, const RunCaseFiles& files) {
  if (!files.tables.empty()) {
    std::error_code error;
    std::filesystem::create_directories(dir.tables_dir(), error);
    if (error) {
      return Status::Error(
          StrCat("cannot create directory ", Quoted(dir.tables_dir()), ": ", error.message()));
    }
  }
  for (const auto& [relative, bytes] : files.tables) {
    if (Status s = WriteFileAtomically(dir.root() / relative, bytes); !s.ok()) return s;
  }
  return WriteFileAtomically(dir.case_yaml(), files.yaml);
}

}  // namespace rotorwake::cli

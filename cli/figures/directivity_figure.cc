#include "directivity_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bvi_writer.h"
#include "case_diagnostics.h"
#include "case_loader.h"
#include "csv_reader.h"
#include "manifest.h"
#include "number_format.h"
#include "run_directory.h"
#include "run_reader.h"

namespace rotorwake::cli {
namespace fs = std::filesystem;
namespace {

struct RotorInfo {
  double radius_m = 0.0;
  double rotation_sign = 1.0;
};

Status RotorsFromManifest(const fs::path& dir, std::map<std::string, RotorInfo>* rotors) {
  const LoadedCase run_case = LoadRunCase(dir);
  if (!run_case.ok()) return Status::Error(FormatCaseError(run_case.errors.front()));
  for (const solver::RotorCase& r : run_case.resolved.rotors) {
    (*rotors)[r.name] = {r.radius_m, r.rotation == solver::Rotation::kCw ? -1.0 : 1.0};
  }
  return Status::Ok();
}

// Numeric columns and the rotor column of one CSV.
struct Table {
  std::vector<std::string> rotor;
  std::map<std::string, std::vector<double>> columns;
};

Status ReadTable(const fs::path& path, const std::vector<std::string>& names, Table* table) {
  CsvTable csv;
  if (Status s = CsvTable::Read(path, &csv); !s.ok()) return s;
  if (Status s = csv.TextColumn("rotor", &table->rotor); !s.ok()) return s;
  for (const std::string& name : names) {
    if (Status s = csv.Column(name, &table->columns[name]); !s.ok()) return s;
  }
  return Status::Ok();
}

Status LoadStep(const fs::path& dir, std::int64_t step, const fs::path& bvi_path,
                const std::map<std::string, RotorInfo>& info, const std::string& case_name,
                std::vector<DirectivityFigure>* figures) {
  const RunDirectory run(dir);
  Table bvi, lines, focus;
  if (Status s = ReadTable(bvi_path, {"x_m", "y_m", "supersonic"}, &bvi); !s.ok()) return s;
  if (Status s =
          ReadTable(run.directivity_csv(step), {"line", "x_m", "y_m", "z_m", "source"}, &lines);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadTable(run.directivity_focus_csv(step),
                           {"ix", "iy", "x_m", "y_m", "cell_m", "count"}, &focus);
      !s.ok()) {
    return s;
  }
  const std::optional<double> time_s = BviFileTime(bvi_path);
  for (const auto& [name, rotor] : info) {
    DirectivityFigure figure;
    render::DirectivityMap& map = figure.map;
    map.radius_m = rotor.radius_m;
    map.rotation_sign = rotor.rotation_sign;
    map.time_s = time_s;
    figure.time_s = time_s;
    for (std::size_t i = 0; i < bvi.rotor.size(); ++i) {
      if (bvi.rotor[i] != name) continue;
      map.bvis.push_back(
          {{bvi.columns["x_m"][i], bvi.columns["y_m"][i]}, bvi.columns["supersonic"][i] > 0.5});
    }
    std::optional<double> plane_z_m;
    std::map<long long, std::size_t> line_index;  // line id → map.lines entry
    for (std::size_t i = 0; i < lines.rotor.size(); ++i) {
      if (lines.rotor[i] != name) continue;
      const long long id = std::llround(lines.columns["line"][i]);
      auto [it, added] = line_index.emplace(id, map.lines.size());
      if (added) {
        map.lines.push_back({static_cast<int>(std::llround(lines.columns["source"][i])), {}});
      }
      map.lines[it->second].points_m.emplace_back(lines.columns["x_m"][i], lines.columns["y_m"][i]);
      plane_z_m = lines.columns["z_m"][i];
    }
    render::DirectivityFocus& f = map.focus;
    for (std::size_t i = 0; i < focus.rotor.size(); ++i) {
      if (focus.rotor[i] != name) continue;
      f.cells_x = std::max(f.cells_x, static_cast<int>(std::llround(focus.columns["ix"][i])) + 1);
      f.cells_y = std::max(f.cells_y, static_cast<int>(std::llround(focus.columns["iy"][i])) + 1);
      f.cell_m = focus.columns["cell_m"][i];
    }
    f.count.assign(static_cast<std::size_t>(f.cells_x) * f.cells_y, 0.0);
    for (std::size_t i = 0; i < focus.rotor.size(); ++i) {
      if (focus.rotor[i] != name) continue;
      const long long ix = std::llround(focus.columns["ix"][i]);
      const long long iy = std::llround(focus.columns["iy"][i]);
      if (ix < 0 || iy < 0) continue;
      if (ix == 0 && iy == 0) {  // cell centres → lower corner of the grid
        f.x0_m = focus.columns["x_m"][i] - 0.5 * f.cell_m;
        f.y0_m = focus.columns["y_m"][i] - 0.5 * f.cell_m;
      }
      f.count[iy * f.cells_x + ix] = focus.columns["count"][i];
    }
    char stem[160];
    if (info.size() == 1) {
      std::snprintf(stem, sizeof(stem), "directivity_%06lld", static_cast<long long>(step));
    } else {
      std::snprintf(stem, sizeof(stem), "directivity_%s_%06lld", name.c_str(),
                    static_cast<long long>(step));
    }
    figure.stem = stem;
    char plane[64] = "";
    if (plane_z_m)
      std::snprintf(plane, sizeof(plane), ", plane z = %.1f R", *plane_z_m / rotor.radius_m);
    map.title = case_name + " — " + name + ": BVI and acoustic lines" + plane;
    figures->push_back(std::move(figure));
  }
  return Status::Ok();
}

}  // namespace

Status LoadDirectivityFigures(const fs::path& dir, const DirectivityRequest& request,
                              const std::string& case_name,
                              std::vector<DirectivityFigure>* figures) {
  const std::map<std::int64_t, fs::path> steps = RunReader(dir).BviSnapshots();
  if (steps.empty()) {
    return Status::Error(
        StrCat("no bvi/*.csv files in ", Quoted(dir), " (run the case with output.bvi: true)"));
  }
  std::vector<std::int64_t> selected;
  if (request.all) {
    for (const auto& [step, path] : steps) selected.push_back(step);
  } else if (request.step) {
    if (!steps.contains(*request.step)) {
      return Status::Error(StrCat("no bvi/ file at step ", std::to_string(*request.step),
                                  " (steps ", std::to_string(steps.begin()->first), "…",
                                  std::to_string(steps.rbegin()->first), ")"));
    }
    selected.push_back(*request.step);
  } else {
    selected.push_back(steps.rbegin()->first);
  }
  std::map<std::string, RotorInfo> info;
  if (Status s = RotorsFromManifest(dir, &info); !s.ok()) return s;
  for (const std::int64_t step : selected) {
    if (Status s = LoadStep(dir, step, steps.at(step), info, case_name, figures); !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

}  // namespace rotorwake::cli

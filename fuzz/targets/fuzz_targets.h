#pragma once
// The fuzzers' entry points: the bytes of one input through one reader, in memory, the way the
// program reads that kind of file. The libFuzzer harnesses (fuzz/*_fuzzer.cc) call them, and so
// does tests/fuzz/fuzz_regressions_test.cc with every input kept in fuzz/regressions/. A reader
// may refuse an input, never crash on it: the verdict is ok, or the reader's error message.
#include <cstdint>
#include <span>
#include <string>

namespace rotorwake::fuzz {

struct Verdict {
  bool ok = true;
  std::string message;  // the first error when not ok; never empty then
};

// A case file and its --set overrides: the input is the YAML text, then, after a line that is
// exactly "#--set" (a YAML comment, so a seed stays a valid case), one `key=value` per line.
// Loaded by cli::LoadCaseText (what LoadCaseFile reads a file with); table files are looked for in
// gallery/. A case that loads is printed back as JSON and YAML, as manifest.json and `check` do.
Verdict FuzzCaseLoader(std::span<const std::uint8_t> data);

// A CSV file (history.csv, a maneuver table, …): cli::CsvTable::Parse, every column as numbers and
// as text, and the first column as the time of a table schedule of each other column
// (cli::FillTableSchedule), evaluated across its span with each interpolation.
Verdict FuzzTable(std::span<const std::uint8_t> data);

// A C81 airfoil table: cli::ParseC81, and a table that parses through solver::CheckAirfoilTable
// (the Beddoes fits at each Mach number) and the table-mode airfoil across α and M.
Verdict FuzzC81(std::span<const std::uint8_t> data);

// A wake snapshot (.vtp) through cli::ParseVtp, and the same text as a wake.pvd through
// cli::ParseSnapshotTimes.
Verdict FuzzVtp(std::span<const std::uint8_t> data);

// A manifest.json: cli::ParseManifest, its case object (cli::TakeManifestCase) and its start and
// end times (cli::ParseIso8601Utc).
Verdict FuzzManifest(std::span<const std::uint8_t> data);

}  // namespace rotorwake::fuzz

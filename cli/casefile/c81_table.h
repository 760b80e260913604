#pragma once
// C81 airfoil tables, the rotorcraft industry's format for section C_l, C_d, C_m against angle of
// attack and Mach number (docs/case-files.md "Airfoils"):
//
//   line 1            title (A30), then the six counts (6I2): Mach numbers and angles of the
//                     C_l table, of the C_d table, of the C_m table
//   per coefficient   the Mach numbers (7X, 9F7.0, continued on lines that start with 7 blanks),
//                     then one row per angle: α in degrees and one value per Mach number
//                     (10F7.0, continued as 7X, 9F7.0)
//
// Fields are 7 characters wide, so numbers may touch ("-0.1234-0.1250"); the reader takes
// whitespace-separated numbers where a line has them and 7-character fields where it does not,
// and the counts where the title has no room for them as the header's last six integers.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "message_text.h"
#include "rotorwake/solver/airfoil_table.h"

namespace rotorwake::cli {

inline constexpr std::size_t kMaxC81Bytes = 8u << 20;

// `source` names the table in messages (a path); errors say which line and table failed.
Status ParseC81(std::string_view text, std::string_view source, solver::AirfoilTable* table);
Status ReadC81File(const std::filesystem::path& path, solver::AirfoilTable* table);
// The table in C81's fixed columns, each value to as many decimals as fit its 7 characters.
std::string FormatC81(const solver::AirfoilTable& table);

}  // namespace rotorwake::cli

#pragma once
// Case-file spellings of the case enums (docs/case-files.md), shared by the loader and the
// printer so that what `check` prints parses back to the same value.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "frame_case.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::cli {

// Names in enumerator order; every enum here numbers its values 0, 1, 2, …
template <class E>
struct EnumNames;

#define ROTORWAKE_ENUM_NAMES(Enum, ...)                                                  \
  template <>                                                                            \
  struct EnumNames<Enum> {                                                               \
    static constexpr std::array kNames = std::to_array<std::string_view>({__VA_ARGS__}); \
  }

ROTORWAKE_ENUM_NAMES(solver::Rotation, "ccw", "cw");
ROTORWAKE_ENUM_NAMES(solver::TrimMode, "none", "thrust", "torque_balance");
ROTORWAKE_ENUM_NAMES(solver::ManeuverTrim, "prescribed", "vertical_balance");
ROTORWAKE_ENUM_NAMES(solver::RollSequence, "starboard", "port", "sps", "psp");
ROTORWAKE_ENUM_NAMES(solver::SpanwiseSpacing, "uniform", "cosine", "cosine_tip");
ROTORWAKE_ENUM_NAMES(solver::FarWakeModel, "tip", "tip_root", "trailers");
ROTORWAKE_ENUM_NAMES(solver::CoreModel, "vatistas2", "scully", "lamb_oseen", "rankine");
ROTORWAKE_ENUM_NAMES(solver::FieldMethod, "auto", "direct", "tree");
ROTORWAKE_ENUM_NAMES(solver::FieldPrecision, "double", "single");
ROTORWAKE_ENUM_NAMES(FigureKind, "wake", "lift", "directivity", "flow", "history", "identify",
                     "profile");
ROTORWAKE_ENUM_NAMES(FrameView, "top", "side", "rear", "iso");
ROTORWAKE_ENUM_NAMES(solver::ProbeType, "point", "line", "plane");
ROTORWAKE_ENUM_NAMES(solver::ProbeFrame, "hub", "inertial");
ROTORWAKE_ENUM_NAMES(solver::ProbeAverage, "none", "revolution");
ROTORWAKE_ENUM_NAMES(solver::TableTimeUnit, "s", "revs");
ROTORWAKE_ENUM_NAMES(solver::TableInterpolation, "linear", "cubic");
ROTORWAKE_ENUM_NAMES(solver::VtkCompression, "none", "zlib");

#undef ROTORWAKE_ENUM_NAMES

// Schedule kinds as case-file keys, in the order of the alternatives of solver::Schedule.
inline constexpr std::array kScheduleKindNames = std::to_array<std::string_view>(
    {"constant", "ramp", "harmonic", "half_doublet", "pulses", "table"});
static_assert(kScheduleKindNames.size() == std::variant_size_v<solver::Schedule>);

template <class E>
std::span<const std::string_view> EnumNameList() {
  return EnumNames<E>::kNames;
}

template <class E>
std::string_view EnumName(E value) {
  return EnumNames<E>::kNames[static_cast<std::size_t>(value)];
}

template <class E>
std::optional<E> EnumFromName(std::string_view name) {
  const auto& names = EnumNames<E>::kNames;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace rotorwake::cli

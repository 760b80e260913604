# rotorwake::analysis — inflow decomposition, harmonic response, dynamic-inflow identification.
# Depends only on rotorwake::common (its inputs are plain arrays); Ceres stays private (docs/design.md §3).
rotorwake_add_module(analysis SOURCES src INCLUDE include HEADERS_PRIVATE src
  PUBLIC rotorwake::common Eigen3::Eigen PRIVATE Ceres::ceres)

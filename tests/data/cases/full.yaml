# Every key of the case contract, each with a value that differs from its default, so the loader
# test can check that each one arrives (tests/cli/casefile/case_loader_test.cc).
case: full-coaxial
atmosphere: {density_kg_m3: 1.1, speed_of_sound_m_s: 330.0, kinematic_viscosity_m2_s: 1.5e-5}
rotors:
  - name: upper
    blades: 2
    radius_m: 3.81
    solidity: 0.048
    taper_ratio: 0.39
    root_cutout: 0.15
    twist_deg: -8
    omega_rad_s: 40.0
    rotation: cw
    hinge_offset: 0.05
    lock_number: 5.5
    flap_frequency: 1.04
    airfoil: naca0012
    hub_m: [0, 0, 0.7]
    shaft_tilt_deg: 3
  - name: lower
    blades: 2
    radius_m: 3.81
    chord_m: 0.287
    omega_rad_s: 40.0
controls:
  upper: {collective_deg: 9.5, cyclic_c_deg: 0.5, cyclic_s_deg: -1.25}
  lower:
    collective_deg: {ramp: {from: 0, to: 12, rate_deg_s: 200, start_s: 0.1}}
    cyclic_s_deg: 0.75
flight:
  velocity_m_s: [10, -1, {half_doublet: {amplitude: 2, duration_s: 1.5, start_s: 0.5}}]
  attitude_deg: [1, 2, 3]
  rates_deg_s: [4, 5, 6]
ground: {height_m: 4.2}
trim:
  mode: torque_balance
  thrust_coefficient: 0.016
  tolerance: 2.0e-6
  flapping_tolerance_deg: 0.02
  max_iterations: 30
  revolutions_per_iteration: 3
  measured_revolutions: 2
maneuver:
  - {channel: upper.collective_deg, constant: {value: 7}}
  - {channel: lower.cyclic_c_deg, harmonic: {amplitude: 1.5, frequency_hz: 12.5, phase_deg: 30, start_s: 0.2, blade_phase_deg: 90}}
  - {channel: tail.collective_deg, pulses: {amplitude: 3, width_s: 0.25, period_s: 1, start_s: 0.5, count: 3}}
  - {channel: flight.rates_deg_s.p, table: {file: roll_rate.csv, column: p_deg_s, time_column: time_s, time_unit: s, interpolation: cubic}}
  - {channel: flight.attitude_deg.roll, table: {file: roll_rate.csv, column: phi_deg, time_unit: revs}}
  - {channel: flight.velocity_m_s.climb, ramp: {from: 0, to: -3, rate_per_s: 1.5}}
  - {roll: {max_rate_deg_s: 30, max_bank_deg: 45, duration_revs: 8, start_s: 1}}
numerics:
  dpsi_deg: 2.5
  dzeta_deg: 7.5
  wake_turns: 6
  spanwise_panels: 20
  spacing: cosine
  near_wake_deg: 15
  far_wake: {model: tip_root, trailers: 7}
  coupling_corrector: true
  core: {model: lamb_oseen, initial_radius_chords: 0.1, lattice_radius_chords: 0.02, a1: 1.0e-4}
run: {revolutions: 12.5}
output:
  every_deg: 45
  spanwise_every_deg: 15
  bvi: true
  frames:
    - {what: lift, view: top, every_deg: 15}
    - {what: wake}
  probes:
    - {name: below, type: point, point: [0, 1, -2], frame: inertial, average: revolution}
    - {name: rake, type: line, from: [0, 0, -0.76], to: [3.81, 0, -0.76], n: 10, rotor: lower}
    - {name: slice, type: plane, origin: [-4, 0, -4], u: [8, 0, 0], v: [0, 0, 6], nu: 21, nv: 16}

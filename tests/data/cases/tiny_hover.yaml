# A tiny, fast hover case for the `rotorwake run` end-to-end tests (tests/cli/app/run_command_test.cc):
# 2 blades, R = 1 m, coarse grid (Δψ = Δζ = 20°, 1 wake turn, 6 panels), untrimmed at a fixed
# collective, one revolution. Runs in about 20 ms.
case: tiny_hover
rotors:
  - name: main
    blades: 2
    radius_m: 1.0
    chord_m: 0.08
    twist_deg: -8
    omega_rad_s: 100.0
controls:
  main: {collective_deg: 10, cyclic_c_deg: 0, cyclic_s_deg: 0}
trim: {mode: none}
numerics:
  dpsi_deg: 20
  dzeta_deg: 20
  wake_turns: 1
  spanwise_panels: 6
  # r_c0 = 0.2 c as in gallery/hover.yaml: at Δζ = 20° a tip segment is 0.35 m (4.4 c) long, and a
  # thinner core makes the revolution-mean C_T wander more (measured 0.0026–0.0036 with 0.05 c,
  # 0.0032–0.0037 with 0.2 c over 8 revolutions), which the trim test would feel.
  core: {initial_radius_chords: 0.2}
run: {revolutions: 1}
output:
  every_deg: 180

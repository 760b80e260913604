# Hover in ground effect (seed §3.2.1, figs 3.17–3.19): the seed's 3-bladed rotor (σ = 0.075,
# θ_tw = −13°/R) trimmed to C_T = 0.008 with the hub one radius above the ground (method of
# images). The height sweep of fig. 3.17:  --set ground.height_m=0.5 … 3.0 (R = 1 m), and
# --set ground=null for the out-of-ground-effect reference.
case: hover-ige
atmosphere: {density_kg_m3: 1.225, speed_of_sound_m_s: 340.3, kinematic_viscosity_m2_s: 1.46e-5}
rotors:
  - name: main
    blades: 3
    radius_m: 1.0
    solidity: 0.075
    root_cutout: 0.15
    twist_deg: -13
    omega_rad_s: 100.0          # ΩR = 100 m/s
    rotation: ccw
    hinge_offset: 0.0
    lock_number: 6.0
    flap_frequency: 1.0
    airfoil: naca0012
    hub_m: [0, 0, 0]
controls:
  main: {collective_deg: 0, cyclic_c_deg: 0, cyclic_s_deg: 0}   # 0: blade-element initial guess
flight:
  velocity_m_s: [0, 0, 0]
  attitude_deg: [0, 0, 0]
  rates_deg_s: [0, 0, 0]
ground: {height_m: 1.0}
trim: {mode: thrust, thrust_coefficient: 0.008, tolerance: 2.0e-5, flapping_tolerance_deg: 0.05}
numerics:
  dpsi_deg: 10
  dzeta_deg: 10
  wake_turns: 4
  spanwise_panels: 10
  spacing: cosine_tip
  near_wake_deg: 30
  # the inboard sheet in 7 trailers: the ground effect at one radius is converged from
  # about that many on, 3 give half of it (docs/validation.md "Hover in ground effect")
  far_wake: {model: trailers, trailers: 8}
run: {revolutions: 4}
output:
  every_deg: 90
  bvi: false
  probes:
    - {name: side_plane, type: plane, frame: hub, average: revolution,
       origin: [-2.0, 0, -1.0], u: [4.0, 0, 0], v: [0, 0, 1.3], nu: 41, nv: 14}

# Forward flight in ground effect (seed §3.2.2, figs 3.20–3.23): the rotor of gallery/hover-ige.yaml
# one radius above the ground at μ = 0.05 (V = 5 m/s), trimmed to C_T = 0.008 with zero first-harmonic
# flapping. At low advance ratio the wake that reaches the ground is pushed forward and rolls up into
# a ground vortex ahead of the rotor (fig. 3.23); the plane probe on the longitudinal centreline
# averages the flow over each revolution for the streamline figure. Other advance ratios of figs
# 3.20–3.21: --set 'flight.velocity_m_s=[2,0,0]' (μ = 0.02), [8,0,0] (0.08), [10,0,0] (0.1).
case: forward-flight-ige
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
  velocity_m_s: [5, 0, 0]     # forward, side, climb: μ = 0.05
  attitude_deg: [0, 0, 0]
  rates_deg_s: [0, 0, 0]
ground: {height_m: 1.0}
trim: {mode: thrust, thrust_coefficient: 0.008, tolerance: 2.0e-5, flapping_tolerance_deg: 0.1}
numerics:
  dpsi_deg: 10
  dzeta_deg: 10
  wake_turns: 4
  spanwise_panels: 10
  spacing: cosine_tip
  near_wake_deg: 30
  # the inboard sheet resolved as in hover-ige.yaml (docs/validation.md "Hover in ground effect")
  far_wake: {model: trailers, trailers: 8}
run: {revolutions: 4}
output:
  every_deg: 90
  bvi: false
  probes:
    # x aft in the hub frame: the plane runs from 3 R ahead of the hub to 2 R behind it, from the
    # ground (1 R below the hub) to 0.3 R above the disk.
    - {name: centreline, type: plane, frame: hub, average: revolution,
       origin: [-3.0, 0, -1.0], u: [5.0, 0, 0], v: [0, 0, 1.3], nu: 51, nv: 14}

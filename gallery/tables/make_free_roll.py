#!/usr/bin/env python3
"""Writes free_roll.csv: body roll histories standing in for the seed's GENHEL free-flight rolls
(§4.3.1, figs 4.24-4.26 and 4.41-4.43). From steady descending flight at mu = 0.093 the pilot
rolls into a 15 deg banked turn over 0.5 s: a sin^2 roll-rate pulse of 60 deg/s peak (the seed's
"over 50-60 deg/s"), a slower continued roll that overshoots the target by 6 deg, and the
pilot's correction back to 15 deg starting at the end of the 11th revolution (the seed: "the pilot
overshoots the target bank angle and has to bank slightly to port"). The bank angle is the exact
integral of the rate. Columns: time_s, then phi and p for the starboard roll and the port mirror.
The seed's 1 s and 5 s rolls: T_ROLL = 1 (35 deg/s) or 5 (6 deg/s) with P_MAX = 2 * 15 / T_ROLL."""
import math

OMEGA = 27.0                       # rad/s, the UH-60-like rotor
T_REV = 2.0 * math.pi / OMEGA
T0, T_ROLL, P_MAX = 2.0 * T_REV, 0.5, 60.0        # the main roll: 15 deg in 0.5 s
T_DRIFT, P_DRIFT = 1.5, 8.0                       # the overshoot: +6 deg over 1.5 s
T_FIX, P_FIX = 0.6, 20.0                          # the correction: -6 deg over 0.6 s
T_FIX0 = 11.0 * T_REV
DT, T_END = 0.01, 20.0 * T_REV


def pulse(t, start, duration, peak):
    """peak * sin^2(pi s) on [start, start + duration] and its integral."""
    s = (t - start) / duration
    if s <= 0.0:
        return 0.0, 0.0
    if s >= 1.0:
        return 0.0, 0.5 * peak * duration
    rate = peak * math.sin(math.pi * s) ** 2
    angle = peak * duration * (0.5 * s - math.sin(2.0 * math.pi * s) / (4.0 * math.pi))
    return rate, angle


def roll(t):
    p = phi = 0.0
    for start, duration, peak in ((T0, T_ROLL, P_MAX), (T0 + T_ROLL, T_DRIFT, P_DRIFT),
                                  (T_FIX0, T_FIX, -P_FIX)):
        r, a = pulse(t, start, duration, peak)
        p += r
        phi += a
    return phi, p


with open("free_roll.csv", "w") as f:
    f.write("# units: time_s=s, phi_starboard_deg=deg, p_starboard_deg_s=deg/s, "
            "phi_port_deg=deg, p_port_deg_s=deg/s\n")
    f.write("# synthetic free-flight roll into a 15 deg bank (gallery/tables/make_free_roll.py)\n")
    f.write("time_s,phi_starboard_deg,p_starboard_deg_s,phi_port_deg,p_port_deg_s\n")
    n = int(round(T_END / DT))
    for i in range(n + 1):
        t = i * DT
        phi, p = roll(t)
        f.write("%.2f,%.6f,%.6f,%.6f,%.6f\n" % (t, phi, p, -phi, -p))

#!/usr/bin/env python3
"""Writes quickstop.csv: a point-mass quickstop (seed §4.3.3, figs 4.67–4.68) standing in for the
GENHEL histories the seed prescribed. From μ = 0.093 on a −6° path (V = 20.5 m/s) the body pitches
nose-up by a smooth pulse to 35° over 5 s; with T cos θ = W the thrust's backward tilt decelerates
the CG at g tan θ, to 4 m/s (near hover); the descent is arrested with the flare. Columns: time_s, pitch
attitude, pitch rate (its exact derivative), forward speed, climb speed."""
import math

G = 9.80665
V0 = 0.093 * 220.9                      # μ ΩR
CLIMB0 = V0 * math.sin(math.radians(-6.0))
THETA_MAX, T_START, T_PITCH = 35.0, 0.5, 5.0
DT, T_END = 0.02, 8.0

def theta_deg(t):
    s = (t - T_START) / T_PITCH
    return THETA_MAX * math.sin(math.pi * s) ** 2 if 0.0 <= s <= 1.0 else 0.0

def q_deg_s(t):
    s = (t - T_START) / T_PITCH
    if not 0.0 <= s <= 1.0:
        return 0.0
    return THETA_MAX * math.pi / T_PITCH * math.sin(2.0 * math.pi * s)

rows, v, t = [], V0 * math.cos(math.radians(-6.0)), 0.0
while t <= T_END + 1e-9:
    th = theta_deg(t)
    flare = min(1.0, max(0.0, (t - T_START) / T_PITCH))
    climb = CLIMB0 * (1.0 - flare)
    rows.append((t, th, q_deg_s(t), v, climb))
    v = max(0.0, v - G * math.tan(math.radians(th)) * DT)
    t += DT

with open("quickstop.csv", "w") as f:
    f.write("# units: time_s=s, theta_deg=deg, q_deg_s=deg/s, forward_m_s=m/s, climb_m_s=m/s\n")
    f.write("# synthetic point-mass quickstop (gallery/tables/make_quickstop.py)\n")
    f.write("time_s,theta_deg,q_deg_s,forward_m_s,climb_m_s\n")
    for r in rows:
        f.write("%.2f,%.6f,%.6f,%.6f,%.6f\n" % r)

#!/usr/bin/env bash
# A new user's first day, end to end, as docs/install.md and the README tell it, with the
# executable installed into a fresh prefix (not the build tree):
#   - `rotorwake airfoil` writes the built-in section as a C81 table, the file a user edits into
#     their own; a UH-60-sized hover case takes it outboard of 0.8 R (built-in NACA 0012 inboard);
#   - `rotorwake check` accepts the case and `rotorwake run` runs it (probes, BVI, wake files);
#   - the Python reader, pip-installed as python/README.md says, loads the run, and every CSV
#     loads with Python's csv module and pandas' defaults (tests/support/read_csvs_with_defaults.py);
#   - `rotorwake run DIR/case.yaml` (the resolved case and its copied table) reproduces the run:
#     history.csv and spanwise.csv byte for byte.
# Usage: new_user_test.sh BUILD_DIR SOURCE_DIR. Label `slow` (about 5 s on the 2-core machine).
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "new_user_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
export PATH="$scratch/prefix/bin:$PATH"
[ "$(command -v rotorwake)" = "$scratch/prefix/bin/rotorwake" ] || fail "rotorwake not from the prefix"
mkdir "$scratch/work" && cd "$scratch/work"

rotorwake airfoil --mach 0,0.2,0.4,0.5,0.6,0.7,0.8 -o tip.c81 || fail "rotorwake airfoil"
cat > hover.yaml <<'CASE'
case: first_hover
rotors:
  - name: main
    blades: 4
    radius_m: 8.18
    chord_m: 0.53
    twist_deg: -16
    root_cutout: 0.1
    omega_rad_s: 27.0
    airfoil:
      - {from_r: 0, name: naca0012}
      - {from_r: 0.8, c81: tip.c81}
controls:
  main: {collective_deg: 18}
trim: {mode: none}
numerics: {dpsi_deg: 15, dzeta_deg: 15, wake_turns: 2, spanwise_panels: 10}
run: {revolutions: 3}
output:
  every_deg: 90
  vtk_compression: zlib
  bvi: true
  probes:
    - {name: rake, type: line, from: [0, 0.8, -1.6], to: [0, 8.18, -1.6], n: 8}
    - {name: disk, type: plane, origin: [-8, 0, -2], u: [16, 0, 0], v: [0, 0, 1], nu: 9, nv: 3}
CASE
rotorwake check hover.yaml > resolved.yaml 2> check.log || { cat check.log; fail "check refused the case"; }
grep -q "fitted Beddoes parameters" check.log || { cat check.log; fail "check printed no table fit"; }
rotorwake run hover.yaml -q --out run > run.log 2>&1 || { cat run.log; fail "run failed"; }
[ -f run/tables/tip.c81 ] || fail "the run did not keep its table in run/tables/"

python=/usr/bin/python3
[ -x "$python" ] || python=python3
cp -r "$source/python" python
"$python" -m pip install -q --no-deps --no-build-isolation --target site ./python > pip.log 2>&1 \
  || { cat pip.log; fail "pip install ./python"; }
PYTHONPATH=site "$python" - run <<'PY' || fail "the Python reader"
import sys
import numpy as np
import rotorwake
run = rotorwake.read_run(sys.argv[1])
assert run.complete, run.manifest["status"]
assert run.units("history")["main.CT"] == "-"
ct = run.history["main.CT"].iloc[-1]
assert 0.002 < ct < 0.02, ct
step = run.wake_steps[-1]
assert len(run.wake(step)["main"]) == run.manifest["summary"]["wake"]["filaments"]
grid = run.plane_probe("disk", step)
assert grid["velocity_m_s"].shape == (3, 9, 3), grid["velocity_m_s"].shape
assert np.isfinite(run.probes["rake"][["u_m_s", "v_m_s", "w_m_s"]].to_numpy()).all()
print(f"first_hover: C_T {ct:.5f}, {len(run.wake_steps)} snapshots")
PY
"$python" "$source/tests/support/read_csvs_with_defaults.py" run || fail "a CSV does not load with defaults"

rotorwake run run/case.yaml -q --out rerun > rerun.log 2>&1 || { cat rerun.log; fail "run/case.yaml"; }
for f in history.csv spanwise.csv; do
  cmp -s "run/$f" "rerun/$f" || fail "rerunning run/case.yaml changed $f"
done
echo "new_user_test: airfoil table, check, run, Python reader, pandas defaults, rerun from case.yaml"

#!/usr/bin/python3
"""Every numeric key's documented range, through the real program (issue 28 §5).

ConfigFuzz (tests/unit/config) checks inputs against the range table itself, so a wrong bound
in lib/sim/config_ranges.cpp cannot fail it. Here the bounds are written down independently,
each with its reason where it is not obvious, and for every numeric key the program is asked
`saltation config --check EMPTY.toml --set key=value`:
- just outside each bound (the neighbouring double, or the neighbouring integer): exit 1, the
  key named on stderr, nothing written;
- at a closed bound: exit 0 (accepted);
- at an open bound (one that another key's range makes unreachable, e.g. launch.max_height_diameters
  must exceed launch.min_height_diameters >= 0.5): exit 1 naming the key, and the neighbouring
  double inside: exit 0.
The companions of a bound (other keys set with it, so that a combination check such as the
time step or the wind grid does not refuse the bound itself) are the same on both sides.
Integer keys are also given values that a 32-bit field would wrap into their range.
Then a few real `run`, `prepare-bed` and `reproduce` commands with bad values: exit 1, the key
named, no output file or folder.
The keys checked must be exactly the keys `config --defaults` shows a range for.

    check_config_bounds.py <saltation binary> <scratch folder>
"""
import math
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field

BIN, DIR = os.path.abspath(sys.argv[1]), sys.argv[2]
CUSTOM = ['geometry.preset="custom"']  # the geometry.* numbers count only with the custom preset


@dataclass
class Key:
    name: str
    lo: float
    hi: float
    kind: str = "real"  # "real", "int" or "list" (of reals)
    why: str = ""
    lo_open: bool = False  # unreachable: refused at the bound, accepted just inside
    hi_open: bool = False
    lo_with: list = field(default_factory=list)  # companions at (and just outside) the lower bound
    hi_with: list = field(default_factory=list)


LARGEST_EXACT_INTEGER = 2**53 - 1
# A quarter of d = 1e-6 m: the wind grid spans the 400 d box in 1600 cells (at least 10).
FINE_GRID = ["wind.grid_spacing=2.5e-7"]
# 150 steps per collision: the time step 9.2e-7 s fits in a sample interval of 1e-6 s.
SHORT_STEP = ["time.steps_per_collision=150"]

KEYS = [
    Key("run.seed", 0, LARGEST_EXACT_INTEGER, "int",
        "unsigned; stored as int64, but the range check, saltation diff and JSON readers see a double, "
        "exact for every integer only up to 2^53"),
    Key("run.sample", 0, LARGEST_EXACT_INTEGER, "int", "as run.seed"),
    Key("run.fixed_layer_height_diameters", 0, 1000, why="a height above the floor"),
    Key("grains.mean_diameter", 1e-6, 0.01, why="1 um dust to 1 cm gravel", lo_with=FINE_GRID),
    Key("grains.relative_std", 0, 0.3, why="0: one size; every diameter positive is the separate product check"),
    Key("grains.truncation_sigmas", 0, 3.0 / 0.9,
        why="3/0.9 since c0cb367 (no reason recorded); relative_std * truncation_sigmas < 0.95 is checked apart"),
    Key("grains.density", 100, 20000),
    Key("grains.gravity", 0.1, 100, why="Pluto to Jupiter; g = 0 would never let the bed settle"),
    Key("geometry.length_x_diameters", 2, 1e5, why="two grains across; two neighbour cells are checked in metres"),
    Key("geometry.height_diameters", 10, 1e6),
    Key("geometry.length_y_diameters", 2, 1e5, why="as length_x"),
    Key("geometry.bed_grains", 1, 1e6, "int", "a bed has a grain"),
    Key("contact.stiffness", 1e-3, 1e6),
    Key("contact.restitution", 0.01, 1,
        why="1 is elastic; e -> 0 needs an unbounded damping rate, below 0.01 the calibration is not trusted"),
    Key("contact.wall_stiffness", 1e-3, 1e6),
    Key("contact.wall_restitution", 0.01, 1, why="as contact.restitution"),
    Key("contact.constant_damping", 0, 1, why="0: calibrated for the mean pair"),
    Key("wind.shear_velocity", 0.01, 5),
    Key("wind.von_karman", 0.1, 1, why="measured 0.4 (model.md §1)"),
    Key("wind.roughness_length", 1e-9, 1e-3, why="ln((z - h)/z_0) needs z_0 > 0"),
    # At 1 cm the default 400 d box (8 cm) would have 8 cells: a 1000 d box has 20.
    Key("wind.grid_spacing", 1e-7, 0.01, hi_with=CUSTOM + ["geometry.height_diameters=1000"]),
    Key("wind.update_interval", 0, 1, why="0: every step"),
    Key("wind.relaxation_weight", 1e-4, 1, why="a weight of the new field; time-relaxation's <= 0.01 is checked apart"),
    Key("wind.tolerance", 1e-12, 1e-3,
        why="looser, the coupling no longer conserves momentum to the runs' precision; tighter is round-off"),
    Key("wind.max_sweeps", 3, 10000, "int", "the root find's bracket alone takes two sweeps"),
    Key("wind.instability_steps", 2, 1e6, "int", "an alternating sign needs two steps"),
    Key("wind.instability_threshold", 0, 10),
    Key("wind.fluid_density", 1e-3, 100),
    Key("wind.kinematic_viscosity", 1e-7, 0.01),
    # 1e5 grains fill at most 30 % of the launch slab only if it is 465 d thick or more.
    Key("launch.grains", 0, 1e5, "int", "0: nothing launched",
        hi_with=CUSTOM + ["geometry.height_diameters=1000", "launch.max_height_diameters=600"]),
    Key("launch.min_height_diameters", 0.5, 1e5,
        why="half a grain above h, so that a launched grain does not start inside the bed; the upper bound "
            "is open because launch.max_height_diameters (at most 1e5) must exceed it",
        hi_open=True,
        hi_with=CUSTOM + ["geometry.height_diameters=2e5", "launch.max_height_diameters=1e5", "launch.grains=0"]),
    Key("launch.max_height_diameters", 0.5, 1e5,
        why="open below: it must exceed launch.min_height_diameters (at least 0.5)", lo_open=True,
        lo_with=["launch.min_height_diameters=0.5", "launch.grains=0"],
        hi_with=CUSTOM + ["geometry.height_diameters=2e5"]),
    Key("launch.velocity_x", -30, 30, why="about the fastest wind in the paper's box (u* = 1.8 m/s at its top)"),
    Key("launch.velocity_z", -30, 30, why="as velocity_x"),
    # 100 grains rained into 2 d of the 50 d x 7.5 d footprint fill 27 % (at most 30 %).
    Key("bed_preparation.rain_height_diameters", 2, 1e6,
        why="open above: it must be below geometry.height_diameters (at most 1e6)", hi_open=True,
        lo_with=CUSTOM + ["geometry.bed_grains=100"], hi_with=CUSTOM + ["geometry.height_diameters=1e6"]),
    Key("bed_preparation.settle_kinetic_energy", 1e-12, 1),
    Key("bed_preparation.min_settle_time", 0, 100,
        why="open above: bed_preparation.max_settle_time (at most 100 s) must exceed it", hi_open=True,
        hi_with=["bed_preparation.max_settle_time=100"]),
    Key("bed_preparation.max_settle_time", 1e-3, 100, lo_with=["bed_preparation.min_settle_time=0"]),
    Key("time.steps_per_collision", 10, 10000, "int", "model.md §3: validation rejects fewer than 10"),
    Key("time.end_time", 1e-3, 1e4, why="at least one sample", lo_with=["time.sample_interval=0.001"]),
    Key("time.sample_interval", 1e-6, 0.005, why="model.md §4: sample at least every 5 ms", lo_with=SHORT_STEP),
    Key("time.profile_interval", 1e-6, 1e4, lo_with=SHORT_STEP + ["time.sample_interval=1e-6"]),
    Key("time.snapshot_interval", 0, 1e4, why="0: none"),
    Key("time.checkpoint_interval", 1e-3, 1e6, lo_with=["time.sample_interval=0.001"]),
    Key("time.bed_height_interval", 1e-7, 10),
    Key("bed_height.transport_base_offset_diameters", 0, 100),
    Key("measurement.fast_grain_threshold", 0, 100),
    Key("measurement.profile_bin_diameters", 0.01, 100),
    # The counting offsets must lie below the profile top (1.5 d and more would not).
    Key("measurement.profile_top_diameters", 1, 1e6, lo_with=["measurement.height_offsets_diameters=[0.0, 0.5, 1.0]"]),
    Key("measurement.wind_probe_diameters", 0, 1e6, "list"),
    Key("measurement.height_offsets_diameters", 0, 1e6, "list", "each also at most the profile top",
        hi_with=["measurement.profile_top_diameters=1e6"]),
    Key("measurement.speed_thresholds", 1e-6, 100, "list", "a speed above zero"),
    # Saturation in space (model.md §11): at the upper bounds the box is as long, so that the
    # slab length divides it and the stretch lies inside it on slab boundaries.
    Key("space.slab_length_diameters", 0, 1e5, why="0: one slab; a slab length must divide the box",
        hi_with=CUSTOM + ["geometry.length_x_diameters=1e5"]),
    Key("space.shear_velocity_2", 0.01, 5, why="as wind.shear_velocity"),
    Key("space.stretch_begin_diameters", 0, 1e5, why="inside the box, not above the stretch's end",
        hi_with=CUSTOM + ["geometry.length_x_diameters=1e5", "space.stretch_end_diameters=1e5"]),
    Key("space.stretch_end_diameters", 0, 1e5, why="inside the box", hi_with=CUSTOM + ["geometry.length_x_diameters=1e5"]),
]

# Integer keys held in an int: 2^32 + v would become v if the value were cast before it is checked.
INT32_KEYS = {"geometry.bed_grains", "launch.grains", "wind.max_sweeps", "wind.instability_steps",
              "time.steps_per_collision"}

failures = []
shutil.rmtree(DIR, ignore_errors=True)
os.makedirs(os.path.join(DIR, "input"))
WORK = os.path.join(DIR, "work")  # the commands' current folder: must stay empty
os.makedirs(WORK)
EMPTY = os.path.join(DIR, "input", "empty.toml")
open(EMPTY, "w").close()


def literal(key, v):
    if key.kind == "int":
        return str(v)
    text = repr(float(v))  # the shortest text that reads back as exactly this double
    return f"[{text}]" if key.kind == "list" else text


def check(args, accepted, name, what):
    """Runs `saltation *args` in WORK; refused means exit 1 naming `name`, and nothing written."""
    p = subprocess.run([BIN, *args], cwd=WORK, capture_output=True, text=True)
    left = os.listdir(WORK)
    if left:
        failures.append(f"{what}: wrote {left}")
        for entry in left:
            path = os.path.join(WORK, entry)
            shutil.rmtree(path) if os.path.isdir(path) else os.remove(path)
    if accepted and p.returncode != 0:
        failures.append(f"{what}: refused (exit {p.returncode}): {p.stderr.strip()}")
    elif not accepted and (p.returncode != 1 or name not in p.stderr):
        failures.append(f"{what}: exit {p.returncode}, expected 1 naming {name}: {p.stderr.strip()}")
    return p


def config_check(key, v, companions, accepted, label):
    sets = [a for c in companions for a in ("--set", c)]
    value = literal(key, v)
    check(["config", "--check", EMPTY, *sets, "--set", f"{key.name}={value}"], accepted, key.name,
          f"{key.name} = {value} ({label}{', with ' + ' '.join(companions) if companions else ''})")


for key in KEYS:
    step = (lambda x, d: x + d) if key.kind == "int" else (lambda x, d: math.nextafter(x, d * math.inf))
    lo = int(key.lo) if key.kind == "int" else float(key.lo)
    hi = int(key.hi) if key.kind == "int" else float(key.hi)
    config_check(key, step(lo, -1), key.lo_with, False, "just below the lower bound")
    config_check(key, lo, key.lo_with, not key.lo_open, "the lower bound")
    if key.lo_open:
        config_check(key, step(lo, 1), key.lo_with, True, "just inside the open lower bound")
    config_check(key, hi, key.hi_with, not key.hi_open, "the upper bound")
    if key.hi_open:
        config_check(key, step(hi, -1), key.hi_with, True, "just inside the open upper bound")
    config_check(key, step(hi, 1), key.hi_with, False, "just above the upper bound")
    if key.name in INT32_KEYS:
        config_check(key, 2**32 + lo, key.lo_with, False, "2^32 + the lower bound")

# The keys that have a range are exactly those above.
defaults = subprocess.run([BIN, "config", "--defaults"], capture_output=True, text=True, check=True).stdout
shown, section, ranged = set(), None, False
for line in defaults.splitlines():
    if m := re.fullmatch(r"\[(\w+)\]", line):
        section = m.group(1)
    elif line.startswith("#"):
        ranged = "Allowed: [" in line
    elif m := re.match(r"(\w+) = ", line):
        if ranged:
            shown.add(f"{section}.{m.group(1)}")
        ranged = False
tested = {k.name for k in KEYS}
if shown != tested:
    failures.append(f"keys with a range but no bounds here: {sorted(shown - tested)}; "
                    f"bounds here for keys without a range: {sorted(tested - shown)}")

# The real commands refuse before they write anything.
small = ['geometry.preset="custom"', "geometry.length_x_diameters=8.0", "geometry.length_y_diameters=4.0",
         "geometry.bed_grains=60", "launch.grains=3", "bed_preparation.rain_height_diameters=30.0"]
small_sets = [a for c in small for a in ("--set", c)]
real = [
    (["prepare-bed", *small_sets, "--set", "contact.restitution=0.009999999999999998", "-o", "bed.h5"],
     "contact.restitution"),
    (["prepare-bed", *small_sets, "--set", "geometry.bed_grains=4294967297", "-o", "bed.h5"], "geometry.bed_grains"),
    (["run", *small_sets, "--set", "wind.shear_velocity=5.000000000000001", "--bed", "bed.h5", "-o", "run.h5"],
     "wind.shear_velocity"),
    (["run", *small_sets, "--set", "launch.max_height_diameters=0.5", "--set", "launch.min_height_diameters=0.5",
      "--bed", "bed.h5", "-o", "run.h5"], "launch.max_height_diameters"),
    (["run", *small_sets, "--set", "time.sample_interval=0.005000000000000001", "--bed", "bed.h5", "-o", "run.h5"],
     "time.sample_interval"),
    (["reproduce", "--preset", "quick", *small_sets, "--set", "time.steps_per_collision=9", "--out", "rep"],
     "time.steps_per_collision"),
    (["reproduce", "--preset", "quick", *small_sets, "--set", "run.seed=9007199254740992", "--out", "rep"], "run.seed"),
    # A u* of the sweep, not of --set: each point's configuration is checked before the folder is made.
    (["reproduce", "--preset", "quick", *small_sets, "--shear-velocities", "0.6", "5.5", "--out", "rep"],
     "wind.shear_velocity"),
]
for args, name in real:
    check(args, False, name, " ".join(args[:1] + args[-4:]))

for f in failures:
    print("FAIL", f)
checked = sum(4 + k.lo_open + k.hi_open + (k.name in INT32_KEYS) for k in KEYS)
print(f"{len(KEYS)} keys, {checked} bound checks with config --check, {len(real)} real commands: "
      f"{len(failures)} failures")
sys.exit(1 if failures else 0)

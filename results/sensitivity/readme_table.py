#!/usr/bin/python3
"""The README's table of the issue's questions, from this folder's study.json.

    /usr/bin/python3 results/sensitivity/readme_table.py [results/sensitivity/study.json]

Each cell is the value under the transport base; for a variation, its difference from the
base with the 95 % paired interval in brackets, in bold where the verdict is "moves". The
base's own cells carry the interval of its value. Written so that the table is remade from the
committed study.json, not by hand (it grows with every variation of the study).
"""
import json
import sys
from pathlib import Path


def fmt(x, scale=1.0):
    return f"{x * scale:.3g}" if x is not None else "–"


def signed(x, scale=1.0):
    return f"{x * scale:+.3g}".replace("-", "\u2212")  # the README's minus sign


def cell(row, scale=1.0):
    if row is None or row["value"] is None:
        return "–"
    value = fmt(row["value"], scale)
    if row["verdict"] == "base":  # the base row: the interval of its own value
        if row["low"] is None:
            return f"{value} (no interval)"
        return f"{value} [{fmt(row['low'], scale)}, {fmt(row['high'], scale)}]"
    if row["low"] is None or row["difference"] is None:
        return f"{value} (no interval)"
    text = (f"{value} ({signed(row['difference'], scale)} "
            f"[{signed(row['low'], scale)}, {signed(row['high'], scale)}])")
    return f"**{text}**" if row["verdict"] == "moves" else text


def main():
    path = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).with_name("study.json"))
    study = json.loads(path.read_text())
    rows = {}
    for r in study["rows"]:
        key = (r["variation"], r["quantity"], r["selection"], r["protocol"], r["shear_velocity"])
        rows[key] = r

    def get(variation, quantity, protocol, u, selection="transport_base"):
        return rows.get((variation, quantity, selection, protocol, u))

    lowest = min(study["shear_velocities"])
    columns = [
        ("L_s(1.2) launch [mm]", lambda v: cell(get(v, "L_s", "launch", 1.2), 1e3)),
        ("L_s(1.2) step [mm]", lambda v: cell(get(v, "L_s", "step", 1.2), 1e3)),
        ("L_s g/V_s² launch 1.2", lambda v: cell(get(v, "L_s_over_V2g", "launch", 1.2))),
        ("launch 1.8", lambda v: cell(get(v, "L_s_over_V2g", "launch", 1.8))),
        ("step 1.2", lambda v: cell(get(v, "L_s_over_V2g", "step", 1.2))),
        ("step 1.8", lambda v: cell(get(v, "L_s_over_V2g", "step", 1.8))),
        ("λ_M/λ_V(1.2) launch", lambda v: cell(get(v, "rate_M_over_V", "launch", 1.2))),
        ("step", lambda v: cell(get(v, "rate_M_over_V", "step", 1.2))),
        (f"sustaining at {lowest:g}", lambda v: sustaining(get(v, "sustained_fraction", "launch",
                                                                lowest, ""), study["samples"])),
    ]
    print("| variation | " + " | ".join(c[0] for c in columns) + " |")
    print("|---|" + "---|" * len(columns))
    for v in study["variations"]:
        name = v["name"] if isinstance(v, dict) else v
        print(f"| {name} | " + " | ".join(c[1](name) for c in columns) + " |")


def sustaining(row, samples):
    if row is None or row["value"] is None:
        return "–"
    return f"{round(row['value'] * samples)} of {samples}"


if __name__ == "__main__":
    main()

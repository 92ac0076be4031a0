"""Study (not a timing benchmark): every objective of S1002 and of RSFT candidates at the corners and the
centre of the paper's α box, on the default config, at vehicle.dt_s = 1 ms and 0.5 ms against 0.25 ms
(issue 44's step study): the eleven objectives of `wpfts evaluate` (RD has its own step, rd.dt_s), the
critical speed by the paper's deceleration method, and the creep forces' step figure of each track run.
Prints one line per profile and step and the relative differences; writes the table to --out (CSV).

Usage: python bench/study_objective_step.py [--out FILE] [--steps 2.5e-4 5e-4 1e-3] [--profiles NAME ...]"""

import argparse
import json
import tempfile
from pathlib import Path

import pandas as pd
import yaml

from wpfts.cli import main as wpfts
from wpfts.profiles import rsft, wheel_profile, write_profile

REPO = Path(__file__).resolve().parents[1]
#: (name, α1, α2): the baseline and the α box's corners and centre (the corners span the candidates'
#: conicity, 0.004 … 0.29 at 3 mm, and their flange contact)
PROFILES = {
    "S1002": None,
    "a0.95_0.98": (0.95, 0.98),
    "a0.95_1.02": (0.95, 1.02),
    "a1.05_0.98": (1.05, 0.98),
    "a1.05_1.02": (1.05, 1.02),
    "a1.025_1.00": (1.025, 1.0),
}


def evaluate(wheel_file: Path, dt: float, work: Path) -> dict:
    cfg = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    cfg["vehicle"]["dt_s"] = dt
    c = work / f"c_{dt:g}.yaml"
    c.write_text(yaml.safe_dump(cfg))
    out = work / f"{wheel_file.stem}_{dt:g}.json"
    wpfts(["evaluate", "--wheel", str(wheel_file), "--config", str(c), "--out", str(out)])
    doc = json.loads(out.read_text())
    return {**doc["objectives"], "creep_step_p999": doc["details"].get("creep_step_p999"), "status": doc["status"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="objective_step.csv")
    ap.add_argument("--steps", type=float, nargs="+", default=[2.5e-4, 5e-4, 1e-3])
    ap.add_argument("--profiles", nargs="+", default=list(PROFILES))
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        base = wheel_profile("S1002", 1e-4)
        for name in a.profiles:
            alphas = PROFILES[name]
            f = work / f"{name}.csv"
            write_profile(base if alphas is None else rsft(base, *alphas), f)
            for dt in a.steps:
                r = {"profile": name, "dt_s": dt, **evaluate(f, dt, work)}
                rows.append(r)
                print(json.dumps(r), flush=True)
    t = pd.DataFrame(rows)
    t.to_csv(a.out, index=False)
    ref = t[t.dt_s == min(a.steps)].set_index("profile")
    objs = [c for c in t.columns if c not in ("profile", "dt_s", "status", "creep_step_p999")]
    for dt in sorted(a.steps)[1:]:
        d = t[t.dt_s == dt].set_index("profile")
        rel = (d[objs] - ref[objs]) / ref[objs].abs()
        print(f"\nrelative difference at {dt:g} s against {min(a.steps):g} s (%):")
        print((rel * 100).round(3).to_string())
        print("creep_step_p999:", d["creep_step_p999"].round(2).to_dict())


if __name__ == "__main__":
    main()

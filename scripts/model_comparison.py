#!/usr/bin/env python3
"""Plans every MotionBenchMaker problem of a robot with two collision models side by side
(the same planner, seed and budget), each run's path also checked against the robot's
original meshes (jitstar plan --mesh-check), and writes a table of both.

    scripts/model_comparison.py --robot panda --generated ../shared/data/robots/panda/panda.urdf \
        --out docs/results/generated-model [--time 1] [--planner JITstar] [--jitstar build/bin/jitstar]

The first model is the preset (its shipped spherized URDF and SRDF); the second is the
given URDF loaded as it is: its links spherised automatically and, with no SRDF, its
self-collision pairs generated. Problems run one after another (one core), alternating
the two models, so that both see the same machine load.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path


def run(jitstar, robot, scene, request, args, out):
    cmd = [jitstar, "plan", "--robot", robot, "--scene", str(scene), "--request", str(request),
           "--planner", args.planner, "--time", str(args.time), "--seed", str(args.seed),
           "--mesh-check", "--out", str(out)]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode not in (0, 3):
        return {"error": (p.stderr or p.stdout).strip().splitlines()[-1:], "status": p.returncode,
                "wall": wall}
    j = json.loads(out.read_text())
    mesh = j.get("mesh_check") or {}
    return {
        "status": p.returncode,
        "solved": bool(j.get("solved")),
        "t_init": j.get("initial_solution_time"),
        "length": j.get("final_cost"),
        "mesh_valid": (mesh.get("colliding_states") == 0) if j.get("solved") else None,
        "mesh_colliding_states": mesh.get("colliding_states"),
        "mesh_self_colliding_states": mesh.get("self_colliding_states"),
        "wall": wall,
    }


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def summary(records):
    solved = [r for r in records if r.get("solved")]
    # An unsolved problem counts as infinite in the medians, as in the campaigns' tables.
    inf = float("inf")
    t = [r["t_init"] if r.get("solved") else inf for r in records]
    c = [r["length"] if r.get("solved") else inf for r in records]
    mesh = [r for r in solved if r.get("mesh_valid") is not None]
    return {
        "problems": len(records),
        "solved": len(solved),
        "errors": sum(1 for r in records if "error" in r),
        "t_init_median": statistics.median(t) if t else None,
        "length_median": statistics.median(c) if c else None,
        "mesh_valid": sum(1 for r in mesh if r["mesh_valid"]),
        "mesh_checked": len(mesh),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robot", default="panda", help="preset: panda or baxter")
    ap.add_argument("--generated", required=True, help="the URDF with its own collision geometry")
    ap.add_argument("--families", default="", help="comma list (default: every family of the robot)")
    ap.add_argument("--time", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--planner", default="JITstar")
    ap.add_argument("--jitstar", default="build/bin/jitstar")
    ap.add_argument("--data", default=os.environ.get("JITSTAR_DATA_DIR", "../shared/data"))
    ap.add_argument("--out", required=True)
    args = ap.parse_args()

    out = Path(args.out)
    (out / "runs").mkdir(parents=True, exist_ok=True)
    mbm = Path(args.data) / "mbm" / args.robot
    families = args.families.split(",") if args.families else sorted(p.name for p in mbm.iterdir() if p.is_dir())
    models = {"shipped": args.robot, "generated": args.generated}
    records = {name: [] for name in models}
    for family in families:
        for scene in sorted((mbm / family).glob("scene*.yaml")):
            number = scene.stem[len("scene"):]
            request = mbm / family / f"request{number}.yaml"
            for name, robot in models.items():
                r = run(args.jitstar, robot, scene, request, args, out / "runs" / f"{family}-{number}-{name}.json")
                r.update(family=family, number=number)
                records[name].append(r)
                print(f"{family} {number} {name}: " + (f"solved t_init {r['t_init']:.4g} s length {r['length']:.4g} mesh-valid {r['mesh_valid']}"
                      if r.get("solved") else f"not solved ({r.get('error') or r.get('status')})"), flush=True)
    version = subprocess.run([args.jitstar, "--version"], capture_output=True, text=True).stdout.strip()
    result = {"version": version, "command": " ".join(sys.argv), "time": args.time, "seed": args.seed,
              "planner": args.planner, "models": models,
              "summary": {name: summary(rs) for name, rs in records.items()}, "runs": records}
    (out / "results.json").write_text(json.dumps(result, indent=1))
    lines = [f"# {args.robot}: the shipped sphere model against the one made from `{args.generated}`", "",
             f"{version}; `{' '.join(sys.argv)}`", "",
             f"{args.planner}, {args.time} s per plan (the request's attempts share it), seed {args.seed}; medians over the problems, an unsolved one counted as infinite; every solved path checked against the meshes every 0.002 rad (`--mesh-check`).", "",
             "| model | solved | t_init median (s) | length median | paths mesh-valid |", "| --- | --- | --- | --- | --- |"]
    for name, s in result["summary"].items():
        lines.append(f"| {name} (`{models[name]}`) | {s['solved']}/{s['problems']} | {s['t_init_median']:.4g} | {s['length_median']:.4g} | {s['mesh_valid']}/{s['mesh_checked']} |")
    a, b = result["summary"]["shipped"], result["summary"]["generated"]
    if a["t_init_median"] and b["t_init_median"] not in (None, float("inf")) and a["t_init_median"] != float("inf"):
        lines += ["", f"Generated / shipped median first solution: {b['t_init_median'] / a['t_init_median']:.3f}x."]
    (out / "README.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

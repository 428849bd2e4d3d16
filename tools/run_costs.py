"""What each kind of run costs on this machine, read from the committed runs' logs (no new run).

    python tools/run_costs.py [--root results] [--experiments walker10k,compile_parity,...]

For every finished run under the root (its `done.json`), the environment frames per second of its episodes once
updates run (train.csv's `fps` column, rows with updates > 0 after the first), grouped by kind of run: method, mode,
explorer, heads, profile, precision and planner compile. Each run ran on this 2-core machine, mostly two at a time with
one thread each, the way experiments run, so the rates include that sharing, and any other load on the machine at the
time. A rate is a median over a run's episodes, then the median and range over runs. Hours per 100k frames follow from
the median.
"""
import argparse, json
from pathlib import Path
import pandas as pd
from euclid_nb.results import find_runs

def kind(cfg: dict) -> dict:
    "The settings that decide a run's speed."
    return {"method": cfg["method"], "mode": cfg.get("mode", "?"), "explore": (cfg.get("explore") or {}).get("method", "") if cfg.get("mode") != "scratch" else "",
            "heads": (cfg.get("model") or {}).get("num_heads", 1) if cfg["method"] == "euclid" else "-", "profile": cfg["profile"],
            "precision": (cfg.get("train") or {}).get("precision", "fp32"), "compile": bool((cfg.get("planner") or {}).get("compile"))}

def costs(root="results", experiments=None) -> pd.DataFrame:
    "One row per kind of run: runs, median and range of their frames/s, hours per 100k frames."
    runs = find_runs(root, experiments)
    rows = []
    for r in runs.itertuples():
        d = Path(r.run)
        if not (d / "done.json").exists() or not (d / "train.csv").exists(): continue
        t = pd.read_csv(d / "train.csv")
        t = t[t.updates > 0].iloc[1:]  # once learning runs (the random seed frames are much faster)
        if len(t) < 2: continue
        rows.append({**kind(json.loads((d / "config.json").read_text())), "fps": t.fps.median()})
    df = pd.DataFrame(rows)
    g = df.groupby(["method", "mode", "explore", "heads", "profile", "precision", "compile"]).fps
    out = g.agg(runs="count", fps_median="median", fps_min="min", fps_max="max").reset_index()
    out["hours_per_100k_frames"] = (100_000 / out.fps_median / 3600).round(1)
    return out.round(1)

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default="results")
    ap.add_argument("--experiments", default=None, help="comma-separated experiment ids (default: every run)")
    a = ap.parse_args()
    print(costs(a.root, a.experiments.split(",") if a.experiments else None).to_string(index=False))

"""
What each kind of run costs on this machine, read from the committed runs' logs (no new run), and what a manifest's
plan will cost at those rates.

    python tools/run_costs.py [--root results] [--experiments walker10k,compile_parity,...]
    python tools/run_costs.py --plan experiments/walker_cpubench.toml [--workers 2] [--markdown]

Without --plan: for every finished run under the root (its `done.json`), the environment frames per second of its
episodes once updates run (train.csv's `fps` column, rows with updates > 0 after the first), grouped by kind of run:
method, mode, explorer, heads, profile, precision and planner compile. Each run ran on this 2-core machine, mostly two
at a time with one thread each, the way experiments run, so the rates include that sharing, and any other load on the
machine at the time. A rate is a median over a run's episodes, then the median and range over runs. Hours per 100k
frames follow from the median.

With --plan: the manifest's runs, grouped by stage (each [[runs]] table's `stage` label) and kind, each priced at the
wall-clock rate of the finished runs of its kind (cpu profile, fp32, one thread each, two side by side): frames over
wall seconds once the run learns, evaluations, head selection and snapshots included (`wall_rate`). A kind with no
finished run is priced at the nearest kind (same method, mode and heads, then same method and mode), and says so.
Zero-shot runs (every head on every task, planning only) are priced at the fine-tuning rate, an over-estimate.
Machine-hours are core-hours over `--workers`; the last column adds them up in the order the runs go, and
`core_hours_left` leaves out the finished runs.
"""
import argparse, json
from pathlib import Path
import numpy as np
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


def wall_rate(d: Path) -> float | None:
    "A finished run's wall-clock frames/s once it learns: over its evaluations after the seed frames (eval.csv's wall_s), or frames / wall_s (done.json) without evaluations."
    ev = d / "eval.csv"
    if ev.exists() and ev.stat().st_size:
        e = pd.read_csv(ev)
        seed = (json.loads((d / "config.json").read_text()).get("train") or {}).get("seed_frames", 0)
        e = e[e.frame >= max(seed, 1)]
        if len(e) >= 2 and e.wall_s.iloc[-1] > e.wall_s.iloc[0]:
            return float((e.frame.iloc[-1] - e.frame.iloc[0]) / (e.wall_s.iloc[-1] - e.wall_s.iloc[0]))
    done = json.loads((d / "done.json").read_text())
    if done.get("wall_s") and done.get("frames"): return done["frames"] / done["wall_s"]
    t = pd.read_csv(d / "train.csv") if (d / "train.csv").exists() else pd.DataFrame()  # older runs wrote no wall_s:
    if len(t) < 2: return None                                                             # their episodes' own rates
    return float(t.frame.iloc[-1] / (t.frame.diff().fillna(t.frame.iloc[0]) / t.fps).sum())

def rates(root="results") -> pd.DataFrame:
    "One row per finished run of the cpu profile in fp32 with one thread (the way experiments run): its kind and wall-clock frames/s."
    rows = []
    for r in find_runs(root).itertuples():
        d, cfg = Path(r.run), r.config
        t = cfg.get("train") or {}
        if not (d / "done.json").exists() or cfg.get("profile") != "cpu" or t.get("threads") != 1: continue
        if (cfg.get("planner") or {}).get("compile") or t.get("precision") == "bf16": continue
        if (rate := wall_rate(d)): rows.append({**_kind(cfg), "wall_fps": rate})
    return pd.DataFrame(rows, columns=["method", "mode", "explore", "heads", "separate", "wall_fps"])

def _kind(cfg: dict) -> dict:
    k = kind(cfg)
    return {"method": k["method"], "mode": k["mode"], "explore": k["explore"], "heads": k["heads"],
            "separate": (cfg.get("model") or {}).get("shared_backbone") is False}

def _run_kind(spec: dict) -> dict:
    "A manifest run's kind (command, agent, explorer, heads) in `_kind`'s terms."
    sets = dict(s.split("=", 1) for s in spec.get("set") or [])
    method = spec.get("agent") or ("tdmpc" if spec["command"] == "train" else "euclid")
    mode = {"train": "scratch", "zero-shot": "zero-shot"}.get(spec["command"], spec["command"])
    return {"method": method, "mode": mode, "explore": "" if mode == "scratch" else spec.get("explore") or "disagreement",
            "heads": int(sets.get("model.num_heads", 4)) if method == "euclid" else "-",
            "separate": sets.get("model.shared_backbone") == "false"}

def _price(r: pd.DataFrame, k: dict) -> tuple:
    "(median rate, where it comes from) for a kind: the same kind, else the nearest."
    k = {**k, "mode": "finetune" if k["mode"] == "zero-shot" else k["mode"]}
    same = lambda *keys: r[np.logical_and.reduce([r[c] == k[c] for c in keys])] if len(r) else r
    for keys, how in ((("method", "mode", "explore", "heads", "separate"), "same kind"), (("method", "mode", "heads"), "same method, mode, heads"),
                      (("method", "mode"), "same method and mode")):
        if len(use := same(*keys)): return float(use.wall_fps.median()), f"{how} ({len(use)} runs)"
    return float("nan"), "no finished run"

def plan(manifest, root="results", workers: int = 2) -> pd.DataFrame:
    "A manifest's runs grouped by stage and kind in the order they go: runs, frames, finished, the rate used, core- and machine-hours."
    from euclid_nb.sweep import load_manifest
    r, rows = rates(root), {}
    runs = load_manifest(manifest, root).runs
    by_name = {x.name: x for x in runs}
    for run in runs:  # a fine-tuning's model (its heads) is its pre-training's
        k = _run_kind({**run.spec, "set": by_name[run.after].spec.get("set")} if run.after else run.spec)
        frames = run.spec.get("frames") or 0
        if k["mode"] == "zero-shot": frames = 4 * len(run.spec.get("tasks") or range(4)) * run.spec.get("episodes", 5) * 1000
        key = (run.spec.get("stage", "-"), *k.values())
        if key not in rows:
            rate, how = _price(r, k)
            rows[key] = {"stage": key[0], "kind": f"{k['method']} {k['mode']} {k['explore'] or '-'}" + (f" H={k['heads']}" if k["heads"] != "-" else "")
                         + (" separate" if k["separate"] else ""), "runs": 0, "done": 0, "frames": 0, "wall_fps": rate, "rate_from": how}
        g = rows[key]; done = (run.out / "done.json").exists()
        g["runs"] += 1; g["frames"] += frames; g["done"] += done; g["frames_left"] = g.get("frames_left", 0) + (0 if done else frames)
    out = pd.DataFrame(rows.values())
    out["core_hours"] = out.frames / out.wall_fps / 3600
    out["core_hours_left"] = out.pop("frames_left") / out.wall_fps / 3600
    out["machine_hours_so_far"] = out.core_hours.cumsum() / workers
    return out.round({"wall_fps": 1, "core_hours": 1, "core_hours_left": 1, "machine_hours_so_far": 1})

def _markdown(df: pd.DataFrame) -> str:
    cells = lambda row: "| " + " | ".join("" if pd.isna(v) else str(v) for v in row) + " |"
    return "\n".join([cells(df.columns), "|" + "---|" * len(df.columns), *(cells(r) for r in df.itertuples(index=False))])

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--root", default="results")
    ap.add_argument("--experiments", default=None, help="comma-separated experiment ids (default: every run)")
    ap.add_argument("--plan", default=None, help="a manifest: the cost of its runs at the measured rates")
    ap.add_argument("--workers", type=int, default=2, help="runs at a time (--plan)")
    ap.add_argument("--markdown", action="store_true", help="print the plan as a markdown table")
    a = ap.parse_args()
    if a.plan:
        p = plan(a.plan, a.root, a.workers)
        print(_markdown(p) if a.markdown else p.to_string(index=False))
        print(f"\n{p.runs.sum()} runs ({p.done.sum()} finished), {p.core_hours.sum():.1f} core-hours, "
              f"{p.core_hours.sum() / a.workers:.1f} hours of this machine at {a.workers} runs at a time; "
              f"left: {p.core_hours_left.sum() / a.workers:.1f} hours")
    else:
        print(costs(a.root, a.experiments.split(",") if a.experiments else None).to_string(index=False))

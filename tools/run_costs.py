"""
What each kind of run costs on this machine, read from the committed runs' logs (no new run), and what a manifest's
plan will cost at those rates.

    python tools/run_costs.py [--root results] [--experiments walker10k,compile_parity,...]
    python tools/run_costs.py --plan experiments/walker_cpubench.toml [--workers 2] [--markdown]
    python tools/run_costs.py --plan experiments/walker_cpubench.toml --update experiments/README.md

Without --plan: for every finished run under the root (its `done.json`), the environment frames per second of its
episodes once updates run (train.csv's `fps` column, rows with updates > 0 after the first), grouped by kind of run:
method, mode, explorer, heads, profile, precision and planner compile. Each run ran on this 2-core machine, mostly two
at a time with one thread each, the way experiments run, so the rates include that sharing, and any other load on the
machine at the time. A rate is a median over a run's episodes, then the median and range over runs. Hours per 100k
frames follow from the median.

With --plan: the manifest's runs, grouped by stage (each [[runs]] table's `stage` label) and kind, each priced at the
wall-clock rate of the finished runs of its kind (one thread each, two side by side, the same profile, precision and
planner compile): frames over wall seconds once the run learns, evaluations, head selection and snapshots included
(`euclid_nb.ops.rates.wall_rate`). A kind with no finished run is priced at the nearest kind (same method, mode and heads,
then same method and mode), and says so. Each is priced for this machine: first at its kind's rate times this machine's
speed now (`euclid_nb.ops.rates.speed_now`: the median, over the sittings it started in the last 6 hours, of each sitting's
episode rate over its kind's, where it has 3 of them in the kind's precision); else at the rate of the runs of the kind
made on it (their sittings.csv), else at the others' rate times this machine's speed (`euclid_nb.ops.costs.speed_factor`: that of
the method's runs in the same mode, where this machine has 3 of them to compare, else the method's, else that of all runs
if there are 3 of those, always of the kind's precision: none if this machine has fewer than 3 runs in it); the
`rate_from` column says which. The rates are `euclid_nb.ops.rates` (nbs/ops/17d_rates.ipynb), the pricing `euclid_nb.ops.costs` (nbs/ops/17e_costs.ipynb).
Zero-shot runs (every head on every task, planning only) are priced at the zero-shot runs' rate, and while there is
none at the fine-tuning rate, an over-estimate.
Machine-hours are core-hours over `--workers`; the last column adds them up in the order the runs go, and
`core_hours_left` leaves out the finished runs.
A second table sums the plan per stage (runs, finished, machine-hours in all and left), then a line gives this machine's
speed now, and a third table its speed factors per precision, by method and mode (`euclid_nb.ops.costs.speed_factors`), from which the `rate_from` column's come.
With --update FILE, the markdown plan, its stage sums, its totals and the time it was priced replace what stands in FILE between the
lines `<!-- plan: MANIFEST -->` and `<!-- /plan -->` (MANIFEST as given to --plan); FILE without them is an error.
"""
import argparse, json, os, sys
from datetime import datetime, timezone
from pathlib import Path
import pandas as pd
from euclid_nb.core.config import ConfigError
# the pricing lives in the library (nbs/ops/17d_rates, 17e_costs); `euclid sweep --deadline` uses it too
from euclid_nb.ops.costs import plan, speed_factors
from euclid_nb.ops.rates import rates, run_kind, this_machine
from euclid_nb.analysis.results import find_runs

def costs(root="results", experiments=None) -> pd.DataFrame:
    "One row per kind of run: runs, median and range of their episodes' frames/s, hours per 100k frames."
    rows = []
    if not Path(root).is_dir(): raise ConfigError(f"--root {root}: no such folder")
    for r in find_runs(root, experiments).itertuples():
        d = Path(r.run)
        if not (d / "done.json").exists() or not (d / "train.csv").exists(): continue
        t = pd.read_csv(d / "train.csv")
        t = t[t.updates > 0].iloc[1:]  # once learning runs (the random seed frames are much faster)
        if len(t) < 2: continue
        rows.append({**run_kind(json.loads((d / "config.json").read_text())), "fps": t.fps.median()})
    if not rows: raise ConfigError(f"no finished run with learning episodes under {root}" + (f" in {', '.join(experiments)}" if experiments else ""))
    g = pd.DataFrame(rows).groupby(["method", "mode", "explore", "heads", "profile", "precision", "compile"]).fps
    out = g.agg(runs="count", fps_median="median", fps_min="min", fps_max="max").reset_index()
    out["hours_per_100k_frames"] = (100_000 / out.fps_median / 3600).round(1)
    return out.round(1)

def _markdown(df: pd.DataFrame) -> str:
    cells = lambda row: "| " + " | ".join("" if pd.isna(v) else str(v) for v in row) + " |"
    return "\n".join([cells(df.columns), "|" + "---|" * len(df.columns), *(cells(r) for r in df.itertuples(index=False))])

def totals(p: pd.DataFrame, workers: int) -> str:
    "The plan's one-line summary: runs, finished, core-hours, machine-hours, left."
    return (f"{p.runs.sum()} runs ({p.done.sum()} finished), {p.core_hours.sum():.1f} core-hours, "
            f"{p.core_hours.sum() / workers:.1f} hours of this machine at {workers} runs at a time; "
            f"left: {p.core_hours_left.sum() / workers:.1f} hours")

def by_stage(p: pd.DataFrame, workers: int) -> pd.DataFrame:
    "The plan summed per stage, in the order the stages first appear: runs, finished, machine-hours in all and left."
    g = p.groupby("stage", sort=False)
    out = pd.DataFrame({"runs": g.runs.sum(), "done": g.done.sum(), "machine_hours": g.core_hours.sum() / workers,
                        "machine_hours_left": g.core_hours_left.sum() / workers}).reset_index()
    return out.round(1)

def update(path: Path, manifest: str, block: str) -> None:
    "Replace what stands between `<!-- plan: manifest -->` and `<!-- /plan -->` in `path` with `block`."
    start, end = f"<!-- plan: {manifest} -->", "<!-- /plan -->"
    text = path.read_text()
    if text.count(start) != 1 or end not in text.split(start, 1)[1]:
        sys.exit(f"run_costs: {path} needs one line {start!r} and a line {end!r} after it, to put the plan between")
    head, rest = text.split(start, 1)
    path.write_text(f"{head}{start}\n{block}\n{end}{rest.split(end, 1)[1]}")

def positive_int(s: str) -> int:
    "An argparse type: an int of at least 1."
    try: n = int(s)
    except ValueError: n = 0
    if n < 1: raise argparse.ArgumentTypeError(f"must be an int > 0, got {s!r}")
    return n

def machine_speed(root) -> tuple[str, pd.DataFrame, str]:
    "(this machine, `speed_factors` of the runs under `root`, its speed now in words): the factors the plan's `rate_from` column applies."
    here = this_machine()
    r = rates(root, started=True, here=here)
    now = "; ".join(f"{p}: x {f:.2f} ({n} sittings)" for p, (f, n) in sorted(r.attrs["speed_now"].items())) or "none (fewer than 3 sittings in every precision)"
    return here, speed_factors(r), f"This machine's speed now, from its sittings of the last {r.attrs['hours']:g} h (each sitting's episode rate over its kind's; it comes first where a precision has 3): {now}."

def main(a, ap) -> None:
    if a.plan:
        p = plan(a.plan, a.root, a.workers)
        here, speeds, now_line = machine_speed(a.root)
        speed_line = (f"This machine ({here}) against the runs made elsewhere, per precision by method and mode (each run's rate over "
                      f"its kind's median elsewhere; a group needs 3 runs for the pricing to use it):")
        if a.update:
            when = datetime.now(timezone.utc).strftime("%Y-%m-%d at %H:%M UTC")
            update(Path(a.update), a.plan, f"Priced on {when} by `python tools/run_costs.py --plan {a.plan} --update {a.update}`. "
                                            f"By stage, at {a.workers} runs at a time:\n\n{_markdown(by_stage(p, a.workers))}\n\n"
                                            f"By stage and kind:\n\n{_markdown(p)}\n\n{totals(p, a.workers)}\n\n"
                                            f"{now_line}\n\n{speed_line}\n\n{_markdown(speeds)}")
            print(f"run_costs: the plan of {a.plan} written into {a.update} ({totals(p, a.workers)})")
        else:
            print(_markdown(p) if a.markdown else p.to_string(index=False))
            st = by_stage(p, a.workers)
            print("\n" + (_markdown(st) if a.markdown else st.to_string(index=False)))
            print(f"\n{totals(p, a.workers)}")
            print(f"\n{now_line}\n\n{speed_line}\n" + (_markdown(speeds) if a.markdown else speeds.to_string(index=False)))
    else:
        print(costs(a.root, a.experiments.split(",") if a.experiments else None).to_string(index=False))

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--root", default="results")
    ap.add_argument("--experiments", default=None, help="comma-separated experiment ids (default: every run)")
    ap.add_argument("--plan", default=None, help="a manifest: the cost of its runs at the measured rates")
    ap.add_argument("--workers", type=positive_int, default=2, help="runs at a time (--plan)")
    ap.add_argument("--markdown", action="store_true", help="print the plan as a markdown table")
    ap.add_argument("--update", default=None, metavar="FILE", help="write the markdown plan into FILE between its plan markers (--plan)")
    a = ap.parse_args()
    if a.update and not a.plan: ap.error("--update goes with --plan")
    if a.update and not Path(a.update).is_file(): ap.error(f"--update: no file {a.update}")
    try: main(a, ap)
    except (ConfigError, ValueError) as e:  # a bad manifest, root or experiment id (`find_runs`): one line, exit 2 as argparse's
        print(f"run_costs: {e}", file=sys.stderr); sys.exit(2)
    except BrokenPipeError:  # `run_costs.py --plan M | head`: the reader went away; stop quietly, as `euclid` does
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno()); sys.exit(141)

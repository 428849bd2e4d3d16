"""A synthetic run store for the walker study: every run of `experiments/walker_cpubench.toml` as the CLI writes its
folder (config.json from the same config code, done.json, eval.csv or zero_shot.json) with made-up returns, so the
study notebook's analysis can be tested end to end before (and independently of) its real runs."""
import json
from pathlib import Path
import os
import numpy as np
import pandas as pd
from euclid_nb.core.config import make_config
from euclid_nb.ops.manifest import load_manifest

ROOT = Path(__file__).resolve().parents[1]
BASE = {"euclid": 600, "tdmpc": 500, "ddpg": 300}  # made-up final returns per method (EUCLID > TD-MPC > DDPG)

def make_study(root, # where the fake run folders go (root/walker_cpubench/<name>)
               seeds: int = 5, # runs with seed >= seeds are left out (as if not run yet)
               manifest=ROOT / "experiments" / "walker_cpubench.toml",
               head_selection: bool = False, # EUCLID fine-tunings as the CLI writes them now: head_selection.json, first evaluation at 4k
              ):
    "Write a fake finished run for every run of the manifest with seed < `seeds`; returns the number written."
    m = load_manifest(manifest, root)
    by, rng, n = {r.name: r for r in m.runs}, np.random.default_rng(0), 0
    for r in m.runs:
        v = r.spec
        if v["seed"] >= seeds: continue
        parent = by[r.after].spec if r.after else {}
        cmd = v["command"]
        method = (parent.get("agent") if r.after else v.get("agent")) or ("tdmpc" if cmd == "train" else "euclid")
        sets = [s for s in [*(parent.get("set") or []), *(v.get("set") or [])] if method == "euclid" or not s.startswith("model.num_heads")]
        cfg = make_config("cpu", *sets, method=method, variant=v.get("variant"), task=v.get("task") or "walker_stand", seed=v["seed"]).to_dict()
        cfg["explore"]["method"] = (parent if r.after else v).get("explore") or "disagreement"
        cfg.update(experiment=m.id, mode={"train": "scratch", "zero-shot": "zero_shot"}.get(cmd, cmd))
        if r.after: cfg["snapshot"] = str(by[r.after].out / f"snapshot_{v.get('snapshot') or 100_000}.pt")
        if cmd == "pretrain": cfg["pretrain"]["pretrain_frames"] = v["frames"]
        elif cmd != "zero-shot": cfg["train"]["train_frames"] = v["frames"]
        r.out.mkdir(parents=True, exist_ok=True)
        (r.out / "config.json").write_text(json.dumps(cfg))
        (r.out / "done.json").write_text(json.dumps({"frames": v.get("frames", 0), "wall_s": 1.0}))
        if cmd == "zero-shot":
            tasks = {t: {"returns": rng.uniform(20, 200, 4).tolist(), "stds": rng.uniform(1, 20, 4).tolist(), "best_head": 0}
                     for t in ("walker_stand", "walker_walk", "walker_run", "walker_flip")}
            (r.out / "zero_shot.json").write_text(json.dumps({"snapshot": cfg["snapshot"], "pretrain_frames": 100_000, "episodes": 5, "tasks": tasks}))
        elif cmd != "pretrain":
            fr = np.arange(0, v["frames"] + 1, 5000)
            if head_selection and cmd == "finetune" and method == "euclid":
                zs = rng.uniform(20, 200, cfg["model"]["num_heads"])
                (r.out / "head_selection.json").write_text(json.dumps({"zero_shot_returns": zs.tolist(), "chosen_head": int(zs.argmax()),
                                                                       "frames": 4000, "snapshot": cfg["snapshot"]}))
                fr[0] = 4000  # evaluated after the head selection's 4k frames
            ret = (BASE[method] * np.sqrt(fr / fr[-1]) + rng.normal(0, 40, len(fr))).clip(0, 1000)
            pd.DataFrame({"frame": fr, "episode_return": ret, "episode_return_std": 10.0, "wall_s": fr / 10}).to_csv(r.out / "eval.csv", index=False)
        n += 1
    return n

def run_study(results: Path, notebook: str = "30_walker_cpubench.ipynb") -> str:
    "Execute a study notebook on `results` (as nbdev-test does: IN_TEST, so no figure is written); its text outputs."
    import nbformat
    from nbclient import NotebookClient
    nb = nbformat.read(ROOT / "nbs" / notebook, as_version=4)
    env = {"IN_TEST": "1", "EUCLID_RESULTS": str(results)}
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try: NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(ROOT / "nbs")}}).execute()
    finally:
        for k, v in old.items():
            if v is None: os.environ.pop(k, None)
            else: os.environ[k] = v
    out = []
    for c in nb.cells:
        for o in c.get("outputs", []):
            assert o.output_type != "error", f"{o.ename}: {o.evalue}"
            data = o.get("data", {})
            out.append(o.get("text", "") + "".join(data.get("text/markdown", data.get("text/plain", ""))))  # a Markdown output by its text
    return "\n".join(out)

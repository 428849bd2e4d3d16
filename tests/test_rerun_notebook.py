"nbs/32_walker_rerun.ipynb end to end on a synthetic run store: every section renders from a full rerun, with its sample sizes."
from study_fixture import make_study, run_study, ROOT

RERUN = ROOT / "experiments" / "walker_rerun.toml"

def test_every_section_renders_from_a_full_rerun(tmp_path):
    make_study(tmp_path, seeds=3, manifest=RERUN, head_selection=True)
    make_study(tmp_path, seeds=3)  # the walker study beside it: its superseded EUCLID rows, TD-MPC before the fix
    before = sorted((ROOT / "figures").iterdir())
    text = run_study(tmp_path, "32_walker_rerun.ipynb")
    assert "not run yet" not in text
    assert "| walker_run | " in text and "(n=3) |" in text
    assert "walker study (superseded)" in text  # the old rows, marked
    assert "3 seeds x 4 tasks" in text  # the rliable aggregates
    for b in ("EUCLID w/o MCL (disagreement)", "TD-MPC, no schedules", "DDPG + disagreement"):
        assert f"P(EUCLID > {b}), 4 tasks" in text, b  # the probability of improvement, kept for the summary
        assert f"P(EUCLID > {b}), area 5k-20k, 4 tasks" in text and f"P(EUCLID > {b}), area 5k-50k, 4 tasks" in text
    assert "Mean return over fine-tuning frames 5k-20k" in text
    assert "head chosen (runs)" in text  # the selected heads' zero-shot returns and counts
    assert "TD-MPC after minus before its fix, walker_run" in text and "DDPG + disagreement after minus before its fix, walker_flip" in text
    assert "all at once (Holm)" in text
    assert sorted((ROOT / "figures").iterdir()) == before  # IN_TEST: no tracked figure rewritten

def test_a_rerun_in_progress_says_what_is_missing(tmp_path):
    make_study(tmp_path, seeds=1, manifest=RERUN, head_selection=True)  # seed 0 only: every claim too few seeds
    text = run_study(tmp_path, "32_walker_rerun.ipynb")
    assert "inconclusive (n = 1 vs 1: too few seeds)" in text
    assert "not run yet" not in text

"nbs/33_table1_cpubench.ipynb end to end on a synthetic run store: every domain's row, the twelve-task aggregates and the quadruped-gap claim render."
from study_fixture import make_study, run_study, ROOT

def test_every_section_renders_from_a_full_table(tmp_path):
    make_study(tmp_path, seeds=3, manifest=ROOT / "experiments" / "table1_cpubench.toml", head_selection=True)
    make_study(tmp_path, seeds=3, manifest=ROOT / "experiments" / "walker_rerun.toml", head_selection=True)
    make_study(tmp_path, seeds=5)  # the walker study: TD-MPC as published and DDPG + CIC on walker (seeds 3-4 left out)
    before = sorted((ROOT / "figures").iterdir())
    text = run_study(tmp_path, "33_table1_cpubench.ipynb")
    assert "not run yet" not in text
    assert "(n=5)" not in text  # the walker study's seeds 3 and 4 are not Table 1's
    for d in ("walker", "quadruped", "jaco"):
        assert f"### {d}: ours" in text and f"### {d}: the paper's" in text
    assert "| quadruped_jump | " in text and "| jaco_reach_bottom_right | " in text
    assert "3 seeds x 12 tasks" in text  # the overall aggregates
    assert "P(EUCLID > TD-MPC), 12 tasks" in text and "P(EUCLID > TD-MPC), area 5k-20k FT frames" in text
    assert "(EUCLID - TD-MPC) in quadruped minus in walker" in text and "quadruped's gap minus jaco's:" in text
    assert sorted((ROOT / "figures").iterdir()) == before  # IN_TEST: no tracked figure rewritten

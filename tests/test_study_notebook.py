"nbs/30_walker_cpubench.ipynb end to end on a synthetic run store: every section renders, with the right sample sizes."
import re
from study_fixture import make_study, run_study, ROOT

def test_every_section_renders_from_a_full_study(tmp_path):
    assert make_study(tmp_path, seeds=5) == 242
    before = sorted((ROOT / "figures").iterdir())
    text = run_study(tmp_path)
    assert "not run yet" not in text
    assert "| walker_flip | " in text and "(n=5) | " in text and "(n=3) |" in text  # 5 seeds model-based and DDPG + Disagreement and CIC, 3 APT and DIAYN
    assert "| EUCLID (disagreement) | " in text and "5 x 4 |" in text and "3 x 4 |" in text  # the rliable table
    assert "holds" in text  # EUCLID's made-up returns beat DDPG's by far
    assert "all at once" in text  # the per-task claims' all-at-once (Holm) column
    assert "full reuse minus fresh encoder" in text and "100k minus 20k PT frames" in text
    assert text.count("spread over heads / evaluation noise") == 5  # RQ4(a): one line per pre-training run
    assert "[bf16]" not in text  # stage P's bf16 fine-tunings belong to nb 15's parity test, not to the fp32 tables
    for q in ("Table 1: EUCLID beats each baseline", "RQ3: more pre-training helps", "RQ4 (b): one backbone beats separate models",
              "RQ5: every pre-trained component helps", "RQ1: a world model helps each explorer"):
        assert q in text, q  # the summary of every question's verdict (and, from the assert above, none "not run yet")
    assert re.search(r"head minus seed variance of the zero-shot return \| [^|]+ \| 5 \|", text)  # RQ4(a)'s one-sided claims name their seeds
    assert sorted((ROOT / "figures").iterdir()) == before  # IN_TEST: no tracked figure rewritten

def test_a_study_in_progress_says_what_is_missing(tmp_path):
    make_study(tmp_path, seeds=1)  # one seed of everything: sections render, claims are inconclusive
    (tmp_path / "walker_cpubench" / "finetune_walker_stand_s0" / "done.json").unlink()  # still going: its eval.csv is no result yet
    text = run_study(tmp_path)
    assert "inconclusive (n = 1 vs 1: too few seeds)" in text
    assert "1 seeds x 4 tasks" in text
    assert "| walker_stand | - | " in text  # EUCLID's cell in Table 1 is empty
    assert "not run yet (stage 5" not in text and "RQ5: every pre-trained component helps" in text  # one seed of each: in the summary, not missing

def test_a_damaged_run_is_named_and_refused_not_counted(tmp_path):
    "Issue 43: a finished run whose eval.csv was cut short is named in a warning; the final cell counts the runs measured there (n=2), and its claims get no verdict."
    make_study(tmp_path, seeds=3)  # the 3 seeds the manifest declares
    run = tmp_path / "walker_cpubench" / "finetune_walker_walk_s1"
    ev = (run / "eval.csv").read_text().splitlines()
    (run / "eval.csv").write_text("\n".join(ev[:2]) + "\n")  # the header and frame 0: a log cut short by a crash
    text = run_study(tmp_path)
    assert f"{run}: finished at frame 50000 (done.json) but eval.csv ends at frame 0: a truncated log" in text  # named, and what is wrong
    assert "| walker_walk | 289 [283, 296] (n=2) |" in text  # its cell counts the two runs read whole
    assert "inconclusive (n = 2 vs 3" in text  # walker_walk's EUCLID claims: no verdict from 2 of the 3 seeds

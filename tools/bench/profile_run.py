"""Profile one `euclid` command with cProfile: `python tools/bench/profile_run.py OUT.prof finetune --snapshot ... --out DIR`.

The stats are written when the command ends (or fails, or is interrupted), for `python -m pstats OUT.prof`."""
import cProfile, sys
from euclid_nb.cli import main

if __name__ == "__main__":
    out, sys.argv = sys.argv[1], ["euclid", *sys.argv[2:]]
    pr = cProfile.Profile(); pr.enable()
    try: main()
    except SystemExit: pass
    finally: pr.disable(); pr.dump_stats(out)

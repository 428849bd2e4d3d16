"README.md is generated from nbs/index.ipynb and must be current."
import subprocess, sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

def test_readme_is_current():
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "make_readme.py"), "--check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr

def test_readme_has_setup_and_test_commands():
    txt = (ROOT / "README.md").read_text()
    assert "bash tools/setup.sh" in txt and "bash tools/test.sh" in txt

def test_unknown_argument_writes_nothing():
    before = (ROOT / "README.md").stat().st_mtime_ns
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "make_readme.py"), "--chek"], capture_output=True, text=True)
    assert r.returncode == 2 and "unknown argument '--chek'" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert (ROOT / "README.md").stat().st_mtime_ns == before  # a typo of --check must not rewrite the README

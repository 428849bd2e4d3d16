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

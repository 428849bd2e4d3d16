"settings.ini is kept meaningful and in step with pyproject.toml, nbdev 3's source of truth."
import configparser, tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
proj = tomllib.loads((ROOT / "pyproject.toml").read_text())
ini = configparser.ConfigParser(); ini.read(ROOT / "settings.ini"); ini = ini["DEFAULT"]

def _str(v): return str(v) if not isinstance(v, bool) else str(v)

def test_nbdev_keys_agree():
    nb = proj["tool"]["nbdev"]
    for k, v in nb.items():
        assert k in ini, f"settings.ini lacks {k}"
        assert ini[k] == _str(v), f"{k}: settings.ini {ini[k]!r} != pyproject {v!r}"

def test_project_keys_agree():
    p = proj["project"]
    assert ini["lib_name"] == p["name"] == ini["repo"]
    assert ini["description"] == p["description"]
    assert ini["license"] == p["license"]
    assert ">=" + ini["min_python"] == p["requires-python"]
    assert ini["keywords"].split() == p["keywords"]
    assert ini["console_scripts"] == "euclid=" + p["scripts"]["euclid"]

def test_nbdev_reads_pyproject():
    from nbdev.config import get_config
    cfg = get_config(ROOT)
    assert cfg.config_file.name == "pyproject.toml" and cfg.lib_name == "euclid_nb"
    assert cfg.lib_path == ROOT / ini["lib_path"] and cfg.nbs_path == ROOT / ini["nbs_path"]

"""The package's layers hold: core < agents < run < analysis < ops < cli, each module importing only from its own layer
and the ones before it, no import cycle, no private name imported from another module, no module over 450 lines."""
import ast, collections
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "euclid_nb"
LAYERS = ["core", "agents", "run", "analysis", "ops"]  # then the top-level modules: testing (test helpers), cli
TOP = {"testing": 1.5, "cli": len(LAYERS)}  # testing builds fake envs and runs: above core, below run

def modules() -> dict:
    return {".".join(p.relative_to(PKG).with_suffix("").parts): p for p in PKG.rglob("*.py")
            if p.name not in ("__init__.py", "_modidx.py")}

def layer(mod: str) -> float:
    head = mod.split(".")[0]
    return LAYERS.index(head) if head in LAYERS else TOP[head]

def imports(mods: dict) -> list:
    "(importer, imported module, names imported, at module level?) for each import of a euclid_nb module."
    out = []
    for m, p in mods.items():
        tree = ast.parse(p.read_text()); top = {id(n) for n in tree.body}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                if node.level: base = ".".join(m.split(".")[:len(m.split(".")) - node.level] + ([node.module] if node.module else []))
                elif (node.module or "").startswith("euclid_nb."): base = node.module[len("euclid_nb."):]
                else: continue
                names = [a.name for a in node.names]
                targets = [base] if base in mods else [f"{base}.{n}".lstrip(".") for n in names if f"{base}.{n}".lstrip(".") in mods]
                out += [(m, t, names if t == base else [], id(node) in top) for t in targets]
            elif isinstance(node, ast.Import):
                out += [(m, a.name[len("euclid_nb."):], [], id(node) in top) for a in node.names
                        if a.name.startswith("euclid_nb.") and a.name[len("euclid_nb."):] in mods]
    return [x for x in out if x[0] != x[1]]

def test_no_import_runs_back_up_a_layer():
    up = [f"{a} imports {b}" for a, b, _, _ in imports(modules()) if layer(b) > layer(a)]
    assert not up, "imports that run back up the layers:\n" + "\n".join(up)

def test_no_import_cycle():
    edges = collections.defaultdict(set)
    for a, b, _, _ in imports(modules()): edges[a].add(b)
    found, state = [], {}
    def visit(u, path):
        state[u] = 1
        for v in sorted(edges[u]):
            if state.get(v) == 1: found.append(" -> ".join(path[path.index(v):] + [v]))
            elif v not in state: visit(v, path + [v])
        state[u] = 2
    for m in sorted(modules()):
        if m not in state: visit(m, [m])
    assert not found, "import cycles:\n" + "\n".join(found)

def test_no_private_name_crosses_modules():
    priv = [f"{a} imports {[n for n in names if n.startswith('_')]} from {b}" for a, b, names, _ in imports(modules())
            if any(n.startswith("_") for n in names)]
    assert not priv, "\n".join(priv)

def test_modules_stay_small():
    big = {m: n for m, p in modules().items() if (n := len(p.read_text().splitlines())) > 450}
    assert not big, f"modules over 450 lines (split them by what they do): {big}"

def test_the_parser_resolves_relative_imports():
    "The checks read real imports: `from ..core.envs import` in run/train.py is an edge to core.envs (a parser that saw none would pass everything)."
    assert layer("cli") > layer("ops") > layer("analysis") > layer("run") > layer("testing") > layer("agents") > layer("core")
    assert any(b == "core.envs" for a, b, _, _ in imports(modules()) if a == "run.train")  # the parser resolves `from ..core.envs import`

def test_every_own_import_names_a_module():
    "A relative or `euclid_nb.` import, at module level or inside a function, names a module that exists (a lazy import of a moved module fails only when it runs)."
    mods, bad = modules(), []
    for m, p in mods.items():
        for node in ast.walk(ast.parse(p.read_text())):
            if not isinstance(node, ast.ImportFrom): continue
            if node.level: base = ".".join(m.split(".")[:len(m.split(".")) - node.level] + ([node.module] if node.module else []))
            elif (node.module or "").startswith("euclid_nb."): base = node.module[len("euclid_nb."):]
            else: continue
            packages = {x.rsplit(".", 1)[0] for x in mods if "." in x} | {""}
            if base not in mods and not (base in packages and all(f"{base}.{a.name}".lstrip(".") in mods for a in node.names)):
                bad.append(f"{m}: from {'.' * node.level}{node.module or ''} import {', '.join(a.name for a in node.names)}")
    assert not bad, "imports of modules that do not exist:\n" + "\n".join(bad)

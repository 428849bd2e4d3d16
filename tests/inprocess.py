"`euclid` in the test's own process, for commands that start no run (a process's start costs more than they do)."
import contextlib, io

def euclid_main(argv):
    "Run `euclid_nb.cli.main(argv)` here: (exit status, stdout, stderr); a traceback is an exception and fails the test."
    from euclid_nb.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try: main(list(argv)); code = 0
        except SystemExit as e: code = e.code
    return code, out.getvalue(), err.getvalue()

"Shared by every test file."
import signal

# A shell ignores SIGINT in what it starts with `&` (and nohup keeps that), and a child inherits an ignored signal.
# The tests that Ctrl-C a run or a sweep (SIGINT) would then see it ignored, so pytest's own processes start from the
# default: a handled signal is reset to the default in every child at exec, where Python turns it into KeyboardInterrupt.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN: signal.signal(signal.SIGINT, signal.default_int_handler)

"""Shared test set-up: SIGINT delivered, as at a terminal.

A test run started in the background without job control (``nohup make test &``, some CI runners)
inherits SIGINT ignored, and Python then installs no KeyboardInterrupt handler: every Ctrl-C test
(tests/test_interrupt.py and the resume tests) would fail, as would the commands they start, which
inherit the ignored signal. Restoring Python's handler here gives the tests, and the processes they
start (exec resets a handled signal to its default), the terminal's behaviour.
"""

import signal

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

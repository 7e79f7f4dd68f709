#!/usr/bin/python3
"""Runs a command whose stderr goes through a pipe of one page that this program relays to its
own stderr, except for a while: once FILE exists, it fills the pipe and stops reading for
SECONDS (a log reader that hangs: a stuck journal, a blocked terminal, a frozen log disk), then
relays everything again. For teleop-launch's --wrap STATION=...: SIGTERM and SIGINT go on to the
command (and end the stall); exits with the command's exit code.

    stalled_log_reader.py --stall-on FILE --stall-for SECONDS -- COMMAND [ARG...]
"""
import argparse
import ctypes
import fcntl
import os
import select
import signal
import sys
import time

F_SETPIPE_SZ = 1031  # fcntl.F_SETPIPE_SZ from Python 3.10 on
PAGE = 4096
PR_SET_PDEATHSIG = 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stall-on", required=True, metavar="FILE", help="the stall starts when FILE exists")
    parser.add_argument("--stall-for", required=True, type=float, metavar="SECONDS", help="how long it lasts")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- COMMAND [ARG...]")
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command after --")

    read_end, write_end = os.pipe()
    fcntl.fcntl(write_end, F_SETPIPE_SZ, PAGE)
    # A write end of its own, non-blocking, to fill the pipe with: the command's stays blocking.
    filler_end = os.open(f"/proc/self/fd/{write_end}", os.O_WRONLY | os.O_NONBLOCK)
    child = os.fork()
    if child == 0:
        # The command ends with this program, however that ends (the launcher's SIGKILL included).
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
        os.dup2(write_end, 2)
        for fd in (read_end, write_end, filler_end):
            os.close(fd)
        os.execvp(command[0], command)
    os.close(write_end)

    stop = {"signal": None}

    def forward(signum, _frame):
        stop["signal"] = signum
        os.kill(child, signum)

    signal.signal(signal.SIGTERM, forward)
    signal.signal(signal.SIGINT, forward)
    # teleop-launch starts its stations with the stop signals blocked until their handler is in
    # place: the command inherited that (and unblocks them itself); this program has its handler now.
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    stall_until = None
    stalled = False
    while True:
        if not stalled and stall_until is None and os.path.exists(args.stall_on):
            # The pipe is filled up, so the command's next line waits for a reader.
            stall_until = time.monotonic() + args.stall_for
            filler = b"[stalled_log_reader] the reader stops for %.1f s at %.3f\n" % (args.stall_for, time.time())
            try:
                while True:
                    os.write(filler_end, filler)
            except BlockingIOError:
                pass
            stalled = True
        if stalled and (time.monotonic() >= stall_until or stop["signal"] is not None):
            stalled = False
        if stalled:
            time.sleep(0.01)
            continue
        try:
            ready, _, _ = select.select([read_end], [], [], 0.05)
        except InterruptedError:
            continue
        if ready:
            data = os.read(read_end, 65536)
            if data:
                os.write(2, data)
        pid, status = os.waitpid(child, os.WNOHANG)
        if pid == child:
            os.close(filler_end)  # the command's end is closed: read what is left, then stop
            while True:
                data = os.read(read_end, 65536)
                if not data:
                    break
                os.write(2, data)
            code = os.waitstatus_to_exitcode(status)
            sys.exit(code if code >= 0 else 128 - code)


if __name__ == "__main__":
    main()

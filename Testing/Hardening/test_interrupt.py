#!/usr/bin/env python3
"""Interruption of confocal-render (docs/hardening.md, "Abort and interruption").

Each case starts a long confocal-render run in its own empty directory, waits until it is in
the phase under test (a time after the start, a progress bar on its standard error, which is a
pseudo-terminal so that the bar is drawn, or the first file appearing in its directory, which
is the writer at work), sends SIGINT or SIGTERM and measures the time from the signal to the
process's exit. Checked: exit status 128 + signal (130, 143); "interrupted by SIGINT|SIGTERM
...; no output file was left unfinished" on standard error; the directory empty afterwards (no
output, no temporary file such as *.partial.*); the latency under --bound seconds (generous:
the machine is shared; the goal of issue 6 is 100 ms, which the table reports). And a second
SIGINT, sent while the first one's abort is running, kills the process at once (killed by
SIGINT, no status 130).

Usage: test_interrupt.py --render confocal-render --work DIR [--bound 2] [--cases a,b]
Exit status 0 when every case passes, 1 otherwise.
"""

import argparse
import os
import shutil
import signal
import sys
import threading
import time

GOAL = 0.100  # seconds: the latency issue 6 asks for

# name, signal, confocal-render options ({dir} is the case's directory), trigger, the phase.
# Triggers: ("after", s): s seconds after the start; ("stderr", text): text on standard error
# (the progress bar); ("file", ""): a file appears in the case's directory.
CASES = [
    ("phantom-sigint", signal.SIGINT,
     ["--phantom", "paramecium-56", "--mode", "mip", "-o", "{dir}/out.png"],
     ("stderr", "phantom "), "phantom generation (paramecium-56, 1600x1600x56x3)"),
    ("phantom-sigterm", signal.SIGTERM,
     ["--phantom", "paramecium-56", "--mode", "mip", "-o", "{dir}/out.png"],
     ("stderr", "phantom "), "phantom generation (paramecium-56, 1600x1600x56x3)"),
    ("render-sigint", signal.SIGINT,
     ["--phantom", "paramecium-18", "--size", "1024x1024", "--hanning", "3", "--filter", "exact",
      "-o", "{dir}/out.png"],
     ("stderr", "rendering "), "ray casting (exact Hanning filter, n = 3, 1024x1024)"),
    ("render-sigterm", signal.SIGTERM,
     ["--phantom", "paramecium-18", "--size", "1024x1024", "--hanning", "3", "--filter", "exact",
      "-o", "{dir}/out.png"],
     ("stderr", "rendering "), "ray casting (exact Hanning filter, n = 3, 1024x1024)"),
    ("render-fast-sigint", signal.SIGINT,
     ["--phantom", "tobacco-100", "--size", "1024x1024", "--mode", "ftb", "--shade",
      "--hanning", "3", "-o", "{dir}/out.png"],
     ("stderr", "rendering "), "ray casting (fast Hanning filter, tobacco-100, 1024x1024)"),
    ("turntable-sigint", signal.SIGINT,
     ["--phantom", "paramecium-18", "--turntable", "50", "--mode", "btf", "--shade",
      "-o", "{dir}/x.gif"],
     ("stderr", "turntable "), "turntable frames (50 views, 512x512)"),
    ("turntable-write-sigint", signal.SIGINT,
     ["--phantom", "paramecium-18", "--turntable", "50", "--mode", "mip", "-o", "{dir}/x.gif"],
     ("file", ""), "writing the animated GIF (50 frames)"),
    ("write-volume-sigint", signal.SIGINT,
     ["--phantom", "paramecium-56", "--write-volume", "{dir}/volume.tif", "--mode", "mip",
      "-o", "{dir}/out.png"],
     ("file", ""), "writing the volume (--write-volume, 430 MB TIFF)"),
]
DOUBLE_CASE = ("render-double-sigint", signal.SIGINT,
               ["--phantom", "paramecium-18", "--size", "1024x1024", "--hanning", "3",
                "--filter", "exact", "-o", "{dir}/out.png"],
               ("stderr", "rendering "), "a second SIGINT during the abort")
ALL = [c[0] for c in CASES] + [DOUBLE_CASE[0]]


class Child:
    """confocal-render with its standard error on a pseudo-terminal, read by a thread."""

    def __init__(self, args, directory):
        master, slave = os.openpty()
        self.out_path = os.path.join(os.path.dirname(directory), os.path.basename(directory) + ".stdout")
        self.out = open(self.out_path, "wb")
        self.start = time.monotonic()
        self.pid = os.posix_spawn(args[0], args, os.environ, file_actions=[
            (os.POSIX_SPAWN_OPEN, 0, os.devnull, os.O_RDONLY, 0),
            (os.POSIX_SPAWN_DUP2, self.out.fileno(), 1),
            (os.POSIX_SPAWN_DUP2, slave, 2),
            (os.POSIX_SPAWN_CLOSE, master)])
        os.close(slave)
        self.master = master
        self.chunks = []
        self.lock = threading.Lock()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        self.status = None
        # A watchdog: a run that ignores the signal must not hang the test.
        self.watchdog = threading.Timer(120.0, self._kill)
        self.watchdog.daemon = True
        self.watchdog.start()

    def _read(self):
        while True:
            try:
                data = os.read(self.master, 65536)
            except OSError:
                break
            if not data:
                break
            with self.lock:
                self.chunks.append(data)

    def _kill(self):
        try:
            os.kill(self.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    def stderr(self):
        with self.lock:
            return b"".join(self.chunks).decode("utf-8", "replace")

    def poll(self):
        """True if the child has exited (and reaps it)."""
        if self.status is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid == self.pid:
                self.status = status
                self.end = time.monotonic()
        return self.status is not None

    def wait(self):
        if self.status is None:
            _, self.status = os.waitpid(self.pid, 0)
            self.end = time.monotonic()
        self.watchdog.cancel()
        self.reader.join(5)
        os.close(self.master)
        self.out.close()
        return self.status


def wait_for_trigger(child, trigger, directory, timeout=120.0):
    """Returns None when the trigger fired, else why not (the child exited, timeout)."""
    kind, value = trigger
    while True:
        if child.poll():
            return "the run ended before the trigger (exit %s)" % describe(child.status)
        now = time.monotonic() - child.start
        if kind == "after" and now >= value:
            return None
        if kind == "stderr" and value in child.stderr():
            return None
        if kind == "file" and os.listdir(directory):
            return None
        if now > timeout:
            return "no trigger after %.0f s" % timeout
        time.sleep(0.001)


def describe(status):
    if os.WIFSIGNALED(status):
        return "killed by " + signal.Signals(os.WTERMSIG(status)).name
    return str(os.WEXITSTATUS(status))


def run_case(render, work, case, bound):
    name, sig, options, trigger, phase = case
    directory = os.path.join(work, name)
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    args = [render] + [o.replace("{dir}", directory) for o in options]
    child = Child(args, directory)
    problems = []
    why = wait_for_trigger(child, trigger, directory)
    started = time.monotonic() - child.start
    if why:
        child.wait()
        return {"name": name, "phase": phase, "signal_at": started, "latency": None,
                "problems": [why + "; stderr: " + child.stderr().strip()[-300:]]}
    sent = time.monotonic()
    os.kill(child.pid, sig)
    status = child.wait()
    latency = child.end - sent
    expected = 128 + int(sig)
    if os.WIFSIGNALED(status) or os.WEXITSTATUS(status) != expected:
        problems.append(f"exit {describe(status)}, expected {expected}")
    err = child.stderr()
    message = f"interrupted by {sig.name}"
    if message not in err or "no output file was left unfinished" not in err:
        problems.append(f"stderr lacks '{message} ...; no output file was left unfinished': "
                        f"{err.strip()[-300:]!r}")
    left = sorted(os.listdir(directory))
    if left:
        problems.append("left in the output directory: " + ", ".join(left))
    if latency > bound:
        problems.append(f"latency {latency * 1000:.0f} ms exceeds {bound * 1000:.0f} ms")
    return {"name": name, "phase": phase, "signal_at": started, "latency": latency,
            "problems": problems}


def run_double(render, work, bound, attempts=3):
    """A second SIGINT 5 ms after the first, while the abort runs: killed at once by SIGINT."""
    name, sig, options, trigger, phase = DOUBLE_CASE
    notes = []
    for attempt in range(attempts):
        directory = os.path.join(work, name)
        shutil.rmtree(directory, ignore_errors=True)
        os.makedirs(directory)
        args = [render] + [o.replace("{dir}", directory) for o in options]
        child = Child(args, directory)
        why = wait_for_trigger(child, trigger, directory)
        started = time.monotonic() - child.start
        if why:
            child.wait()
            return {"name": name, "phase": phase, "signal_at": started, "latency": None,
                    "problems": [why]}
        os.kill(child.pid, sig)
        time.sleep(0.005)  # the handler has run; the abort is under way
        if child.poll():
            notes.append(f"attempt {attempt + 1}: the first SIGINT's abort ended within 5 ms")
            child.wait()
            continue
        sent = time.monotonic()
        os.kill(child.pid, sig)
        status = child.wait()
        latency = child.end - sent
        if os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGINT:
            problems = []
            if latency > bound:
                problems.append(f"latency {latency * 1000:.0f} ms exceeds {bound * 1000:.0f} ms")
            shutil.rmtree(directory, ignore_errors=True)
            return {"name": name, "phase": phase, "signal_at": started, "latency": latency,
                    "problems": problems}
        notes.append(f"attempt {attempt + 1}: exit {describe(status)} after the second SIGINT "
                     f"({latency * 1000:.0f} ms), expected killed by SIGINT")
    return {"name": name, "phase": phase, "signal_at": None, "latency": None, "problems": notes}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--render", required=True, help="the confocal-render executable")
    parser.add_argument("--work", required=True, help="a directory for the runs (emptied)")
    parser.add_argument("--bound", type=float, default=2.0,
                        help="largest accepted latency in seconds (default %(default)s)")
    parser.add_argument("--cases", help="comma-separated subset of: " + ", ".join(ALL))
    a = parser.parse_args()
    names = ALL
    if a.cases:
        names = [n.strip() for n in a.cases.split(",") if n.strip()]
        unknown = [n for n in names if n not in ALL]
        if unknown:
            parser.error("unknown case(s) " + ", ".join(unknown))
    if not os.access(a.render, os.X_OK):
        parser.error(f"{a.render}: not an executable")
    os.makedirs(a.work, exist_ok=True)

    results = []
    for case in CASES:
        if case[0] in names:
            results.append(run_case(a.render, a.work, case, a.bound))
            print(f"# {case[0]}: done", file=sys.stderr, flush=True)
    if DOUBLE_CASE[0] in names:
        results.append(run_double(a.render, a.work, a.bound))

    print("| case | phase | signal at s | latency ms | result |")
    print("| --- | --- | ---: | ---: | --- |")
    for r in results:
        latency = "-" if r["latency"] is None else f"{r['latency'] * 1000:.1f}"
        at = "-" if r["signal_at"] is None else f"{r['signal_at']:.2f}"
        result = "ok" if not r["problems"] else "FAIL: " + "; ".join(r["problems"])
        print(f"| {r['name']} | {r['phase']} | {at} | {latency} | {result} |")
    slow = [r for r in results if r["latency"] is not None and r["latency"] > GOAL]
    print()
    if slow:
        print(f"Above the {GOAL * 1000:.0f} ms goal of issue 6: " +
              ", ".join(f"{r['name']} ({r['latency'] * 1000:.0f} ms)" for r in slow))
    else:
        print(f"Every measured latency is within the {GOAL * 1000:.0f} ms goal of issue 6")
    failed = [r for r in results if r["problems"]]
    print(f"{len(results) - len(failed)} of {len(results)} cases passed"
          f" (latency bound {a.bound * 1000:.0f} ms)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

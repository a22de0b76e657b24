"""One progress line for the whole sweep: rewritten in place on a terminal,
a plain line per change otherwise (logs, CI)."""
import sys
import time


def duration(s):
    if s is None:
        return "?"
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


class Progress:
    def __init__(self, name, total, stream=sys.stderr):
        self.name, self.total, self.stream = name, total, stream
        self.tty = stream.isatty()
        self.start = time.monotonic()
        self.done = self.skipped = self.failed = self.running = 0
        self.ran = 0  # finished in this session: the ETA's basis
        self._last = ""

    def elapsed(self):
        return time.monotonic() - self.start

    def eta(self):
        left = self.total - self.done - self.failed
        if left == 0:
            return 0.0
        if self.ran == 0:
            return None
        return self.elapsed() / self.ran * left

    def line(self):
        return (f"sweep {self.name}: {self.done + self.failed}/{self.total} points "
                f"({self.skipped} skipped, {self.running} running, {self.failed} failed)  "
                f"elapsed {duration(self.elapsed())}  ETA {duration(self.eta())}")

    def show(self, force=False):
        text = self.line()
        if self.tty:
            self.stream.write("\r\033[K" + text)
            self.stream.flush()
        elif force or text.split("  elapsed")[0] != self._last.split("  elapsed")[0]:
            self.stream.write(text + "\n")
            self.stream.flush()
        self._last = text

    def note(self, message):
        """A line of its own (a failure), above the progress line."""
        self.stream.write(("\r\033[K" if self.tty else "") + message + "\n")
        self.show(force=True)

    def finish(self):
        self.show(force=not self.tty)
        if self.tty:
            self.stream.write("\n")

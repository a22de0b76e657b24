"""LCM ports for concurrently running points. Subscribers on one port hear
every multicast group on it, so each running point gets its own port; a port
some other process has bound (LCM binds with SO_REUSEADDR, a plain bind then
fails) is passed over."""
import errno
import socket

GROUP = "239.255.76.67"


def url(port):
    return f"udpm://{GROUP}:{port}?ttl=0"  # ttl=0: the traffic never leaves this host


def _bound_elsewhere(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind(("", port))
        return False
    except OSError as e:
        return e.errno == errno.EADDRINUSE
    finally:
        s.close()


class PortPool:
    def __init__(self, base):
        self.base = base
        self.taken = set()

    def acquire(self):
        port = self.base
        while port in self.taken or _bound_elsewhere(port):
            port += 1
        self.taken.add(port)
        return port

    def release(self, port):
        self.taken.discard(port)

"""Floods an LCM udpm group with hostile traffic for a bounded time: LCM
small-message datagrams (LC02 framing) carrying random bytes, truncated and
bit-flipped-fingerprint payloads on the given channels, plus raw garbage
datagrams. TTL 0: never leaves the host (run it in a private namespace).
Usage: flood.py GROUP PORT SECONDS RATE CHANNEL...
"""
import os
import random
import socket
import struct
import sys
import time

group, port, seconds, rate = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
channels = sys.argv[5:]
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
rng = random.Random(7)
seq, sent, end = 0, 0, time.time() + seconds
while time.time() < end:
    kind = rng.random()
    if kind < 0.15:
        pkt = os.urandom(rng.randint(1, 1400))                 # not LCM at all
    else:
        payload = os.urandom(rng.randint(0, 1200))
        if kind < 0.5 and len(payload) > 12:                  # huge counts after a random fingerprint
            payload = payload[:8] + struct.pack(">i", rng.choice([-1, 2**31 - 1, 10**9])) + payload[12:]
        ch = rng.choice(channels).encode()
        pkt = struct.pack(">II", 0x4C433032, seq) + ch + b"\0" + payload
    seq += 1
    try:
        s.sendto(pkt, (group, port))
        sent += 1
    except OSError:
        pass
    time.sleep(1.0 / rate)
print(f"flood: sent {sent} datagrams in {seconds:.0f} s on {len(channels)} channels", flush=True)

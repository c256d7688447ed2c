#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Talk to `tiltrotor sitl` the way ArduPilot SITL does (docs/ardupilot.md), without ArduPilot.

Starts the physics server for tt1-vtol, sends it servo packets over UDP (40 bytes, little-endian:
uint16 magic 18458, uint16 frame_rate, uint32 frame_count, uint16 pwm[16]) and reads one JSON reply
per packet: 1 s with the motors off, standing on the gear, then 1.5 s with every motor at 1900 us.
Prints what the accelerometer reads at rest, the timestamps, and the altitude reached; the server
ends 1 s after the last packet and writes the flight to OUTPUT (default results/sitl-demo).

    python3 examples/sitl_fake_autopilot.py [OUTPUT]
"""
import json
import os
import socket
import struct
import subprocess
import sys
import time

RATE = 1200                  # frames per second: each packet advances the physics by 1/RATE
out = sys.argv[1] if len(sys.argv) > 1 else "results/sitl-demo"
tiltrotor = os.environ.get("TILTROTOR", "tiltrotor")

sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
sock.bind(("127.0.0.1", 0))
port = 9002 + 10 * 7         # instance 7, out of the way of a real SITL on 9002
server = subprocess.Popen([tiltrotor, "sitl", "--vehicle", "configs/vehicles/tt1-vtol.yaml",
                           "--instance", "7", "--idle-timeout", "1", "-o", out])
sock.settimeout(0.2)


def frame(count, pwm):
    """One lockstep frame: send the packet, return the reply as a dict."""
    packet = struct.pack("<HHI16H", 18458, RATE, count, *pwm)
    for _ in range(50):      # the server may still be starting: resend until it answers
        sock.sendto(packet, ("127.0.0.1", port))
        try:
            return json.loads(sock.recv(4096))
        except socket.timeout:
            continue
    sys.exit("no reply from tiltrotor sitl")


# Outputs as in configs/sitl/tt1-vtol-servos.yaml: 1-2 elevons, 3-4 tilts, 5-7 motors.
# 1100 us on the tilt servos is 0 deg (thrust up); 1000 us on a motor is off.
off = [1500, 1500, 1100, 1100, 1000, 1000, 1000] + [0] * 9
full = [1500, 1500, 1100, 1100, 1900, 1900, 1900] + [0] * 9
n = 0
for _ in range(RATE):
    reply = frame(n, off)
    n += 1
print(f"at rest on the gear: t = {reply['timestamp']} s, accel_body = {reply['imu']['accel_body']} m/s^2")
for _ in range(int(1.5 * RATE)):
    reply = frame(n, full)
    n += 1
print(f"after 1.5 s at 1900 us: t = {reply['timestamp']} s, altitude {-reply['position'][2]:.2f} m, "
      f"climbing at {-reply['velocity'][2]:.2f} m/s")
server.wait(timeout=30)
summary = json.load(open(os.path.join(out, "summary.json")))
print(f"server: {summary['status']}, {summary['sitl']['stats']['frames']} frames, wrote {out}")

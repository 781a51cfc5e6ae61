#!/usr/bin/python3
"""A reference tracker for aimloop's simulator link (`--tracker exe:tools/simlink_client.py`).

It speaks both halves of the link as docs/simlink.md describes them: the frame stream on the
Unix socket (header, serial-arrival records, BGR pixels; one ack per frame) and the MCU wire
protocol on the pty (tracker/PROTOCOL.md: framing, CRCs, ImuSample, Status, SyncReply in;
AimCommand and SyncRequest out). The policy is deliberately trivial: aim at the brightest blob
of the enemy's colour, through the pinhole intrinsics of the config the simulator writes, and
fire once it sits on the barrel's line. It sends no diagnostics, so aimloop's vision metrics
stay null; frames, shots and hits are measured all the same.

Needs numpy and Debian's python3-opencv only. Logs to stderr (aimloop: OUT/tracker.log).
"""
import argparse
import collections
import math
import os
import select
import socket
import struct
import sys
import termios
import tty

import cv2
import numpy as np

# --- frame stream (tracker/simlink/sim_frame_stream.hpp) ---------------------------------
HEADER = struct.Struct("<IHHIIIIqqII")  # magic version res seq w h serial_bytes stamp now arrivals res
ARRIVAL = struct.Struct("<IIq")         # bytes_end reserved host_ns
ACK = struct.Struct("<IIII")            # magic seq serial_bytes diagnostics_bytes
FRAME_MAGIC, ACK_MAGIC, VERSION = 0x464D4941, 0x4B4D4941, 2
U32 = 0xFFFFFFFF

# --- serial protocol (tracker/PROTOCOL.md) -----------------------------------------------
IMU, STATUS, SYNC_REPLY, AIM, SYNC_REQUEST = 0x0101, 0x0103, 0x0104, 0x0201, 0x0202
MAX_PAYLOAD = 512


def crc_table(poly_reflected, bits):
    table = []
    for i in range(256):
        r = i
        for _ in range(8):
            r = (r >> 1) ^ poly_reflected if r & 1 else r >> 1
        table.append(r & ((1 << bits) - 1))
    return table


CRC8_TABLE, CRC16_TABLE = crc_table(0x8C, 8), crc_table(0x8408, 16)


def crc8(data):
    crc = 0xFF
    for b in data:
        crc = CRC8_TABLE[crc ^ b]
    return crc


def crc16(data):
    crc = 0xFFFF
    for b in data:
        crc = (crc >> 8) ^ CRC16_TABLE[(crc ^ b) & 0xFF]
    return crc


def encode_frame(cmd_id, seq, payload):
    head = struct.pack("<BHB", 0xA5, len(payload), seq & 0xFF)
    body = head + bytes([crc8(head)]) + struct.pack("<H", cmd_id) + payload
    return body + struct.pack("<H", crc16(body))


class FrameDecoder:
    """PROTOCOL.md "Receiving": resynchronises one byte at a time after any failure."""

    def __init__(self):
        self.buf = bytearray()

    def push(self, data):
        self.buf += data

    def pop(self):
        buf = self.buf
        while True:
            start = buf.find(0xA5)
            if start < 0:
                buf.clear()
                return None
            del buf[:start]
            if len(buf) < 5:
                return None
            length = buf[1] | buf[2] << 8
            if crc8(buf[:4]) != buf[4] or length > MAX_PAYLOAD:
                del buf[:1]
                continue
            if len(buf) < length + 9:
                return None
            if crc16(buf[:length + 7]) != (buf[length + 7] | buf[length + 8] << 8):
                del buf[:1]
                continue
            cmd_id = buf[5] | buf[6] << 8
            payload = bytes(buf[7:7 + length])
            del buf[:length + 9]
            return cmd_id, payload


class McuClock:
    """mcu_minus_host from NTP-style sync exchanges (smallest round trip of the last 32);
    until the first reply, from the fastest IMU arrival assumed 1 ms late."""

    IMU_LATENCY_NS = 1_000_000

    def __init__(self):
        self.syncs = collections.deque(maxlen=32)  # (round_trip, offset)
        self.imu_offset = None

    def on_sync(self, t0, t1, t2, t3):
        self.syncs.append(((t3 - t0) - (t2 - t1), ((t1 - t0) + (t2 - t3)) // 2))

    def on_imu(self, t_mcu, host_arrival):
        offset = t_mcu - host_arrival + self.IMU_LATENCY_NS
        self.imu_offset = offset if self.imu_offset is None else max(self.imu_offset, offset)

    def offset(self):
        if self.syncs:
            return min(self.syncs)[1]
        return self.imu_offset if self.imu_offset is not None else 0

    def to_mcu(self, host_ns):
        return host_ns + self.offset()


def read_config(path):
    """The few keys this client needs from the tracker config (YAML as yaml-cpp writes it:
    block mappings, flow or block sequences of scalars) as {"camera.fx": 1406.8, ...}."""
    out, stack = {}, []  # stack: (indent, key)
    last_key = None
    with open(path) as f:
        for raw in f:
            line = raw.split("#", 1)[0].rstrip()
            if not line.strip() or line.strip() in ("---", "..."):
                continue
            indent = len(line) - len(line.lstrip())
            text = line.strip()
            if text.startswith("- ") and last_key is not None:  # block sequence item
                out.setdefault(last_key, []).append(_scalar(text[2:]))
                continue
            key, _, value = text.partition(":")
            while stack and stack[-1][0] >= indent:
                stack.pop()
            full = ".".join([k for _, k in stack] + [key.strip().strip("\"'")])
            value = value.strip()
            if value.startswith("["):
                out[full] = [_scalar(v) for v in value.strip("[]").split(",") if v.strip()]
            elif value:
                out[full] = _scalar(value)
            else:
                stack.append((indent, key.strip()))
            last_key = full
    return out


def _scalar(text):
    text = text.strip().strip("\"'")
    try:
        return float(text)
    except ValueError:
        return text


class BlobAimer:
    """Aims at the brightest blob of the enemy's colour (an armor plate: its two light bars
    merged), from the pinhole camera the config describes."""

    BAR_LENGTH_M = 0.055  # light bar of a small armor: a rough range from its pixel height
    THRESHOLD = 150       # DN in the enemy colour's channel
    FIRE_WITHIN_RAD = 0.04  # ~14 cm at 3.5 m: on the robot, if not always on a plate

    def __init__(self, cfg):
        self.K = np.array([[cfg["camera.fx"], 0, cfg["camera.cx"]],
                           [0, cfg["camera.fy"], cfg["camera.cy"]], [0, 0, 1]], dtype=np.float64)
        self.dist = np.array(cfg.get("camera.distortion", [0.0] * 5), dtype=np.float64)
        self.size = (int(cfg["camera.width"]), int(cfg["camera.height"]))
        self.cam_b = np.array(cfg.get("extrinsics.translation", [0.0, 0.0, 0.0]), dtype=np.float64)
        self.speed = float(cfg.get("ballistics.muzzle_speed", 23.0))
        self.enemy_red = cfg.get("enemy_color", "red") == "red"
        # Wide enough to bridge a small plate's bars (0.135 m apart) from about 2.5 m on.
        self.join_px = int(self.K[0, 0] * 0.135 / 2.5) | 1

    def aim(self, bgr):
        """(yaw, pitch, (u, v, range)): rad from the barrel to the blob, px, m; or None."""
        channel = np.ascontiguousarray(bgr[:, :, 2 if self.enemy_red else 0])
        _, mask = cv2.threshold(channel, self.THRESHOLD, 255, cv2.THRESH_BINARY)
        x0, y0, w, h = cv2.boundingRect(mask)  # of the bright pixels: the rest is dark
        if w == 0:
            return None
        kw = self.join_px
        x0, y0 = max(x0 - kw, 0), max(y0 - 8, 0)  # room for the dilation below
        roi = (slice(y0, y0 + h + 16), slice(x0, x0 + w + 2 * kw))
        mask, channel = mask[roi], channel[roi]
        merged = cv2.dilate(mask, np.ones((9, kw), np.uint8))  # joins a plate's two bars
        _, labels = cv2.connectedComponents(merged)
        ys, xs = np.nonzero(mask)
        lit = channel[ys, xs].astype(np.float64)
        blob = labels[ys, xs]
        chosen = blob == np.argmax(np.bincount(blob, weights=lit))  # the most light
        ys, xs, w = ys[chosen], xs[chosen], lit[chosen]
        u, v = x0 + float(np.dot(xs, w) / w.sum()), y0 + float(np.dot(ys, w) / w.sum())
        bar_px = max(float(ys.max() - ys.min() + 1), 1.0)
        xn, yn = cv2.undistortPoints(np.array([[[u, v]]], np.float64), self.K, self.dist)[0, 0]
        ray_b = np.array([1.0, -xn, -yn])  # optical (right, down, forward) -> b (forward, left, up)
        depth = min(max(self.K[1, 1] * self.BAR_LENGTH_M / bar_px, 0.5), 20.0)
        p = self.cam_b + depth * ray_b  # the blob from the pivot, b-frame
        horizontal = math.hypot(p[0], p[1])
        drop = 9.81 * horizontal / (2.0 * self.speed ** 2)  # small-angle, no drag
        return math.atan2(p[1], p[0]), math.atan2(p[2], horizontal) + drop, (u, v, depth)


class Client:
    SYNC_PERIOD_NS = 100_000_000

    def __init__(self, args):
        self.aimer = BlobAimer(read_config(args.config))
        self.clock = McuClock()
        self.decoder = FrameDecoder()
        self.serial = os.open(args.serial, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.serial)
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.sock.connect(args.camera[len("sim:"):])
        self.unread = bytearray()  # read from the pty, not yet handed to the decoder
        self.read_total = self.delivered = self.written = 0  # serial byte counts, mod 2^32
        self.tx_seq = 0
        self.last_sync = None
        self.on_target = 0
        self.stats = collections.Counter()
        self.debug = args.log_level in ("trace", "debug")

    def pull_serial(self):
        data = os.read(self.serial, 65536)
        self.unread += data
        self.read_total = (self.read_total + len(data)) & U32

    def recv_exact(self, n):
        """n bytes from the socket, reading the pty meanwhile so it never fills; None at EOF."""
        buf, got = bytearray(n), 0
        view = memoryview(buf)
        while got < n:
            ready, _, _ = select.select([self.sock, self.serial], [], [])
            if self.serial in ready:
                self.pull_serial()
            if self.sock in ready:
                k = self.sock.recv_into(view[got:])
                if k == 0:
                    return None
                got += k
        return buf

    def deliver(self, count, host_ns):
        """Decodes the next `count` unread serial bytes as arrived at host_ns."""
        chunk, self.unread = self.unread[:count], self.unread[count:]
        self.delivered = (self.delivered + len(chunk)) & U32
        self.decoder.push(chunk)
        while (msg := self.decoder.pop()) is not None:
            cmd_id, p = msg
            if cmd_id == IMU and len(p) == 32:
                self.clock.on_imu(struct.unpack_from("<q", p)[0], host_ns)
                self.stats["imu"] += 1
            elif cmd_id == SYNC_REPLY and len(p) == 24:
                self.clock.on_sync(*struct.unpack("<qqq", p), host_ns)
                self.stats["sync_replies"] += 1
            elif cmd_id == STATUS and len(p) == 11:
                self.aimer.enemy_red = p[8] == 1  # we are blue: the enemy is red

    def write_message(self, cmd_id, payload):
        frame = encode_frame(cmd_id, self.tx_seq, payload)
        self.tx_seq = (self.tx_seq + 1) & 0xFF
        done = 0
        while done < len(frame):
            done += os.write(self.serial, frame[done:])
        self.written = (self.written + len(frame)) & U32

    def handle(self, seq, stamp_ns, now_ns, serial_bytes, arrivals, bgr):
        # Lockstep: every serial byte the simulator wrote before this frame, each chunk at the
        # host time it arrived, before the frame itself.
        while self.read_total != serial_bytes:
            if not select.select([self.serial], [], [], 5.0)[0]:
                raise RuntimeError(f"frame {seq}: serial bytes {self.read_total} of {serial_bytes}")
            self.pull_serial()
        for bytes_end, host_ns in arrivals:
            self.deliver((bytes_end - self.delivered) & U32, host_ns)
        self.deliver(len(self.unread), now_ns)
        if self.last_sync is None or now_ns - self.last_sync >= self.SYNC_PERIOD_NS:
            self.write_message(SYNC_REQUEST, struct.pack("<q", now_ns))  # "now" on the host clock
            self.last_sync = now_ns
        found = self.aimer.aim(bgr)
        yaw = pitch = 0.0  # relative command: est = 0, target = the offset to the blob
        if found:
            yaw, pitch, (u, v, rng) = found
            centred = max(abs(yaw), abs(pitch)) < self.aimer.FIRE_WITHIN_RAD
            self.on_target = self.on_target + 1 if centred else 0
        else:
            self.on_target = 0
        fire = self.on_target >= 2
        t_ref = self.clock.to_mcu(stamp_ns)  # the angles hold at capture, on the MCU clock
        state = 2 if found else 0  # tracking / lost
        # t_ref, yaw/pitch target, yaw/pitch est, yaw/pitch rate feed-forward, fire, state
        aim = struct.pack("<q6fBB", t_ref, yaw, pitch, 0.0, 0.0, 0.0, 0.0, int(fire), state)
        self.write_message(AIM, aim)
        termios.tcdrain(self.serial)
        self.sock.sendall(ACK.pack(ACK_MAGIC, seq, self.written, 0))  # no diagnostics payload
        self.stats.update(frames=1, blobs=int(bool(found)), fire=int(fire))
        if self.debug:
            blob = f"blob ({u:.1f}, {v:.1f}) px at {rng:.2f} m" if found else "no blob"
            print(f"frame {seq}: {blob}, yaw {yaw:+.4f} pitch {pitch:+.4f} rad, fire {int(fire)}, "
                  f"t_ref {t_ref}", file=sys.stderr)

    def run(self):
        while True:
            raw = self.recv_exact(HEADER.size)
            if raw is None:
                return  # the simulator closed the stream: the run is over
            magic, version, res0, seq, w, h, serial_bytes, stamp, now, n_arr, res1 = HEADER.unpack(raw)
            if magic != FRAME_MAGIC or version != VERSION or res0 or res1:
                raise RuntimeError(f"bad frame header {bytes(raw).hex()}")
            records = self.recv_exact(ARRIVAL.size * n_arr) if n_arr else b""
            pixels = self.recv_exact(w * h * 3) if records is not None else None
            if pixels is None:
                raise RuntimeError("stream ended inside a frame")
            arrivals = [(end, t) for end, _, t in ARRIVAL.iter_unpack(records)]
            bgr = np.frombuffer(pixels, np.uint8).reshape(h, w, 3)
            if (w, h) != self.aimer.size:
                raise RuntimeError(f"frame {w}x{h}, config says {self.aimer.size}")
            self.handle(seq, stamp, now, serial_bytes, arrivals, bgr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--camera", required=True, help="sim:SOCKET, the frame stream")
    parser.add_argument("--serial", required=True, help="the pty of the simulated MCU")
    parser.add_argument("--config", required=True, help="tracker config YAML (intrinsics)")
    parser.add_argument("--log-level", default="info")
    args, _ = parser.parse_known_args()  # tolerate options the binary takes and we do not
    if not args.camera.startswith("sim:"):
        parser.error("--camera must be sim:SOCKET")
    client = Client(args)
    client.run()
    s = client.stats
    print(f"simlink_client: {s['frames']} frames, {s['blobs']} with a blob, {s['fire']} firing, "
          f"{s['imu']} IMU samples, {s['sync_replies']} sync replies, "
          f"mcu-host offset {client.clock.offset()} ns", file=sys.stderr)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# tests/web/hostile.py: serve among strangers (issue 33). Attacks a server on loopback one attack
# at a time, each while a normal client chats, and measures the normal client's line → first FAP
# frame (p95) beside the same alone, GET / and a new session's time to its first message.
#
#   hostile.py URL [--pid PID] [--only CASE,...]    a server already running (PID: for its RSS)
#   hostile.py --serve TOONFACE [--only ...]         starts `TOONFACE serve --port 0` itself, as
#                                                    tests/web/serve.py does (stand-in wasm files)
#   hostile.py --transport SERVER [--only ...]       starts toon_transport_server (serve's
#                                                    Transport with a stand-in turn)
#
# The cases (issue 33): oversized (4 frame headers claiming ~2 GiB, then junk at full speed),
# lying (frames claiming more than they send, then silence), frames (fragmented, interleaved,
# unmasked, reserved), never_read (clients whose turns' audio piles up), never_close (sessions that
# answer pings but never the close), slowloris (100 heads trickled a byte a second), connections
# (300 sockets at once), churn (2000 connect/disconnects, RSS flat).
# A case passes when the normal client's p95 is at most 1 s, GET / and a new session answer within
# 1 s (the stalls of issue 33 were 5-400 s: these catch them without timing the machine), and the
# case's own check holds. Each line also says whether the p95 is within 2× of alone (or 50 ms of
# it: a loaded 2-core machine's noise), the aim; --strict fails a case that is not.
# Every loop is bounded in count and time; loopback only. Exits 1 if any case failed; prints one
# table line per case.
# SPDX-License-Identifier: GPL-3.0-or-later
import argparse
import base64
import json
import os
import pathlib
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

sys.dont_write_bytecode = True  # (no __pycache__ left in the source tree)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import servekit  # noqa: E402
import wsclient  # noqa: E402

HOST = '127.0.0.1'
ATTACK_SECONDS = 6.0  # how long each attack runs while the normal client measures
TURNS = 16            # the normal client's turns per measurement


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument('url', nargs='?')
    p.add_argument('--pid', type=int)
    p.add_argument('--serve')
    p.add_argument('--transport')
    p.add_argument('--only')
    p.add_argument('--max-sessions', type=int, default=8)
    p.add_argument('--strict', action='store_true')
    return p.parse_args()


def rss_mb(pid):
    if pid is None:
        return None
    try:
        for line in pathlib.Path(f'/proc/{pid}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024
    except OSError:
        return None
    return None


def p95(values):
    if not values:
        return float('inf')
    v = sorted(values)
    return v[min(len(v) - 1, int(round(0.95 * (len(v) - 1))))]


def raw_upgrade(port, timeout=10, receive_buffer=None):
    """A raw socket after a WebSocket handshake (the 101 read), or None where it was refused."""
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if receive_buffer:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, receive_buffer)  # (before connect)
    s.settimeout(timeout)
    s.connect((HOST, port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f'GET /ws HTTP/1.1\r\nHost: {HOST}:{port}\r\nUpgrade: websocket\r\n'
               f'Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n').encode())
    head = b''
    while b'\r\n\r\n' not in head and len(head) < 8192:
        b = s.recv(1)
        if not b:
            s.close()
            return None
        head += b
    if b' 101 ' not in head.split(b'\r\n')[0]:
        s.close()
        return None
    return s


masked = wsclient.frame_bytes


def ended_within(s, seconds):
    """Reads until the peer ends the stream; True where it did within `seconds`."""
    s.settimeout(0.5)
    until = time.monotonic() + seconds
    while time.monotonic() < until:
        try:
            b = s.recv(65536)
            if not b:
                return True
        except socket.timeout:
            continue
        except OSError:
            return True
    return False


class Normal:
    """The normal client: one session, turns one after another, line → first FAP frame."""

    def __init__(self, port):
        self.port = port
        self.c = wsclient.Client(port, timeout=30)
        hello = self.c.json()
        if hello.get('type') != 'hello':
            raise RuntimeError(f'the normal client got {hello} instead of the hello')
        limits = hello.get('limits', {})
        self.interval = 1.05 / float(limits.get('lines_per_second', 2))
        self.burst = int(limits.get('burst', 1))

    def turn(self):
        """Seconds from the line to the first FAP message (None where the turn failed)."""
        began = time.monotonic()
        self.c.send('hello there')
        first = None
        while True:
            if time.monotonic() - began > 60:
                raise RuntimeError('a turn took over 60 s')
            op, p = self.c.recv()
            if op == 2 and p[:1] == b'\x02' and first is None:
                first = time.monotonic() - began
            elif op == 1:
                m = json.loads(p)
                if m['type'] in ('end', 'error'):
                    return first if m['type'] == 'end' else None

    def measure(self, turns, stop_at, spacing=0.0):
        """Up to `turns` turns, paced under the server's rate (and `spacing` seconds apart at
        least), until `stop_at`."""
        out, failed = [], 0
        for k in range(turns):
            if time.monotonic() >= stop_at:
                break
            began = time.monotonic()
            try:
                t = self.turn()
            except (OSError, wsclient.Closed) as e:
                return out, failed + 1, str(e)
            if t is None:
                failed += 1
            else:
                out.append(t)
            wait = max(spacing, self.interval if k + 1 >= self.burst else 0.0)
            time.sleep(max(0.0, wait - (time.monotonic() - began)))
        return out, failed, None


def timed_get(port, timeout=10):
    began = time.monotonic()
    try:
        answer = wsclient.http(port, f'GET / HTTP/1.1\r\nHost: {HOST}:{port}\r\n\r\n'.encode(),
                               timeout=timeout)
    except OSError:
        return float('inf')
    return time.monotonic() - began if answer.startswith(b'HTTP/1.1 200') else float('inf')


def timed_session(port, timeout=10):
    """Seconds until a new session hears its first message (hello, or 'full' and 1013)."""
    began = time.monotonic()
    try:
        c = wsclient.Client(port, timeout=timeout)
        c.json()
        elapsed = time.monotonic() - began
        c.sock.close()
        return elapsed
    except (OSError, wsclient.Closed, ValueError):
        return float('inf')


# ---- the attacks: each a function (port, stop event, notes dict) run in a thread ----------------

def attack_oversized(port, stop, notes):
    """4 connections each send a frame header claiming ~2 GiB or 500 MB, then junk as fast as they
    can: each must be closed by the server, having taken far less than it claimed."""
    junk = b'x' * 65536
    results = []

    def one(claim):
        s = raw_upgrade(port)
        if s is None:
            results.append((0, False))
            return
        s.settimeout(2)
        s.sendall(masked(1, b'', length=claim))
        sent, until = 0, time.monotonic() + ATTACK_SECONDS
        try:
            while sent < (512 << 20) and time.monotonic() < until and not stop.is_set():
                sent += s.send(junk)
        except OSError:
            pass  # closed by the server, or it stopped reading (a timeout)
        results.append((sent, ended_within(s, 3)))
        s.close()
    threads = [threading.Thread(target=one, args=(claim,))
               for claim in ((2 << 30) - 1024, 500 << 20, 500 << 20, 500 << 20)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(ATTACK_SECONDS + 10)
    notes['sent_mb'] = round(max([r[0] for r in results] or [0]) / 2**20, 1)
    notes['closed'] = f'{sum(r[1] for r in results)}/{len(results)}'
    notes['ok'] = len(results) == 4 and all(sent < (64 << 20) and closed for sent, closed in results)


def attack_lying(port, stop, notes):
    """20 connections claim more than they send (3000, 65535, 2^40 bytes) and fall silent."""
    socks = []
    for k in range(20):
        s = raw_upgrade(port)
        if s is None:
            continue
        s.sendall(masked(1, b'hi', length=[3000, 65535, 1 << 40][k % 3]))
        socks.append(s)
    stop.wait(ATTACK_SECONDS)
    notes['held'] = len(socks)
    notes['ok'] = True
    for s in socks:
        s.close()


def attack_frames(port, stop, notes):
    """Connections that send fragmented, interleaved, unmasked or reserved frames: each must be
    closed within 5 s."""
    bad = [masked(1, b'a', fin=False) + masked(2, b'b'),          # interleaved messages
           masked(0, b'no start'),                                  # continuation, no start
           masked(1, b'hi', mask=False),                            # unmasked
           bytes([0xc1, 0x80]) + os.urandom(4),                     # reserved bits
           masked(3, b'x'),                                         # reserved opcode
           masked(9, b'p' * 10, fin=False),                         # fragmented control
           masked(9, b'p' * 126)]                                   # control frame > 125
    closed, total, until = 0, 0, time.monotonic() + ATTACK_SECONDS
    while time.monotonic() < until and not stop.is_set() and total < 70:
        s = raw_upgrade(port)
        if s is None:
            time.sleep(0.05)
            continue
        try:
            s.sendall(bad[total % len(bad)])
            closed += ended_within(s, 5)
        except OSError:
            closed += 1
        total += 1
        s.close()
    notes['closed'] = f'{closed}/{total}'
    notes['ok'] = total > 0 and closed == total


def attack_never_read(port, stop, notes):
    """4 sessions send lines and never read: their turns' audio piles up."""
    socks = []
    for _ in range(4):
        s = raw_upgrade(port, receive_buffer=4096)
        if s is not None:
            socks.append(s)
    dropped, until = set(), time.monotonic() + 2 * ATTACK_SECONDS  # (long enough to pile 4 MiB)
    while time.monotonic() < until and not stop.is_set():  # 10 lines a second each
        for i, s in enumerate(socks):
            if i in dropped:
                continue
            try:
                s.settimeout(0.2)
                s.sendall(masked(1, b'tell me a long story'))
            except socket.timeout:
                pass  # (its own socket is full: the server stopped reading it)
            except OSError:
                dropped.add(i)  # the server cut it
        time.sleep(0.1)
    notes['dropped'] = f'{len(dropped)}/{len(socks)}'
    notes['ok'] = True
    for s in socks:
        s.close()


def attack_never_close(port, stop, notes, max_sessions=8):
    """Sessions that answer pings but never answer a close: every free slot, and 10 past it (told
    full, 1013). The 10 must be cut by the server within the attack's time."""
    clients = []
    for _ in range(max_sessions + 10):
        try:
            c = wsclient.Client(port, timeout=2)
            clients.append(c)
        except (OSError, wsclient.Closed):
            pass

    def answer_pings(c):
        while not stop.is_set():
            try:
                b0, b1 = c._read(2)
                n = b1 & 0x7f
                if n == 126:
                    n = struct.unpack('>H', c._read(2))[0]
                elif n == 127:
                    n = struct.unpack('>Q', c._read(8))[0]
                payload = c._read(n)
                if b0 & 0x0f == 9:
                    c.frame(10, payload)  # a pong, never a close
            except socket.timeout:
                continue
            except (OSError, wsclient.Closed):
                return 'cut'
        return 'held'
    results = []
    threads = [threading.Thread(target=lambda c=c: results.append(answer_pings(c)))
               for c in clients]
    for t in threads:
        t.start()
    stop.wait(ATTACK_SECONDS + 12)  # (its whole time: those told full are cut by close_seconds)
    stop.set()  # (the sessions in a slot are held, not cut: their idle close comes later)
    for t in threads:
        t.join(5)
    notes['sessions'] = len(clients)
    notes['cut'] = f'{results.count("cut")}/{len(clients)}'
    # Told full (1013) and not answering: cut within the attack's time.
    notes['ok'] = results.count('cut') >= 10
    for c in clients:
        c.sock.close()


def attack_slowloris(port, stop, notes):
    """100 connections trickle a request head a byte a second; reopened when dropped."""
    head = f'GET / HTTP/1.1\r\nHost: {HOST}:{port}\r\nUser-Agent: slow\r\n'.encode() + b'X-a: b\r\n' * 100
    socks = {}
    reopened = 0
    until = time.monotonic() + ATTACK_SECONDS
    while time.monotonic() < until and not stop.is_set():
        for k in range(100):
            if k not in socks:
                try:
                    socks[k] = [socket.create_connection((HOST, port), timeout=2), 0]
                    reopened += 1
                except OSError:
                    continue
            s, at = socks[k]
            try:
                s.send(head[at % len(head):at % len(head) + 1])
                socks[k][1] += 1
            except OSError:
                s.close()
                del socks[k]
        stop.wait(1.0)
    notes['opened'] = reopened
    notes['ok'] = True
    for s, _ in socks.values():
        s.close()


def attack_connections(port, stop, notes):
    """300 connections at once, silent."""
    socks = []
    for _ in range(300):
        try:
            socks.append(socket.create_connection((HOST, port), timeout=2))
        except OSError:
            break
    notes['open'] = len(socks)
    stop.wait(ATTACK_SECONDS)
    notes['ok'] = True
    for s in socks:
        s.close()


def attack_churn(port, stop, notes, pid=None):
    """2000 connect/disconnects (plain, upgraded then closed, upgraded then cut, a request then
    cut); the server's RSS after must be that before (within 8 MB)."""
    def churn(n):
        for k in range(n):
            try:
                if k % 4 == 0:
                    socket.create_connection((HOST, port), timeout=2).close()
                elif k % 4 == 1:
                    s = raw_upgrade(port, timeout=5)
                    if s is not None:
                        s.sendall(masked(8, struct.pack('>H', 1000)))
                        s.close()
                elif k % 4 == 2:
                    s = raw_upgrade(port, timeout=5)
                    if s is not None:
                        s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack('ii', 1, 0))
                        s.close()  # a reset
                else:
                    s = socket.create_connection((HOST, port), timeout=2)
                    s.sendall(b'GET / HTTP/1.1\r\nHost: x\r\n')
                    s.close()
            except OSError:
                pass
            if stop.is_set() and k > 0:
                pass
    churn(200)  # the warm-up: pools and caches grow to their size
    time.sleep(1)
    before = rss_mb(pid)
    began = time.monotonic()
    churn(2000)
    notes['seconds'] = round(time.monotonic() - began, 1)
    time.sleep(2)
    after = rss_mb(pid)
    if before is not None and after is not None:
        notes['rss_mb'] = f'{before:.1f}→{after:.1f}'
        notes['ok'] = after - before <= 8
    else:
        notes['ok'] = True


LONG_CASES = {'never_read', 'never_close'}  # run their whole time; the others stop once measured
CASES = ['oversized', 'lying', 'frames', 'never_read', 'never_close', 'slowloris', 'connections',
         'churn']


def run_case(name, port, pid, alone_p95, max_sessions, strict):
    stop = threading.Event()
    notes = {}
    fn = {'oversized': attack_oversized, 'lying': attack_lying, 'frames': attack_frames,
          'never_read': attack_never_read, 'slowloris': attack_slowloris,
          'connections': attack_connections,
          'never_close': lambda p, s, n: attack_never_close(p, s, n, max_sessions),
          'churn': lambda p, s, n: attack_churn(p, s, n, pid)}[name]
    normal = Normal(port)  # before the attack: it holds its own slot
    rss_before = rss_mb(pid)
    t = threading.Thread(target=fn, args=(port, stop, notes), daemon=True)
    t.start()
    time.sleep(1.0)  # the attack under way
    # GET / and a new session, probed beside the normal client's turns.
    gets, sessions, probing = [], [], threading.Event()

    def probe():
        for _ in range(3):
            gets.append(timed_get(port))
            sessions.append(timed_session(port))
            if probing.wait(0.5):
                break
    prober = threading.Thread(target=probe, daemon=True)
    prober.start()
    # The attacks that build up over time are measured over their whole time.
    spacing = 2 * ATTACK_SECONDS / TURNS if name in LONG_CASES else 0.0
    times, failed, error = normal.measure(TURNS, time.monotonic() + 2 * ATTACK_SECONDS + 20,
                                          spacing)
    probing.set()
    prober.join(25)
    rss_peak = rss_mb(pid)
    if name not in LONG_CASES:
        stop.set()
    t.join(ATTACK_SECONDS + 30)
    stop.set()
    t.join(10)
    try:
        normal.c.sock.close()
    except OSError:
        pass
    p = p95(times)
    within = p <= 2 * alone_p95 or p - alone_p95 <= 0.05
    g, s = max(gets or [float('inf')]), max(sessions or [float('inf')])
    ok = (p <= 1.0 and (within or not strict) and not failed and error is None and g <= 1.0 and
          s <= 1.0 and notes.get('ok', False))
    rss = '' if rss_before is None else f' rss {rss_before:.0f}→{rss_peak or 0:.0f} MB'
    extra = ' '.join(f'{k}={v}' for k, v in notes.items() if k != 'ok')
    print(f'{"ok  " if ok else "FAIL"} {name:12s} p95 {p * 1000:8.1f} ms (alone {alone_p95 * 1000:.1f},'
          f' {"within 2×" if within else "NOT within 2×"})'
          f'  turns {len(times)}/{TURNS}{f" failed {failed}" if failed else ""}'
          f'{f" ({error})" if error else ""}  GET / {g * 1000:.0f} ms  new session {s * 1000:.0f} ms'
          f'{rss}  {extra}', flush=True)
    return ok


def start_server(args):
    """(process, port, work folder) for --serve or --transport."""
    work = pathlib.Path(tempfile.mkdtemp(prefix='toonface-hostile-'))
    if args.serve:
        data = servekit.data_folder(work)
        cmd = [args.serve, 'serve', '--port', '0', '--max-sessions', str(args.max_sessions),
               '--idle', '20', '--rate', '100']
        env = dict(os.environ, TOONFACE_DATA=str(data))
    else:
        cmd = [args.transport, '--max-sessions', str(args.max_sessions), '--idle', '20',
               '--close', '3', '--head', '3']
        env = dict(os.environ)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    url = p.stdout.readline().strip()
    if not url.startswith('http://127.0.0.1:'):
        p.kill()
        sys.exit(f'FAIL {cmd[0]} printed {url!r} instead of its URL: {p.stderr.read()}')
    return p, url, work


def main():
    args = parse_args()
    proc, work = None, None
    if args.serve or args.transport:
        proc, url, work = start_server(args)
        pid = proc.pid
    else:
        url, pid = args.url, args.pid
    if not url or not url.startswith(f'http://{HOST}:'):
        sys.exit('hostile.py: a loopback URL (http://127.0.0.1:PORT/), --serve or --transport')
    port = int(url.rsplit(':', 1)[1].strip('/'))
    cases = args.only.split(',') if args.only else CASES
    failures = []
    try:
        normal = Normal(port)
        normal.measure(3, time.monotonic() + 30)  # (warm-up: the first turns load what they need)
        times, failed, error = normal.measure(TURNS, time.monotonic() + 60)
        normal.c.sock.close()
        alone = p95(times)
        print(f'alone            p95 {alone * 1000:8.1f} ms  turns {len(times)}/{TURNS}  '
              f'GET / {timed_get(port) * 1000:.0f} ms  new session {timed_session(port) * 1000:.0f} ms'
              f'{"" if pid is None else f"  rss {rss_mb(pid):.0f} MB"}', flush=True)
        if error or failed:
            sys.exit(f'FAIL the normal client alone: {error or f"{failed} turns failed"}')
        for name in cases:
            time.sleep(1.0)  # the last attack's leftovers closed
            try:
                if not run_case(name, port, pid, alone, args.max_sessions, args.strict):
                    failures.append(name)
            except (OSError, wsclient.Closed, RuntimeError, ValueError) as e:
                print(f'FAIL {name:12s} {type(e).__name__}: {e}', flush=True)
                failures.append(name)
            if proc is not None and proc.poll() is not None:
                failures.append('the server ended')
                break
    finally:
        if proc is not None:
            proc.terminate()
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                failures.append('the server did not end on SIGTERM')
        if work is not None:
            shutil.rmtree(work, ignore_errors=True)
    if failures:
        sys.exit(f'{len(failures)} failed: ' + ', '.join(failures))
    print('all passed')


if __name__ == '__main__':
    main()

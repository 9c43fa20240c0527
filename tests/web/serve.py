#!/usr/bin/env python3
# tests/web/serve.py TOONFACE: toonface serve as users (and attackers) meet it, on loopback: the
# page and its files with their types and a restrictive CSP; nothing else served (no traversal);
# junk HTTP refused; the protocol's turn whole (reply, audio, FAP frames that decode and add up);
# each connection its own conversation; every bound (line length, malformed and oversized
# messages, rate, sessions, idle) answered by an error or a close, never a crash; AIML <system>
# never run. Exits 1 at the first failure.
# SPDX-License-Identifier: GPL-3.0-or-later
import os
import re
import pathlib
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import servekit  # noqa: E402
import wsclient  # noqa: E402

toonface = os.path.abspath(sys.argv[1])
source = servekit.source
failures = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        failures.append(what)



work = pathlib.Path(tempfile.mkdtemp(prefix='toonface-serve-'))
data = servekit.data_folder(work)
# A bot whose templates ask for <system> and <javascript>, which serve never runs.
marker = work / 'system-ran'
bot = work / 'bot'
bot.mkdir()
(bot / 'evil.aiml').write_text(f'''<?xml version="1.0" encoding="UTF-8"?>
<aiml version="2.0">
<category><pattern>RUN</pattern><template>I ran <system>touch {marker}</system>
<javascript>1</javascript> nothing.</template></category>
<category><pattern>MY NAME IS *</pattern><template><think><set name="name"><star/></set></think>Hello <get name="name"/>.</template></category>
<category><pattern>WHAT IS MY NAME</pattern><template>Your name is <get name="name"/>.</template></category>
<category><pattern>*</pattern><template>I heard you.</template></category>
</aiml>
''')
env = dict(os.environ, TOONFACE_DATA=str(data))


def start(*args):
    return servekit.start(toonface, env, *args)


def get(port, path, method='GET', host=None):
    raw = http_raw(port, f'{method} {path} HTTP/1.1\r\nHost: {host or f"127.0.0.1:{port}"}\r\n\r\n')
    head, _, body = raw.partition(b'\r\n\r\n')
    lines = head.decode(errors='replace').split('\r\n')
    status = int(lines[0].split(' ')[1]) if lines[0].startswith('HTTP/') else 0
    headers = {l.split(':', 1)[0].lower(): l.split(':', 1)[1].strip() for l in lines[1:] if ':' in l}
    return status, headers, body


def http_raw(port, text):
    return wsclient.http(port, text.encode() if isinstance(text, str) else text)


# ---- a missing wasm build is one line naming the command that builds it -----------------------
bare = work / 'bare'
bare.mkdir()
for d in ('faces', 'expressions', 'engine'):
    (bare / d).symlink_to(source / d)
r = subprocess.run([toonface, 'serve', '--port', '0'], capture_output=True, text=True,
                   env=dict(env, TOONFACE_DATA=str(bare)), timeout=60)
check(r.returncode == 1 and r.stderr.count('\n') == 1 and 'tools/web-build' in r.stderr,
      f'without the wasm build: one line naming the command ({r.stderr.strip()})')

server, port = start('--bot', str(bot), '--max-sessions', '3', '--idle', '3', '--rate', '2')
try:
    # ---- the page and its files ---------------------------------------------------------------
    for path, kind in [('/', 'text/html'), ('/app.js', 'text/javascript'), ('/app.css', 'text/css'),
                       ('/face.glb', 'model/gltf-binary'), ('/wasm/toonface_face.js', 'text/javascript'),
                       ('/wasm/toonface_face.wasm', 'application/wasm')]:
        status, headers, body = get(port, path)
        csp = headers.get('content-security-policy', '')
        check(status == 200 and headers.get('content-type', '').startswith(kind) and
              "default-src 'none'" in csp and "script-src 'self' 'wasm-unsafe-eval'" in csp and
              headers.get('x-content-type-options') == 'nosniff' and len(body) > 0,
              f'GET {path}: 200, {kind}, the CSP, nosniff')
    check(get(port, '/face.glb')[2] == (source / 'faces/models/pip.glb').read_bytes(),
          'the face served is pip.glb byte for byte')
    check(get(port, '/', 'HEAD')[0] == 200, 'HEAD / answers')
    # ---- nothing else: no traversal, no other method, no other host --------------------------
    for path in ['/../../../../etc/passwd', '/%2e%2e/%2e%2e/%2e%2e/etc/passwd', '//etc/passwd',
                 '/face.glb/../../../etc/passwd', '/wasm/../face.glb', '/wasm/%2e%2e/%2e%2e/CMakeLists.txt',
                 '/wasm/..%2f..%2fCMakeLists.txt', '/engine/web/page/serve/index.html',
                 '/faces/models/pip.glb', '/CMakeLists.txt', '/wasm/', '/wasm', '/%5c..%5cetc%5cpasswd',
                 '/index.html?x=../../etc/passwd/']:
        status, _, body = get(port, path)
        check(status in (400, 404) and b'root:' not in body and b'cmake_minimum' not in body,
              f'GET {path}: {status}, nothing served')
    status, _, body = get(port, '/app.js%00')  # (a decoder could end the path at %00)
    check(status == 404 or body == get(port, '/app.js')[2], 'GET /app.js%00: nothing but app.js')
    check(get(port, '/', 'POST')[0] == 405, 'POST /: 405')
    check(get(port, '/', 'DELETE')[0] == 405, 'DELETE /: 405')
    check(get(port, '/', host='evil.example:80')[0] == 403, 'a foreign Host (DNS rebinding): 403')
    for junk in [b'\x00\xff\xfe garbage\r\n\r\n', b'GET\r\n\r\n', b'GET / HTTP/9.9\r\n\r\n',
                 b'GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -5\r\n\r\n',
                 b'GET / HTTP/1.1\r\n' + b'X-Long: ' + b'a' * 100000 + b'\r\n\r\n',
                 b'GET /' + b'a' * 70000 + b' HTTP/1.1\r\n\r\n', os.urandom(3000)]:
        answer = http_raw(port, junk)
        check(answer == b'' or re.match(rb'HTTP/[0-9.]+ [45][0-9][0-9] ', answer) is not None,
              f'junk HTTP {junk[:24]!r}…: refused ({answer[:32]!r})')
    check(get(port, '/')[0] == 200, 'after the junk the page is still served')

    # ---- a turn, whole -------------------------------------------------------------------------
    c = wsclient.Client(port)
    hello = c.json()
    check(hello['type'] == 'hello' and hello['protocol'] == 1 and hello['fps'] == 25 and
          len(hello['quant']) == 68, 'the hello: protocol 1, 25 fps, 68 quantiser steps')
    c.send('my name is Ada')
    reply, audio, frames, q = None, 0, 0, [0] * 68
    first_sample, first_frame, order_ok, values_ok = 0, 0, True, True
    while True:
        op, p = c.recv()
        if op == 1:
            m = __import__('json').loads(p)
            if m['type'] == 'reply':
                reply = m
            elif m['type'] == 'end':
                end = m
                break
            continue
        kind, count, turn, first = p[0], p[1], *struct.unpack('<HI', p[2:8])
        if kind == 1:
            order_ok &= first == first_sample and (len(p) - 8) % 2 == 0
            first_sample += (len(p) - 8) // 2
            continue
        order_ok &= kind == 2 and first == first_frame and count >= 1
        pos = 8
        for _ in range(count):
            mask, pos = p[pos:pos + 9], pos + 9
            for i in range(68):
                if mask[i // 8] >> (i % 8) & 1:
                    values_ok &= i >= 2
                    z, shift = 0, 0
                    while True:
                        b = p[pos]
                        pos += 1
                        z |= (b & 0x7f) << shift
                        shift += 7
                        if not b & 0x80:
                            break
                    delta = (z >> 1) ^ -(z & 1)
                    values_ok &= delta != 0
                    q[i] += delta
            values_ok &= all(abs(v * s) <= 100000 for v, s in zip(q, hello['quant']))
        order_ok &= pos == len(p)
        first_frame += count
    check(reply is not None and reply['text'] == 'Hello Ada.' and reply['turn'] == 1,
          f'the reply text: {reply and reply["text"]!r}')
    check(order_ok and first_sample == end['samples'] > 0 and first_frame == end['frames'] > 0,
          f'audio ({first_sample} samples) and FAP frames ({first_frame}) in order, as the end counts them')
    check(values_ok, 'every FAP frame decodes: masks name changed FAPs 3..68 only, values in range')
    check(abs(end['frames'] / 25 - (end['seconds'] + 1.5)) <= 0.05,
          'the frames cover the speech and its 1.5 s tail at 25 fps')
    kbps = end['fap_bytes'] * 8 / (end['frames'] / 25) / 1000
    check(kbps <= 8, f'the FAP stream: {kbps:.2f} kbit/s at 25 fps (at most 8)')
    # ---- each connection its own conversation --------------------------------------------------
    d = wsclient.Client(port)
    d.json()
    d.turn('my name is Bob')
    check(c.turn('what is my name')[0]['text'] == 'Your name is Ada.', 'the first session keeps Ada')
    check(d.turn('what is my name')[0]['text'] == 'Your name is Bob.', 'the second keeps Bob')
    # ---- AIML <system> and <javascript> never run ----------------------------------------------
    r = d.turn('run')
    check(r[1] is not None and not marker.exists(), f'<system> not run: {r[0].get("text")!r}')
    # ---- refused messages: an error, the session goes on ---------------------------------------
    for what, send in [('a line of 501 bytes', lambda: c.send('a' * 501)),
                       ('invalid UTF-8', lambda: c.send(b'hello \xff\xfe')),
                       ('a binary message', lambda: c.frame(2, b'\x01\x02')),
                       ('an empty line', lambda: c.send('   '))]:
        send()
        m = c.json()
        check(m['type'] == 'error', f'{what}: an error ({m.get("message")})')
    check(c.turn('my name is Ada')[0]['type'] == 'reply', 'after the errors the session still answers')
    # A line in fragments is one message (RFC 6455), answered as a whole.
    c.frame(1, b'my name ', fin=False)
    c.frame(0, b'is Ada')
    reply, end = c.take()[:2]
    check(end is not None and reply['you'] == 'my name is Ada',
          f'a line sent in two fragments is answered as one ({reply})')
    # ---- too many lines at once: refused beyond the burst --------------------------------------
    e = wsclient.Client(port)
    e.json()
    for _ in range(7):
        e.send('hello')
    kinds = []
    while len([k for k in kinds if k in ('end', 'error')]) < 7:
        kinds.append(e.json()['type'])
    check(kinds.count('error') >= 2 and kinds.count('end') <= 5, f'7 lines at once: {kinds.count("end")} answered, {kinds.count("error")} refused')
    # ---- sessions: at most 3 ------------------------------------------------------------------
    f = wsclient.Client(port)
    m = f.json()
    try:
        f.recv()
        closed = None
    except wsclient.Closed:
        closed = f.closed
    check(m['type'] == 'error' and 'full' in m['message'] and closed and closed[0] == 1013,
          f'a fourth session: told the server is full and closed ({closed})')
    for x in (d, e, f):
        x.close()
    # ---- oversized messages and lying lengths close the connection ----------------------------
    def session():
        """A new session once one is free (closing ones are counted out as the server sees them)."""
        for _ in range(200):
            x = wsclient.Client(port)
            m = x.json()
            if m['type'] == 'hello':
                return x
            x.sock.close()
            time.sleep(0.05)
        sys.exit('FAIL no session came free')

    def closed_by_server(x, what, codes):
        try:
            while True:
                x.recv()
        except TimeoutError:
            check(False, f'{what}: not closed')
        except (wsclient.Closed, OSError) as err:
            check(codes is None or x.closed is not None and x.closed[0] in codes,
                  f'{what}: closed ({x.closed or err})')

    for what, length, body in [('a text message of 5000 bytes', None, b'a' * 5000),
                               ('a frame claiming 2^40 bytes', 1 << 40, b'a' * 10),
                               ('a frame claiming 2^63 - 1 bytes', (1 << 63) - 1, b'')]:
        x = session()
        x.sock.settimeout(15)
        x.frame(1, body, length=length)
        closed_by_server(x, what, (1009, 1002) if length is None else None)
        x.sock.close()
    # ---- a session that keeps sending junk is closed after 10 refusals -------------------------
    x = session()
    for _ in range(10):
        x.frame(2, b'junk')
    errors = 0
    try:
        while True:
            op, p = x.recv()
            errors += op == 1
    except wsclient.Closed:
        pass
    check(errors == 10 and x.closed and x.closed[0] == 1008, f'10 refused messages, then closed ({x.closed})')
    x.sock.close()
    # ---- an idle session is closed (--idle 3) ---------------------------------------------------
    x = session()
    x.sock.settimeout(20)
    began = time.monotonic()
    closed_by_server(x, 'a session idle for 3 s', (1000,))
    check(2.5 <= time.monotonic() - began <= 15, f'closed after {time.monotonic() - began:.1f} s idle')
    x.sock.close()
    # ---- and after all that the server is well -------------------------------------------------
    check(server.poll() is None, 'the server is still running')
    check(get(port, '/')[0] == 200, 'the page is still served')
    x = session()
    check(x.turn('hello')[1] is not None, 'a new session still gets a whole turn')
    x.close()
    c.close()
finally:
    if not servekit.stop(server):
        failures.append('the server did not end on SIGTERM')

# ---- --host: one notice that it is reachable ------------------------------------------------------
p = subprocess.Popen([toonface, 'serve', '--port', '0', '--host', '0.0.0.0'], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, text=True, env=env)
url = p.stdout.readline()
p.terminate()
_, err = p.communicate(timeout=20)
check(url.startswith('http://0.0.0.0:') and err.count('reachable from other machines') == 1,
      f'--host 0.0.0.0: {url.strip()} and one notice that it is reachable')

shutil.rmtree(work, ignore_errors=True)
if failures:
    sys.exit(f'{len(failures)} failed: ' + '; '.join(failures))
print('all passed')

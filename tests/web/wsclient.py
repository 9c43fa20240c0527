# A small WebSocket client (RFC 6455) for the serve tests, on the standard library alone: it can
# also send what a browser never would (bad frames, huge lengths, junk) to see the server refuse.
# SPDX-License-Identifier: GPL-3.0-or-later
import base64
import json
import os
import socket
import struct
import time


def frame_bytes(opcode, payload, fin=True, length=None, mask=True):
    """One client frame as bytes (masked unless told not to); `length` lies about its size."""
    n = len(payload) if length is None else length
    head = bytes([(0x80 if fin else 0) | opcode])
    m = 0x80 if mask else 0
    if n < 126:
        head += bytes([m | n])
    elif n < 65536:
        head += bytes([m | 126]) + struct.pack('>H', n)
    else:
        head += bytes([m | 127]) + struct.pack('>Q', n)
    if not mask:
        return head + payload
    key = os.urandom(4)
    return head + key + bytes(b ^ key[i % 4] for i, b in enumerate(payload))


class Closed(Exception):
    pass


class Client:
    def __init__(self, port, host='127.0.0.1', origin=None, host_header=None, timeout=30):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        lines = [f'GET /ws HTTP/1.1', f'Host: {host_header or f"{host}:{port}"}',
                 'Upgrade: websocket', 'Connection: Upgrade', f'Sec-WebSocket-Key: {key}',
                 'Sec-WebSocket-Version: 13']
        if origin:
            lines.append(f'Origin: {origin}')
        self.sock.sendall(('\r\n'.join(lines) + '\r\n\r\n').encode())
        head = b''
        while b'\r\n\r\n' not in head:
            b = self.sock.recv(1)
            if not b:
                raise Closed('the server closed the handshake')
            head += b
        self.status = int(head.split(b' ', 2)[1])
        if self.status != 101:
            raise Closed(f'handshake answered {self.status}')
        self.closed = None  # (code, reason) once the server closed

    def frame(self, opcode, payload, fin=True, length=None, mask=True):
        """Sends one frame; `length` lies about its size when given."""
        self.sock.sendall(frame_bytes(opcode, payload, fin, length, mask))

    def send(self, text):
        self.frame(1, text.encode() if isinstance(text, str) else text)

    def _read(self, n):
        out = b''
        while len(out) < n:
            b = self.sock.recv(n - len(out))
            if not b:
                raise Closed('the connection ended')
            out += b
        return out

    def recv(self):
        """The next message: (opcode, bytes); a close frame raises Closed with its code; a ping is
        answered with a pong, as browsers do."""
        while True:
            op, payload = self._frame()
            if op == 9:
                self.frame(10, payload)
                continue
            return op, payload

    def _frame(self):
        b0, b1 = self._read(2)
        n = b1 & 0x7f
        if n == 126:
            n = struct.unpack('>H', self._read(2))[0]
        elif n == 127:
            n = struct.unpack('>Q', self._read(8))[0]
        payload = self._read(n)
        op = b0 & 0x0f
        if op == 8:
            code = struct.unpack('>H', payload[:2])[0] if len(payload) >= 2 else 1005
            self.closed = (code, payload[2:].decode(errors='replace'))
            raise Closed(f'closed {code} {self.closed[1]}')
        return op, payload

    def json(self):
        """The next text message as JSON (binary ones before it are skipped)."""
        while True:
            op, p = self.recv()
            if op == 1:
                return json.loads(p)

    def turn(self, line):
        """Sends a line and takes its reply whole: (reply, end, audio bytes, FAP messages)."""
        self.send(line)
        return self.take()

    def take(self):
        """Takes the next turn whole: (reply, end, audio bytes, FAP messages); (error, None, …)
        where the server answered with an error."""
        reply, audio, faps, started = None, 0, [], time.monotonic()
        while True:
            op, p = self.recv()
            if op == 2:
                if p[0] == 1:
                    audio += len(p) - 8
                else:
                    faps.append(p)
                continue
            m = json.loads(p)
            if m['type'] == 'reply':
                reply = m
            elif m['type'] == 'end':
                return reply, m, audio, faps
            elif m['type'] == 'error':
                return m, None, audio, faps

    def close(self):
        try:
            self.frame(8, struct.pack('>H', 1000))
        except OSError:
            pass
        self.sock.close()


def http(port, raw, host='127.0.0.1', timeout=10):
    """Sends raw bytes to the HTTP port; the whole answer (b'' where it closed at once)."""
    s = socket.create_connection((host, port), timeout=timeout)
    s.sendall(raw)
    out = b''
    try:
        while True:
            b = s.recv(65536)
            if not b:
                break
            out += b
    except (ConnectionResetError, socket.timeout):
        pass
    s.close()
    return out

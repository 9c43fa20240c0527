# What the serve tests share: a data folder for `toonface serve` beside the source tree's (its
# faces, sets and bot, and the wasm build's output: the real one where it was built, else
# stand-ins — the tests serve them, they do not run them), and starting serve on a free port.
# SPDX-License-Identifier: GPL-3.0-or-later
import os
import pathlib
import shutil
import subprocess
import sys

source = pathlib.Path(__file__).resolve().parents[2]


def data_folder(work):
    """Makes WORK/data for TOONFACE_DATA and returns it."""
    data = pathlib.Path(work) / 'data'
    (data / 'build-wasm' / 'web').mkdir(parents=True)
    for d in ('faces', 'expressions', 'engine'):
        (data / d).symlink_to(source / d)
    for name in ('toonface_face.js', 'toonface_face.wasm'):
        built = source / 'build-wasm' / 'web' / name
        target = data / 'build-wasm' / 'web' / name
        if built.is_file():
            shutil.copy(built, target)
        else:
            target.write_bytes(b'\0asm\1\0\0\0' if name.endswith('.wasm') else b'export default 1;\n')
    return data


def stop(server):
    """Ends a serve process: SIGTERM, then SIGKILL if it has not ended in 20 s; False then."""
    server.terminate()
    try:
        server.wait(timeout=20)
        return True
    except subprocess.TimeoutExpired:
        server.kill()
        return False


def start(toonface, env, *args):
    """`toonface serve --port 0 ARGS`: the process and the port it printed."""
    p = subprocess.Popen([toonface, 'serve', '--port', '0', *args], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    url = p.stdout.readline().strip()
    if not url.startswith('http://127.0.0.1:'):
        p.kill()
        print(p.stderr.read())
        sys.exit(f'FAIL toonface serve printed {url!r} instead of its URL')
    return p, int(url.rsplit(':', 1)[1].strip('/'))

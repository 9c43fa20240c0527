#!/usr/bin/env python3
# tests/web/serve_responder.py TOONFACE: `toonface serve --responder URL` with a fake
# chat-completions endpoint on loopback (tests/cli/chat_server.py): the page receives the
# endpoint's reply and its mood, the first sentence spoken (audio and FAP frames) before the rest
# of the reply has come, the later sentences as "sentence" messages of the same turn, then the end;
# an endpoint that fails gives the bot's answer instead. Exits 1 at the first failure.
# SPDX-License-Identifier: GPL-3.0-or-later
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import servekit  # noqa: E402
import wsclient  # noqa: E402

toonface = os.path.abspath(sys.argv[1])
work = pathlib.Path(tempfile.mkdtemp(prefix='toonface-serve-responder-'))
failures = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        failures.append(what)


endpoint = subprocess.Popen([sys.executable, str(servekit.source / 'tests/cli/chat_server.py'),
                             str(work)])
deadline = time.monotonic() + 20
while not (work / 'port').exists() and time.monotonic() < deadline:
    time.sleep(0.02)
if not (work / 'port').exists():
    endpoint.kill()
    sys.exit('FAIL the fake chat-completions endpoint did not start')
api = int((work / 'port').read_text())
env = dict(os.environ, TOONFACE_DATA=str(servekit.data_folder(work)))
server, port = servekit.start(toonface, env, '--responder', f'http://127.0.0.1:{api}/stream',
                              '--model', 'fake-model')
try:
    c = wsclient.Client(port)
    hello = c.json()
    check(hello['type'] == 'hello', 'the session says hello')
    c.send('hello there')
    reply, sentences, audio, faps, end = None, [], 0, 0, None
    audio_before_rest = 0
    released = False
    while end is None:
        op, p = c.recv()
        if op == 2:
            if p[0] == 1:
                audio += len(p) - 8
            else:
                faps += 1
            # The first sentence is heard while the endpoint holds back the rest.
            if not released and audio > 0 and faps > 0:
                audio_before_rest = audio
                (work / 'release').write_text('go')
                released = True
            continue
        m = json.loads(p)
        if m['type'] == 'reply':
            reply = m
        elif m['type'] == 'sentence':
            sentences.append(m)
        elif m['type'] == 'end':
            end = m
        elif m['type'] == 'error':
            check(False, f'an error: {m}')
            break
    check(reply is not None and reply['text'] == 'Oh!', f'the reply starts with the endpoint\'s first sentence ({reply})')
    check(reply is not None and reply['mood'] == 'surprise', 'with the endpoint\'s mood')
    check([s['text'] for s in sentences] == ['A streamed hello.', 'The rest came later.'],
          f'the later sentences follow in the same turn ({[s["text"] for s in sentences]})')
    check(all(s['turn'] == reply['turn'] for s in sentences), 'of the same turn')
    check(audio_before_rest > 0, 'audio and FAP frames came before the endpoint sent the rest')
    check(end is not None and end['samples'] * 2 == audio, 'the end counts every sample sent')
    log = (work / 'requests.log').read_text()
    check('"model":"fake-model"' in log.replace(' ', ''), 'the request names --model')
    check('hello there' in log, 'the request carries the line')
    c.close()
finally:
    servekit.stop(server)

# An endpoint that errs: the bot answers the same session's line.
server, port = servekit.start(toonface, env, '--responder', f'http://127.0.0.1:{api}/error')
try:
    c = wsclient.Client(port)
    c.json()
    reply, end, audio, _ = c.turn('hello')
    check(end is not None and reply['type'] == 'reply' and reply['text'] and audio > 0,
          f'an endpoint that fails: the bot answers ({reply})')
    c.close()
finally:
    servekit.stop(server)
endpoint.kill()
endpoint.wait()
shutil.rmtree(work, ignore_errors=True)
if failures:
    sys.exit(f'{len(failures)} failed')
print('serve_responder: ok')

// toonface serve's chat page: the face (live_face.js: the project's own deformation, compiled to
// WebAssembly, drawn with three.js in the cel look), an input line, subtitles and the turn history.
// It talks the serve protocol (docs/web.md) over a WebSocket: it sends a line; the server answers
// with the reply's text and mood, audio chunks (played with Web Audio, scheduled on its clock)
// and FAP frames with their times on the turn's audio timeline, which the face samples at the
// audio clock's time.
// SPDX-License-Identifier: GPL-3.0-or-later
import * as THREE from 'three';
import { celStage, frameCamera } from './cel_look.js';
import { createLiveFace } from './live_face.js';

const kFaps = 68;
const kMouth = [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 16, 17, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60];

// What the page exposes for its tests.
const api = {
  ready: false, error: null, bot: 'bot', turns: [], speaking: false, replies: 0,
  enterAt: 0, mouthMs: [], firstFapMs: [], soundMs: [], audioStarted: 0, framesDrawn: 0, fapBytes: 0, audioBytes: 0,
};
window.toonface = api;

const $ = (id) => document.getElementById(id);
const status = (text) => { $('status').textContent = text; };

// ---- the protocol --------------------------------------------------------------------------

let hello = null;  // the server's hello: fps, sample_rate, quant, limits

// A binary message: {kind, turn, first, pcm | frames: [{values: Int32Array(68), mask}]}.
// FAP frames apply to `state.q` (the turn's last quantised frame).
function decode(buffer, state) {
  const v = new DataView(buffer);
  if (buffer.byteLength < 8) throw new Error('a binary message shorter than its header');
  const kind = v.getUint8(0), turn = v.getUint16(2, true), first = v.getUint32(4, true);
  if (kind === 1) return { kind, turn, first, pcm: new Int16Array(buffer.slice(8)) };
  if (kind !== 2) throw new Error(`an unknown message kind ${kind}`);
  const count = v.getUint8(1);
  const frames = [];
  let pos = 8;
  for (let k = 0; k < count; ++k) {
    const mask = new Uint8Array(kFaps);
    const maskAt = pos;
    pos += 9;
    for (let i = 2; i < kFaps; ++i) {
      if (!((v.getUint8(maskAt + (i >> 3)) >> (i & 7)) & 1)) continue;
      let z = 0, shift = 0, b;
      do { b = v.getUint8(pos++); z += (b & 0x7f) * 2 ** shift; shift += 7; } while (b & 0x80);
      state.q[i] += (z % 2) ? -(z + 1) / 2 : z / 2;
      mask[i] = 1;
    }
    const values = new Int32Array(kFaps);
    for (let i = 2; i < kFaps; ++i) values[i] = state.q[i] * hello.quant[i];
    frames.push({ values, mask });
  }
  return { kind, turn, first, frames };
}

// ---- the page ------------------------------------------------------------------------------

const canvas = $('face');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xcfd8e3);
celStage(THREE, renderer, scene);
const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
let face = null;

// The canvas follows its box; the camera frames the face as the desktop does.
function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
      canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    frameCamera(THREE, camera, face.bounds);
    face.resize(w, h);
  }
}

function addHistory(cls, who, text, extra) {
  const p = document.createElement('p');
  p.className = cls;
  if (who) {
    const w = document.createElement('span');
    w.className = 'who';
    w.textContent = who + ':';
    p.append(w);
  }
  const said = document.createTextNode(text);
  p.append(said);
  if (extra) {
    const e = document.createElement('span');
    e.className = 'mood';
    e.textContent = extra;
    p.append(e);
  }
  $('history').append(p);
  $('history').scrollTop = $('history').scrollHeight;
  return said;  // the text, which a streamed reply's later sentences extend
}

// ---- sound and the turn's timeline -----------------------------------------------------------

let audio = null;  // the AudioContext, made on the first Enter (browsers ask for a gesture)
let turn = null;   // the turn playing: {number, start (audio clock s), frames: [...], end}
const kLead = 0.08;  // s of buffer before a turn's first sample plays

function playChunk(t, message) {
  const rate = hello.sample_rate;
  const buffer = audio.createBuffer(1, message.pcm.length, rate);
  const data = buffer.getChannelData(0);
  for (let i = 0; i < message.pcm.length; ++i) data[i] = message.pcm[i] / 32768;
  if (t.start === null) {
    t.start = audio.currentTime + kLead;
    // when its first sample reaches the speakers: the lead and the output's own latency on
    api.soundMs.push(performance.now() - api.enterAt + (kLead + (audio.outputLatency || audio.baseLatency || 0)) * 1000);
  }
  const source = audio.createBufferSource();
  source.buffer = buffer;
  source.connect(audio.destination);
  source.start(Math.max(t.start + message.first / rate, audio.currentTime));
}

function onBinary(buffer) {
  if (!turn) return;
  const m = decode(buffer, turn.state);
  if (m.turn !== turn.number) return;
  if (m.kind === 1) {
    api.audioBytes += buffer.byteLength;
    playChunk(turn, m);
  } else {
    if (!turn.frames.length) api.firstFapMs.push(performance.now() - api.enterAt);
    api.fapBytes += buffer.byteLength;
    m.frames.forEach((f, k) => {
      const t = (m.first + k) / hello.fps;
      turn.frames.push(f);
      face.pushFrame(t, f.values, f.mask);
    });
  }
}

function onText(text) {
  const m = JSON.parse(text);
  if (m.type === 'hello') {
    hello = m;
    api.bot = m.bot;
    $('line').maxLength = m.limits.line_bytes;
    return;
  }
  if (m.type === 'reply') {
    turn = { number: m.turn, start: null, frames: [], end: null, state: { q: new Int32Array(kFaps) },
             text: m.text, moved: false };
    face.clearTrack();  // a new timeline: the turn's audio
    turn.said = addHistory('bot', api.bot, m.text, m.mood ? `(${m.mood})` : '');
    $('subtitle').textContent = m.text;
    api.speaking = true;
    api.replies++;
    api.turns.push({ you: m.you, text: m.text, mood: m.mood });
  } else if (m.type === 'sentence') {
    // A streamed reply's next sentence (serve --responder): the subtitle and the history grow.
    if (turn && turn.number === m.turn) {
      turn.text += ' ' + m.text;
      $('subtitle').textContent = turn.text;
      if (turn.said) turn.said.textContent = turn.text;
      api.turns[api.turns.length - 1].text = turn.text;
    }
  } else if (m.type === 'end') {
    if (turn && turn.number === m.turn) turn.end = m;
    api.turns[api.turns.length - 1].end = m;
  } else if (m.type === 'error') {
    addHistory('error', '', m.message);
    console.warn(`toonface serve: ${m.message}`);
  } else if (m.type === 'notice') {
    console.info(`toonface serve: ${m.message}`);
  }
}

// ---- the loop: the face at the audio clock's time --------------------------------------------

function draw() {
  requestAnimationFrame(draw);
  resize();
  if (turn && turn.start !== null) {
    const t = audio.currentTime - turn.start;
    const last = turn.frames.length ? (turn.frames.length - 1) / hello.fps : 0;
    if (t >= 0) face.sampleAt(Math.min(t, last));
    const k = Math.min(Math.floor(Math.max(t, 0) * hello.fps), turn.frames.length - 1);
    if (!turn.moved && t >= 0 && k >= 0 && kMouth.some((f) => turn.frames[k].values[f - 1] !== 0)) {
      turn.moved = true;
      api.mouthMs.push(performance.now() - api.enterAt);
    }
    if (turn.end && t > turn.end.frames / hello.fps) {
      api.speaking = false;
      $('subtitle').textContent = '';
    }
  }
  renderer.render(scene, camera);
  api.framesDrawn++;
}

// ---- start -----------------------------------------------------------------------------------

function connect() {
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.binaryType = 'arraybuffer';
  ws.onmessage = (e) => {
    try {
      if (typeof e.data === 'string') onText(e.data);
      else onBinary(e.data);
    } catch (err) {
      api.error = String(err);
      console.error(err);
    }
  };
  ws.onopen = () => {
    status(`connected`);
    $('line').disabled = $('send').disabled = false;
    $('line').focus();
    api.ready = true;
  };
  ws.onclose = (e) => {
    status(`the server closed the conversation${e.reason ? `: ${e.reason}` : ''}; reload to start again`);
    $('line').disabled = $('send').disabled = true;
    api.ready = false;
  };
  return ws;
}

async function start() {
  face = await createLiveFace(THREE, { glbUrl: '/face.glb', moduleUrl: '/wasm/toonface_face.js' });
  scene.add(face.object3d);
  resize();
  requestAnimationFrame(draw);
  const ws = connect();
  $('say').addEventListener('submit', (e) => {
    e.preventDefault();
    const line = $('line').value.trim();
    if (!line || ws.readyState !== WebSocket.OPEN) return;
    if (!audio) audio = new AudioContext();
    audio.resume();
    api.enterAt = performance.now();
    addHistory('you', 'you', line);
    ws.send(line);
    $('line').value = '';
  });
  status('loading the face… connecting');
}

api.pixels = (r) => {
  const gl = renderer.getContext();
  const ratio = renderer.getPixelRatio();
  const x = Math.round(r.x * ratio), w = Math.round(r.width * ratio), h = Math.round(r.height * ratio);
  const y = canvas.height - Math.round(r.y * ratio) - h;
  const out = new Uint8Array(w * h * 4);
  gl.readPixels(x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return Array.from(out);
};
// Where the lips are on the canvas (CSS pixels), for the tests: their rest bounds projected.
api.mouthRect = () => {
  const box = new THREE.Box3();
  face.object3d.traverse((o) => { if (o.isMesh && /^(lip|mouth)/i.test(o.name)) box.expandByObject(o); });
  const r = canvas.getBoundingClientRect();
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const cx of [box.min.x, box.max.x]) for (const cy of [box.min.y, box.max.y]) for (const cz of [box.min.z, box.max.z]) {
    const v = new THREE.Vector3(cx, cy, cz).project(camera);
    const px = (v.x + 1) / 2 * r.width, py = (1 - v.y) / 2 * r.height;
    x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
  }
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
};
api.audioState = () => (audio ? audio.state : 'none');
api.audioTime = () => (audio && turn && turn.start !== null ? audio.currentTime - turn.start : -1);

start().catch((err) => {
  api.error = String(err && err.message ? err.message : err);
  status(`the face could not be loaded: ${api.error}`);
  console.error(err);
});

// node wasm.mjs WEB_DIR FACE.glb OTHER.glb TEXTURED.glb LINE NATIVE.json SHOT.png DESKTOP.png [BENCH.json]: the page's
// WebAssembly module (WEB_DIR: build-wasm/web) in headless Chromium (Debian's, driven by
// puppeteer-core), through live_face.js on a page served from loopback, as the chat page loads it:
// bad glb bytes come back as one-line errors; the face's vertex positions for the expression LINE
// equal the native deformation's (NATIVE.json, tests/web/deform_dump.cpp) to float tolerance; the
// FAP track samples with the animator's interpolation and holds unsent FAPs; the face is drawn in
// the cel look and the mouth moves, and the picture is the desktop renderer's (DESKTOP.png,
// `toonface shot` of the same line, 640x480) but for a few edge pixels; no console errors. Prints the module's size and its deform
// time per frame (beside the native bench's, where given). Saves a screenshot; exits 1 on the
// first failure.
// SPDX-License-Identifier: GPL-3.0-or-later
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const [webDir, facePath, otherPath, texturedPath, line, nativePath, shotPath, desktopPath, benchPath] =
  process.argv.slice(2);
const pageDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
let browser = null, server = null;
const fail = async (why) => {
  console.error(`FAIL: ${why}`);
  if (browser) await browser.close();
  if (server) server.close();
  process.exit(1);
};

// The page and what it loads, from loopback only: the module, the page's sources, three.js.
const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm',
                '.glb': 'model/gltf-binary', '.html': 'text/html' };
const roots = { '/wasm/': path.resolve(webDir), '/src/': path.join(pageDir, 'src'),
                '/three/': path.join(pageDir, 'node_modules/three') };
const page = `<!doctype html><meta charset="utf-8"><title>toonface wasm test</title><link rel="icon" href="data:,">
<script type="importmap">{"imports": {"three": "/three/build/three.module.js"}}</script>
<style>body { margin: 0 } canvas { display: block; width: 640px; height: 480px }</style>
<script type="module">
import * as THREE from 'three';
import { createLiveFace } from '/src/live_face.js';
import { celStage, frameCamera } from '/src/cel_look.js';
window.THREE = THREE;
window.createLiveFace = createLiveFace;
window.celStage = celStage;
window.frameCamera = frameCamera;
window.ready = true;
</script>`;
server = http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  let file = null;
  if (url === '/') {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(page);
    return;
  }
  if (url === '/face.glb') file = path.resolve(facePath);
  if (url === '/other.glb') file = path.resolve(otherPath);
  if (url === '/desktop.png') file = path.resolve(desktopPath);
  if (url === '/textured.glb') file = path.resolve(texturedPath);
  for (const [prefix, dir] of Object.entries(roots)) {
    if (url.startsWith(prefix)) {
      const f = path.resolve(dir, url.slice(prefix.length));
      if (f.startsWith(dir + path.sep)) file = f;
    }
  }
  if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const wasmFile = path.join(webDir, 'toonface_face.wasm'), jsFile = path.join(webDir, 'toonface_face.js');
const size = (f) => fs.statSync(f).size, gz = (f) => zlib.gzipSync(fs.readFileSync(f), { level: 9 }).length;
console.log(`module: toonface_face.wasm ${size(wasmFile)} bytes (${gz(wasmFile)} gzipped), ` +
            `toonface_face.js ${size(jsFile)} bytes (${gz(jsFile)} gzipped)`);

const errors = [];
browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const tab = await browser.newPage();
await tab.setViewport({ width: 640, height: 480 });
tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
tab.on('pageerror', (e) => errors.push(String(e)));
tab.on('requestfailed', (r) => errors.push(`request failed: ${r.url().slice(0, 80)}`));
await tab.setRequestInterception(true);
tab.on('request', (r) => {
  if (r.url().startsWith(origin + '/') || r.url().startsWith('blob:')) r.continue();
  else { errors.push(`the page asked the network for ${r.url()}`); r.abort(); }
});
await tab.goto(origin + '/', { waitUntil: 'load' });
await tab.waitForFunction(() => window.ready === true, { timeout: 30000 });

const values = line.trim().split(/\s+/).map(Number);
if (values.length !== 68 || values.some((v) => !Number.isInteger(v))) await fail(`LINE has not 68 integers: ${line}`);

// Bad bytes: the one-line error of the C++ loader, as a rejected promise; the page goes on.
const rejected = await tab.evaluate(async () => {
  const out = [];
  const glb = new Uint8Array(await (await fetch('/face.glb')).arrayBuffer());
  const tries = { junk: new TextEncoder().encode('not a face at all'), truncated: glb.slice(0, 2000),
                  empty: new Uint8Array(0) };
  for (const [what, bytes] of Object.entries(tries)) {
    try {
      await createLiveFace(THREE, { glbBytes: bytes, moduleUrl: '/wasm/toonface_face.js', name: `${what}.glb` });
      out.push([what, null]);
    } catch (e) { out.push([what, String(e.message)]); }
  }
  return out;
});
for (const [what, message] of rejected) {
  console.log(`${what} bytes: ${message}`);
  if (!message) await fail(`${what} bytes loaded as a face`);
  if (message.includes('\n') || !message.startsWith(`${what}.glb`)) await fail(`${what} bytes: not a one-line error naming the file: ${message}`);
}

// The face, deformed by the line: the module's positions against the native ones.
const result = await tab.evaluate(async (values) => {
  const face = await createLiveFace(THREE, { glbUrl: '/face.glb', moduleUrl: '/wasm/toonface_face.js' });
  window.face = face;
  face.setFaps(new Int32Array(values));
  // In the glTF object's vertex order, as the native dump writes them.
  const objectOrder = (o) => {
    const p = face.positions(o), s = face.source(o), out = new Array(p.length);
    for (let v = 0; v < s.length; ++v) for (let k = 0; k < 3; ++k) out[3 * s[v] + k] = p[3 * v + k];
    return out;
  };
  const objects = face.objectNames().map((name, o) => ({ name, positions: objectOrder(o) }));
  return { objects };
}, values);
const native = JSON.parse(fs.readFileSync(nativePath, 'utf8'));
if (result.objects.length !== native.objects.length) await fail(`${result.objects.length} objects in the page, ${native.objects.length} native`);
let worst = 0, count = 0, moved = 0;
const worstOf = [];
const rest = await tab.evaluate(async () => {
  const face = await createLiveFace(THREE, { glbUrl: '/face.glb', moduleUrl: '/wasm/toonface_face.js' });
  const out = face.objectNames().map((_, o) => {
    const p = face.positions(o), s = face.source(o), r = new Array(p.length);
    for (let v = 0; v < s.length; ++v) for (let k = 0; k < 3; ++k) r[3 * s[v] + k] = p[3 * v + k];
    return r;
  });
  face.dispose();
  return out;
});
for (let o = 0; o < native.objects.length; ++o) {
  const a = result.objects[o], b = native.objects[o];
  if (a.name !== b.name) await fail(`object ${o} is '${a.name}' in the page, '${b.name}' native`);
  if (a.positions.length !== b.positions.length) await fail(`${a.name}: ${a.positions.length / 3} vertices in the page, ${b.positions.length / 3} native`);
  let own = 0, restOff = 0;
  for (let i = 0; i < a.positions.length; ++i) {
    own = Math.max(own, Math.abs(a.positions[i] - b.positions[i]));
    restOff = Math.max(restOff, Math.abs(a.positions[i] - rest[o][i]));
    if (Math.abs(b.positions[i] - rest[o][i]) > 1e-4) ++moved;
  }
  count += a.positions.length / 3;
  worst = Math.max(worst, own);
  if (own > 1e-5) worstOf.push(`${a.name} ${own.toExponential(2)} m (moved ${restOff.toExponential(2)} m from rest in the page)`);
}
if (worstOf.length) console.log(`objects that differ: ${worstOf.join(', ')}`);
console.log(`positions: ${count} vertices in ${native.objects.length} objects, ${moved} coordinates moved by the line; ` +
            `largest difference from the native deformation ${worst.toExponential(2)} m`);
if (!(moved > 100)) await fail('the line hardly moves the face: the comparison shows nothing');
if (!(worst <= 1e-5)) await fail(`the module's positions differ from the native deformation by ${worst} m (tolerance 1e-5)`);

// The track: the animator's interpolation between timed frames, unsent FAPs held, bad times refused.
const track = await tab.evaluate((values) => {
  const face = window.face;
  const zero = new Int32Array(68);
  face.clearTrack();
  face.pushFrame(1.0, zero);
  face.pushFrame(1.04, new Int32Array(values));
  const mid = Array.from(face.sampleAt(1.02));
  const before = Array.from(face.sampleAt(0.5));
  const after = Array.from(face.sampleAt(9));
  // Only FAP 3 (open_jaw) sent: the others hold the line's values.
  const jawOnly = new Int32Array(68); jawOnly[2] = 1000;
  const mask = new Uint8Array(68); mask[2] = 1;
  face.pushFrame(1.08, jawOnly, mask);
  const held = Array.from(face.sampleAt(1.08));
  let refused = null;
  try { face.pushFrame(0.5, zero); } catch (e) { refused = e.message; }
  let nan = null;
  try { face.pushFrame(NaN, zero); } catch (e) { nan = e.message; }
  return { mid, before, after, held, refused, nan, size: face.trackSize(), end: face.trackEnd() };
}, values);
const lround = (x) => Math.sign(x) * Math.round(Math.abs(x));
for (let f = 2; f < 68; ++f) {
  if (track.mid[f] !== lround(values[f] / 2)) await fail(`track at the midpoint: FAP ${f + 1} is ${track.mid[f]}, not ${lround(values[f] / 2)}`);
  if (track.before[f] !== 0) await fail(`track before its first frame: FAP ${f + 1} is ${track.before[f]}`);
  if (track.after[f] !== values[f]) await fail(`track after its end: FAP ${f + 1} is ${track.after[f]}`);
  if (track.held[f] !== (f === 2 ? 1000 : values[f])) await fail(`an unsent FAP ${f + 1} did not hold: ${track.held[f]}`);
}
if (track.after[0] !== values[0]) await fail(`the viseme FAP after the end is ${track.after[0]}, not ${values[0]}`);
if (!track.refused || !track.nan) await fail(`a frame out of order or at NaN was taken: ${track.refused} / ${track.nan}`);
if (track.size !== 3 || track.end !== 1.08) await fail(`the track holds ${track.size} frames to ${track.end}`);
console.log(`track: midpoint, ends and held FAPs as the animator samples; refused: ${track.refused}`);

// A second face in the same module grows its memory, which detaches the first face's views: the
// first face goes on with fresh ones, and shows the same positions for the same line.
const regrown = await tab.evaluate(async (values) => {
  const before = window.face.faps;
  const other = await createLiveFace(THREE, { glbUrl: '/other.glb', moduleUrl: '/wasm/toonface_face.js' });
  // (and bytes over the page's cap, which the module copies in before it refuses them)
  let huge = null;
  try {
    await createLiveFace(THREE, { glbBytes: new Uint8Array((64 << 20) + 1), moduleUrl: '/wasm/toonface_face.js', name: 'huge.glb' });
  } catch (e) { huge = e.message; }
  const detached = before.length === 0;
  const face = window.face;
  face.setFaps(new Int32Array(values));
  const positions = face.objectNames().map((_, o) => {
    const p = face.positions(o), s = face.source(o), r = new Array(p.length);
    for (let v = 0; v < s.length; ++v) for (let k = 0; k < 3; ++k) r[3 * s[v] + k] = p[3 * v + k];
    return r;
  });
  const attributes = face.object3d.children.every((m) => m.geometry.attributes.position.array.length > 0);
  other.dispose();
  return { detached, positions, attributes, huge };
}, values);
let regrownWorst = 0;
for (let o = 0; o < native.objects.length; ++o) {
  for (let i = 0; i < native.objects[o].positions.length; ++i)
    regrownWorst = Math.max(regrownWorst, Math.abs(regrown.positions[o][i] - result.objects[o].positions[i]));
}
console.log(`a second face in the module: the first's views ${regrown.detached ? 'were detached and fetched again' : 'stayed valid'}; ` +
            `its positions differ by ${regrownWorst} m`);
if (regrownWorst !== 0 || !regrown.attributes) await fail('the first face broke when a second one loaded');
console.log(`huge bytes: ${regrown.huge}`);
if (!regrown.huge || !regrown.huge.startsWith('huge.glb: ')) await fail(`bytes over the cap: ${regrown.huge}`);

// Drawn in the cel look: the face neutral, then the line; the mouth changes.
const drawn = await tab.evaluate(async (values) => {
  const face = window.face;
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setSize(640, 480, false);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.92, 0.94, 0.97);
  celStage(THREE, renderer, scene);
  const camera = new THREE.PerspectiveCamera(30, 640 / 480, 0.01, 100);
  scene.add(face.object3d);
  frameCamera(THREE, camera, face.bounds);
  face.resize(640, 480);
  const gl = renderer.getContext();
  const read = () => {
    const px = new Uint8Array(640 * 480 * 4);
    gl.readPixels(0, 0, 640, 480, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  };
  face.setFaps(new Int32Array(68));
  renderer.render(scene, camera);
  const neutral = read();
  face.setFaps(new Int32Array(values));
  renderer.render(scene, camera);
  const open = read();
  // The desktop renderer's picture of the same face and line, against the page's (whose rows
  // readPixels gives bottom up).
  const desktop = await createImageBitmap(await (await fetch('/desktop.png')).blob());
  const c2 = document.createElement('canvas');
  c2.width = 640; c2.height = 480;
  const ctx = c2.getContext('2d');
  ctx.drawImage(desktop, 0, 0);
  const want = ctx.getImageData(0, 0, 640, 480).data;
  let unlike = 0, unlikeNeutral = 0, facePixels = 0;
  const far = (a, i, b, j) => Math.abs(a[i] - b[j]) + Math.abs(a[i + 1] - b[j + 1]) + Math.abs(a[i + 2] - b[j + 2]) > 60;
  for (let y = 0; y < 480; ++y) {
    for (let x = 0; x < 640; ++x) {
      const i = 4 * (y * 640 + x), j = 4 * ((479 - y) * 640 + x);
      const bg = Math.abs(want[i] - 235) + Math.abs(want[i + 1] - 239) + Math.abs(want[i + 2] - 247) < 6;
      if (!bg) ++facePixels;
      if (far(want, i, open, j)) ++unlike;
      if (far(want, i, neutral, j)) ++unlikeNeutral;
    }
  }
  // Where they differ, for a person to look at (TOON_DIFF): red on the desktop picture.
  const diff = ctx.getImageData(0, 0, 640, 480);
  for (let y = 0; y < 480; ++y) {
    for (let x = 0; x < 640; ++x) {
      const i = 4 * (y * 640 + x), j = 4 * ((479 - y) * 640 + x);
      if (far(want, i, open, j)) diff.data.set([255, 0, 0, 255], i);
    }
  }
  ctx.putImageData(diff, 0, 0);
  const diffUrl = c2.toDataURL('image/png');
  const colours = new Set();
  let changed = 0;
  for (let i = 0; i < open.length; i += 4) {
    colours.add((open[i] >> 3) << 10 | (open[i + 1] >> 3) << 5 | open[i + 2] >> 3);
    if (Math.abs(open[i] - neutral[i]) + Math.abs(open[i + 1] - neutral[i + 1]) + Math.abs(open[i + 2] - neutral[i + 2]) > 40) ++changed;
  }
  // The deformation's time per frame: positions alone, and with normals (what the page draws).
  const frame = new Int32Array(values), zero = new Int32Array(68);
  const time = (normals) => {
    face.setNormals(normals);
    for (let i = 0; i < 20; ++i) face.setFaps(i & 1 ? frame : zero);
    let best = Infinity;
    for (let run = 0; run < 5; ++run) {
      const t0 = performance.now();
      for (let i = 0; i < 100; ++i) face.setFaps(i & 1 ? frame : zero);
      best = Math.min(best, (performance.now() - t0) / 100);
    }
    return best;
  };
  const positionsMs = time(false), normalsMs = time(true);
  face.setFaps(frame);
  renderer.render(scene, camera);
  let vertices = 0;
  face.object3d.children.forEach((m) => { vertices += m.geometry.attributes.position.count; });
  return { colours: colours.size, changed, positionsMs, normalsMs, vertices, unlike, unlikeNeutral, face: facePixels, diffUrl };
}, values);
console.log(`drawn: ${drawn.colours} colours; the line changes ${drawn.changed} pixels from the neutral face`);
if (drawn.colours < 20) await fail(`the canvas has only ${drawn.colours} colours: no face drawn`);
if (drawn.changed < 500) await fail(`the line changes only ${drawn.changed} pixels: the drawn face does not move`);
if (process.env.TOON_DIFF) fs.writeFileSync(process.env.TOON_DIFF, Buffer.from(drawn.diffUrl.split(',')[1], 'base64'));
// The eyes differ (the page draws the glTF's iris and pupil, without the desktop's procedural
// discs and their rim: docs/render.md), and so do edges (the desktop filters with FXAA): 5 %
// of the face. The neutral face against the desktop's open mouth differs by twice that.
const unlikeShare = drawn.unlike / drawn.face, neutralShare = drawn.unlikeNeutral / drawn.face;
console.log(`against the desktop renderer's picture of the line: ${drawn.unlike} of the face's ${drawn.face} pixels differ ` +
            `(${(100 * unlikeShare).toFixed(2)} %; the page's neutral face ${(100 * neutralShare).toFixed(2)} %)`);
if (!(drawn.face > 50000)) await fail(`the desktop picture shows ${drawn.face} face pixels: not the face`);
if (!(unlikeShare < 0.08)) await fail(`the page's picture is not the desktop renderer's: ${(100 * unlikeShare).toFixed(2)} % of the face's pixels differ`);
if (!(neutralShare > 1.5 * unlikeShare)) await fail(`the page's neutral face is as near the desktop's line as its line is: the comparison shows nothing`);
const perVertex = (ms) => ms * 1e6 / drawn.vertices;
let figures = `deform in the page (${drawn.vertices} vertices, best of 5 × 100 frames): ` +
  `${drawn.positionsMs.toFixed(3)} ms a frame positions only (${perVertex(drawn.positionsMs).toFixed(2)} ns/vertex), ` +
  `${drawn.normalsMs.toFixed(3)} ms with normals (${perVertex(drawn.normalsMs).toFixed(2)} ns/vertex)`;
if (benchPath) {
  const bench = JSON.parse(fs.readFileSync(benchPath, 'utf8')).figures;
  const key = Object.keys(bench).find((k) => k.endsWith('_deform_ns_per_vertex'));
  const nkey = Object.keys(bench).find((k) => k.endsWith('_with_normals_ns_per_vertex'));
  figures += `; native bench deform: ${bench[key].toFixed(2)} and ${bench[nkey].toFixed(2)} ns/vertex: ` +
    `the page ${(perVertex(drawn.positionsMs) / bench[key]).toFixed(1)}x and ` +
    `${(perVertex(drawn.normalsMs) / bench[nkey]).toFixed(1)}x native`;
}
console.log(figures);
// A textured face: its skin red on the face's right (the picture's left), green on its left.
const texture = await tab.evaluate(async () => {
  const face = await createLiveFace(THREE, { glbUrl: '/textured.glb', moduleUrl: '/wasm/toonface_face.js' });
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setSize(160, 120, false);
  const scene = new THREE.Scene();
  celStage(THREE, renderer, scene);
  const camera = new THREE.PerspectiveCamera(30, 160 / 120, 0.01, 100);
  scene.add(face.object3d);
  frameCamera(THREE, camera, face.bounds);
  face.resize(160, 120);
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(160 * 120 * 4);
  gl.readPixels(0, 0, 160, 120, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let redLeft = 0, greenRight = 0, wrong = 0;
  for (let y = 0; y < 120; ++y) {
    for (let x = 0; x < 160; ++x) {
      const i = 4 * (y * 160 + x);
      const red = px[i] > 120 && px[i + 1] < 40 && px[i + 2] < 40;
      const green = px[i + 1] > 120 && px[i] < 40 && px[i + 2] < 40;
      if (x < 80 && red) ++redLeft;
      if (x > 80 && green) ++greenRight;
      if ((x < 80 && green) || (x > 80 && red)) ++wrong;
    }
  }
  face.dispose();
  renderer.dispose();
  return { redLeft, greenRight, wrong };
});
console.log(`textured skin: ${texture.redLeft} red pixels on the left, ${texture.greenRight} green on the right, ${texture.wrong} on the wrong side`);
if (!(texture.redLeft > 500 && texture.greenRight > 500 && texture.wrong < 20)) await fail('the skin\'s texture is not drawn where its coordinates say');

await tab.screenshot({ path: shotPath });
await tab.evaluate(() => window.face.dispose());
if (errors.length) await fail(`console errors: ${errors.join(' | ')}`);
console.log(`no console errors; screenshot ${shotPath}`);
await browser.close();
server.close();

// toonface's take player: the face (.glb, embedded) with its animation, played against the sound
// (embedded WAV) with the cel look of the desktop renderer (flat tone bands, dark outlines).
// Bundled with three.js by esbuild into one script that takes' HTML pages carry inline.
// The sound's clock drives the animation: each frame shows the animation at audio.currentTime.
// SPDX-License-Identifier: GPL-3.0-or-later
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { celLook, celStage, frameCamera, nameOf, outlineUniforms, resizeOutlines } from './cel_look.js';

// What the page exposes for its tests: state, both clocks, where the mouth is on screen.
const api = { ready: false, playing: false, plays: 0, error: null };
window.toonface = api;

function bytesOf(id) {
  const text = document.getElementById(id).textContent.trim();
  const raw = atob(text);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; ++i) out[i] = raw.charCodeAt(i);
  return out;
}

function main() {
  const take = JSON.parse(document.getElementById('toon-take').textContent);
  const stage = document.getElementById('stage');
  const button = document.getElementById('play');
  const audio = document.getElementById('toon-audio');
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  stage.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(...take.background);
  const camera = new THREE.PerspectiveCamera(30, 4 / 3, 0.01, 100);
  celStage(THREE, renderer, scene);
  const uniforms = outlineUniforms(THREE);
  let mixer = null, action = null, clip = null, face = null, lips = [];

  function resize() {
    const w = stage.clientWidth, h = stage.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    resizeOutlines(uniforms, w, h);
    if (api.frameCamera) api.frameCamera();
  }
  window.addEventListener('resize', resize);

  function frame(t) {
    if (mixer) mixer.setTime(Math.min(t, clip.duration));
    renderer.render(scene, camera);
    api.animTime = action ? action.time : 0;
  }

  // Per frame drawn while playing: the sound's clock it was drawn for and the animation's time
  // it shows, in seconds (the tests read them; the last 2000 are kept).
  api.frames = [];
  function tick() {
    if (api.playing) {
      const t = audio.currentTime;
      frame(t);
      api.frames.push([t, action ? action.time : 0, performance.now()]);
      if (api.frames.length > 2000) api.frames.shift();
      requestAnimationFrame(tick);
    }
  }

  // The lips' box on screen, in CSS pixels of the page (for the tests and for nobody else).
  api.mouthRect = () => {
    const box = new THREE.Box3();
    for (const l of lips) box.expandByObject(l);
    const r = renderer.domElement.getBoundingClientRect();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < 8; ++i) {
      const p = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                  i & 4 ? box.max.z : box.min.z).project(camera);
      x0 = Math.min(x0, p.x); x1 = Math.max(x1, p.x); y0 = Math.min(y0, p.y); y1 = Math.max(y1, p.y);
    }
    return { x: r.left + (x0 + 1) / 2 * r.width, y: r.top + (1 - y1) / 2 * r.height,
             width: (x1 - x0) / 2 * r.width, height: (y1 - y0) / 2 * r.height };
  };
  // The canvas's pixels in a rectangle of CSS pixels, RGBA rows (for the tests).
  api.pixels = (rect) => {
    const c = renderer.domElement, k = c.width / c.clientWidth;
    const g = document.createElement('canvas');
    g.width = Math.max(1, Math.round(rect.width * k));
    g.height = Math.max(1, Math.round(rect.height * k));
    const ctx = g.getContext('2d');
    const r = c.getBoundingClientRect();
    ctx.drawImage(c, (rect.x - r.left) * k, (rect.y - r.top) * k, g.width, g.height, 0, 0, g.width, g.height);
    return Array.from(ctx.getImageData(0, 0, g.width, g.height).data);
  };
  api.clocks = () => ({ audio: audio.currentTime, animation: action ? action.time : 0 });

  function play() {
    audio.currentTime = 0;
    if (action) action.reset().play();  // (a finished LoopOnce action stays paused at its end)
    const started = audio.play();
    api.playing = true;
    api.plays += 1;
    button.hidden = true;
    requestAnimationFrame(tick);
    if (started) started.catch((e) => { api.error = String(e); api.playing = false; button.hidden = false; });
  }
  button.addEventListener('click', play);
  audio.addEventListener('ended', () => {
    api.playing = false;
    frame(clip ? clip.duration : 0);
    button.textContent = '\u21bb Replay';
    button.hidden = false;
  });

  new GLTFLoader().parse(bytesOf('toon-glb').buffer, '', (gltf) => {
    face = gltf.scene;
    scene.add(face);
    celLook(THREE, face, uniforms);
    face.traverse((o) => { if (o.isMesh && /^lip\./.test(nameOf(o))) lips.push(o); });
    // Frame the face's bounds as the desktop camera does (30° field of view, from the front).
    // (from the rest positions: three.js's own bounds would stretch over every morph target)
    const box = new THREE.Box3();
    face.updateMatrixWorld(true);
    face.traverse((o) => {
      if (!o.isMesh) return;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', o.geometry.attributes.position);
      g.computeBoundingBox();
      box.union(g.boundingBox.clone().applyMatrix4(o.matrixWorld));
    });
    api.frameCamera = () => frameCamera(THREE, camera, box);
    clip = gltf.animations[0];
    mixer = new THREE.AnimationMixer(face);
    action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    api.duration = clip.duration;
    resize();
    frame(0);
    api.ready = true;
    button.disabled = false;
  }, (e) => { api.error = String(e && e.message || e); console.error('toonface: ' + api.error); });
}

main();

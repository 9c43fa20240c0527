// The live face: a toonface face drawn with three.js in the cel look (cel_look.js, the take
// player's), its vertices moved each frame by the project's own C++ deformation compiled to
// WebAssembly (engine/web/wasm, built by tools/web-build into build-wasm/web/toonface_face.{js,wasm}).
//
//   import * as THREE from 'three';
//   import { createLiveFace } from './live_face.js';
//   const face = await createLiveFace(THREE, { glbUrl: '/face.glb', moduleUrl: '/toonface_face.js' });
//   scene.add(face.object3d);
//   frameCamera(THREE, camera, face.bounds);                // (cel_look.js; celStage for the light)
//   face.pushFrame(t, faps, mask);                          // as FAP frames arrive
//   requestAnimationFrame(function draw() { face.sampleAt(audioClockSeconds); renderer.render(scene, camera); ... });
//
// createLiveFace(THREE, options) → Promise of the face; it rejects with an Error whose message is
// the one-line text of what failed (a fetch, or the face: "pip.glb: node 3: ...").
//   options.glbUrl     the face (.glb), fetched; or options.glbBytes, its bytes (ArrayBuffer or
//                      Uint8Array)
//   options.moduleUrl  the module's ES loader (toonface_face.js; its .wasm is fetched beside it).
//                      One instance per URL is shared by every face the page makes.
//   options.name       names the face in errors (default: the URL's last part, or "face.glb")
//   options.uniforms   the outline uniforms to share (cel_look.js outlineUniforms); default: its own
//
// The face:
//   object3d       a THREE.Group holding one mesh per facial object (named as the glTF node:
//                  "lip.upper"; userData.kind the object's kind), face space: metres, +Y up, +Z
//                  toward the viewer, the face's left at +X. Add it to the scene.
//   bounds         THREE.Box3 of the neutral face (frame the camera on it).
//   uniforms       the outlines' uniforms; call resize(width, height) when the canvas changes.
//   resize(w, h)   the outlines' width follows the canvas's CSS height (kOutlinePx per 480 px).
//   setFaps(values[, mask])  shows one frame now: values is an Int32Array (or array) of 68 MPEG-4
//                  FAP values in FAP order, quantised in their units (FAPU or AU); FAP 1 and 2
//                  packed as in expression lines (fap::packViseme, fap::packExpression, which
//                  the deformation does not read). mask (68 of 0/1) is kept with the frame;
//                  default all set. Deforms and updates the meshes.
//   pushFrame(t, values, mask)  appends a frame to the track at t seconds on the audio timeline
//                  (not before the last frame's t): FAPs whose mask entry is 0 hold their last
//                  value (0 before any). mask: 68 of 0/1, or omitted for every FAP sent. Throws
//                  an Error with the one-line text where refused (time out of order or not finite;
//                  more than trackCapacity frames ahead of the time last sampled).
//   sampleAt(t)    the track's frame at t seconds (the animator's interpolation: linear between
//                  the frames around t, rounded; before the first frame the first, after the last
//                  the last), deformed and shown; returns the sampled 68 values (an Int32Array
//                  view: read it before the next call). Frames before the time sampled are
//                  dropped once the track is full.
//   clearTrack()   empties the track (a new timeline); trackEnd(): the last frame's time (-1:
//                  empty); trackSize(): frames held; trackCapacity: the most it holds.
//   setNormals(on) whether each deformation also recomputes the normals (default on; the cel
//                  look's tone bands and outlines need them, a positions-only use does not).
//   faps           the module's Int32Array(68) of the values shown (a view into its memory).
//   dispose()      frees the module's face and the meshes' GPU buffers; the face is unusable after.
//
// Nothing is allocated per frame: the meshes' position and normal attributes are views into the
// module's memory, which the deformation writes and three.js uploads from.
// SPDX-License-Identifier: GPL-3.0-or-later
import { celLook, outlineUniforms, resizeOutlines } from './cel_look.js';

const modules = new Map();  // moduleUrl → Promise of the instantiated module

function loadModule(moduleUrl) {
  if (!modules.has(moduleUrl)) {
    const url = new URL(moduleUrl, document.baseURI).href;
    modules.set(moduleUrl, import(url).then((m) => m.default({
      // The .wasm beside the loader, whatever the page's own address is.
      locateFile: (file) => new URL(file, url).href,
    })));
  }
  return modules.get(moduleUrl);
}

async function fetchBytes(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

function copyMask(dst, mask) {
  if (mask === undefined || mask === null) dst.fill(1);
  else for (let i = 0; i < dst.length; ++i) dst[i] = mask[i] ? 1 : 0;
}

export async function createLiveFace(THREE, options) {
  const { glbUrl, moduleUrl } = options;
  if (!moduleUrl) throw new Error('createLiveFace: options.moduleUrl names toonface_face.js');
  const bytesPromise = options.glbBytes ? Promise.resolve(new Uint8Array(options.glbBytes))
    : fetchBytes(glbUrl);
  const [module, bytes] = await Promise.all([loadModule(moduleUrl), bytesPromise]);
  const name = options.name || (glbUrl ? String(glbUrl).split('/').pop() : 'face.glb');
  const face = new module.Face();
  const error = face.load(bytes, name);
  if (error) {
    face.delete();
    throw new Error(error);
  }

  const uniforms = options.uniforms || outlineUniforms(THREE);
  const object3d = new THREE.Group();
  object3d.name = 'toonface';
  const bounds = new THREE.Box3();
  const materials = [];
  for (let m = 0; m < face.materialCount(); ++m) {
    const c = face.materialColor(m);
    const material = new THREE.MeshBasicMaterial({ name: face.materialName(m) });
    material.color.setRGB(c[0], c[1], c[2]);  // linear, as the glTF file holds it
    const image = face.materialImage(m);
    if (image >= 0) {
      const blob = new Blob([face.imageBytes(image).slice()], { type: face.imageMime(image) || 'image/png' });
      // (an image that does not decode fails the load with its name, as on desktop)
      const bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' })
        .catch(() => { throw new Error(`${name}: image ${image} of material '${face.materialName(m)}' does not decode`); });
      const texture = new THREE.Texture(bitmap);
      texture.flipY = false;  // glTF's texture coordinates (an ImageBitmap is never flipped)
      texture.needsUpdate = true;
      material.map = texture;
    }
    materials.push(material);
  }
  const fallback = new THREE.MeshBasicMaterial({ name: 'default' });
  fallback.color.setRGB(0.8, 0.8, 0.8);

  // Per object: its geometry, whose position and normal arrays are the module's own.
  const parts = [];
  for (let o = 0; o < face.objectCount(); ++o) {
    const geometry = new THREE.BufferGeometry();
    geometry.setIndex(new THREE.BufferAttribute(face.indices(o).slice(), 1));
    const position = new THREE.BufferAttribute(face.positions(o), 3);
    const normal = new THREE.BufferAttribute(face.normals(o), 3);
    position.setUsage(THREE.DynamicDrawUsage);
    normal.setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute('position', position);
    geometry.setAttribute('normal', normal);
    const uv = face.uvs(o);
    if (uv.length) geometry.setAttribute('uv', new THREE.BufferAttribute(uv.slice(), 2));
    const sub = face.submeshes(o);
    const used = [];
    for (let s = 0; s + 2 < sub.length; s += 3) {
      geometry.addGroup(sub[s], sub[s + 1], used.length);
      used.push(sub[s + 2] >= 0 && sub[s + 2] < materials.length ? materials[sub[s + 2]] : fallback);
    }
    if (!used.length) used.push(fallback);
    geometry.computeBoundingBox();
    bounds.union(geometry.boundingBox);
    geometry.computeBoundingSphere();
    const mesh = new THREE.Mesh(geometry, used.length === 1 ? used[0] : used);
    mesh.name = face.objectName(o);
    mesh.userData.name = mesh.name;  // (what cel_look.js matches its outline rule against)
    mesh.userData.kind = face.objectKind(o);
    // The deformation moves vertices past the rest bounds: never culled on them.
    mesh.frustumCulled = false;
    object3d.add(mesh);
    parts.push({ object: o, mesh, position, normal });
  }
  celLook(THREE, object3d, uniforms);
  materials.forEach((m) => m.dispose());
  fallback.dispose();

  let faps = face.faps();
  let mask = face.mask();
  // The views go stale (length 0) if the module's memory grew: another face loaded into it.
  function views() {
    if (faps.length) return;
    faps = face.faps();
    mask = face.mask();
    for (const p of parts) {
      p.position.array = face.positions(p.object);
      p.normal.array = face.normals(p.object);
    }
  }
  function shown() {
    for (const p of parts) {
      p.position.needsUpdate = true;
      p.normal.needsUpdate = true;
    }
  }
  let disposed = false;
  const live = () => { if (disposed) throw new Error('the live face was disposed'); views(); };

  face.deform();
  return {
    object3d,
    bounds,
    uniforms,
    trackCapacity: module.trackCapacity,
    get faps() { live(); return faps; },
    resize(width, height) { resizeOutlines(uniforms, width, height); },
    setNormals(on) { live(); face.setNormals(!!on); },
    setFaps(values, frameMask) {
      live();
      if (values.length !== 68) throw new Error(`setFaps: ${values.length} values, not 68`);
      faps.set(values);
      copyMask(mask, frameMask);
      face.deform();
      shown();
    },
    pushFrame(t, values, frameMask) {
      live();
      if (values.length !== 68) throw new Error(`pushFrame: ${values.length} values, not 68`);
      faps.set(values);
      copyMask(mask, frameMask);
      const refused = face.pushFrame(t);
      if (refused) throw new Error(refused);
    },
    sampleAt(t) {
      live();
      face.sampleAt(t);
      shown();
      return faps;
    },
    clearTrack() { live(); face.clearTrack(); },
    trackEnd() { live(); return face.trackEnd(); },
    trackSize() { live(); return face.trackSize(); },
    // For tests: the module's positions of object o (Float32Array view, rig vertex order), and
    // the glTF object's vertex of each (Uint32Array view).
    positions(o) { live(); return face.positions(o); },
    source(o) { live(); return face.source(o); },
    objectNames() { return parts.map((p) => p.mesh.name); },
    dispose() {
      if (disposed) return;
      disposed = true;
      object3d.traverse((x) => {
        if (!x.isMesh) return;
        x.geometry.dispose();
        (Array.isArray(x.material) ? x.material : [x.material]).forEach((m) => {
          if (m.map) m.map.dispose();
          m.dispose();
        });
      });
      face.delete();
    },
  };
}

// The cel look of the desktop renderer in three.js — flat tone bands, dark outlines, one light,
// the face framed as the desktop camera frames it — shared by the take player (player.js, bundled
// into .html takes) and the live face (live_face.js, drawn from the WebAssembly deformation).
// Every function takes the page's three.js module as its first argument, so that either page
// brings its own copy (the player bundles it; the chat page imports it).
// SPDX-License-Identifier: GPL-3.0-or-later

export const kBands = 3;        // tone bands, as the desktop renderer's default
export const kOutlinePx = 2.2;  // outline width in pixels of a 480-pixel-high picture
// Objects drawn without outlines, as on desktop (matched against the glTF node's name).
export const kNoOutline = /^(mouth\.cavity|teeth\.|tongue|lid\.)/i;

// The desktop renderer's tones as three.js's toon gradient (read at dot(n, light) × 0.5 + 0.5):
// q = min(floor(max(d, 0) × bands + 0.35) / bands, 1), the colour × mix(0.72, 1, q).
export function toonGradient(THREE, bands = kBands) {
  const n = 64;
  const data = new Uint8Array(n * 4);
  for (let i = 0; i < n; ++i) {
    const d = Math.max((i + 0.5) / n * 2 - 1, 0);
    const q = Math.min(Math.floor(d * bands + 0.35) / bands, 1);
    const v = Math.round(255 * (0.72 + 0.28 * q));
    data.set([v, v, v, 255], i * 4);
  }
  const t = new THREE.DataTexture(data, n, 1, THREE.RGBAFormat);
  t.minFilter = t.magFilter = THREE.NearestFilter;
  t.needsUpdate = true;
  return t;
}

// The uniforms the outlines share: their width in pixels and the viewport's size. resizeOutlines
// keeps them in step with the canvas.
export function outlineUniforms(THREE) {
  return { outlinePx: { value: kOutlinePx }, viewport: { value: new THREE.Vector2(640, 480) } };
}

// After the canvas changed size (CSS pixels): the outlines stay kOutlinePx of a 480-high picture.
export function resizeOutlines(uniforms, width, height) {
  uniforms.viewport.value.set(width, height);
  uniforms.outlinePx.value = kOutlinePx * height / 480;
}

// The outline pass: back faces pushed out along the normal as it appears on screen, a constant
// number of pixels wide, drawn dark; morph targets apply as on the mesh itself.
export function outlineMaterial(THREE, uniforms) {
  const m = new THREE.MeshBasicMaterial({ color: 0x1c1c24, side: THREE.BackSide });
  m.onBeforeCompile = (shader) => {
    shader.uniforms.outlinePx = uniforms.outlinePx;
    shader.uniforms.viewport = uniforms.viewport;
    shader.vertexShader = 'uniform float outlinePx;\nuniform vec2 viewport;\n' +
      shader.vertexShader.replace('#include <project_vertex>', `#include <project_vertex>
      {
        vec4 toonN = projectionMatrix * modelViewMatrix * vec4(transformed + normal * 0.01, 1.0);
        vec2 toonDir = toonN.xy / toonN.w - gl_Position.xy / gl_Position.w;
        float toonLen = length(toonDir);
        if (toonLen > 1e-9) gl_Position.xy += toonDir / toonLen * (2.0 * outlinePx / viewport) * gl_Position.w;
      }`);
  };
  return m;
}

// Eyeballs, which get the desktop's catch-light (matched against the node's name or, for the live
// face, its object's kind).
export const kEyeball = /^eye\.(L|R)$/i;

// The desktop renderer's catch-light on a toon material: white, hard-edged, where the half-way
// vector of the light and the camera meets the normal (its GLOSS: smoothstep at 0.985 over a
// pixel).
export function catchLight(material) {
  material.onBeforeCompile = (shader) => {
    shader.fragmentShader = shader.fragmentShader.replace('#include <opaque_fragment>', `#include <opaque_fragment>
      #if NUM_DIR_LIGHTS > 0
      {
        vec3 toonHalf = normalize(directionalLights[0].direction + normalize(vViewPosition));
        float toonG = dot(normalize(normal), toonHalf);
        float toonW = max(fwidth(toonG), 1e-4);
        gl_FragColor.rgb = mix(gl_FragColor.rgb, vec3(1.0), smoothstep(0.985 - toonW, 0.985 + toonW, toonG));
      }
      #endif`);
  };
  material.customProgramCacheKey = () => 'toonface-catch-light';
  return material;
}

// A node's name as the glTF file spells it (three.js drops the dots from object names); a
// primitive of a node with several is named by its node.
export function nameOf(o) {
  const own = o.userData.name || '';
  return own || (o.parent && o.parent.userData.name) || o.name;
}

// Gives every mesh under `root` the toon material (its colour and texture kept), the eyeballs
// the catch-light, and, but for the objects of kNoOutline, an outline hull on the same geometry
// (so it moves as the mesh moves).
export function celLook(THREE, root, uniforms) {
  const gradient = toonGradient(THREE);
  const meshes = [];
  root.traverse((o) => { if (o.isMesh) meshes.push(o); });
  for (const mesh of meshes) {
    const toon = (m) => {
      // A texture's bytes are colours as they are, as the desktop renderer reads them (no sRGB
      // decoding, which would darken them).
      if (m.map) m.map.colorSpace = THREE.NoColorSpace;
      return new THREE.MeshToonMaterial({ color: m.color, map: m.map || null, gradientMap: gradient, name: m.name });
    };
    mesh.material = Array.isArray(mesh.material) ? mesh.material.map(toon) : toon(mesh.material);
    if (kEyeball.test(mesh.userData.kind || nameOf(mesh))) {
      (Array.isArray(mesh.material) ? mesh.material : [mesh.material]).forEach(catchLight);
    }
    if (kNoOutline.test(nameOf(mesh))) continue;
    const hull = new THREE.Mesh(mesh.geometry, outlineMaterial(THREE, uniforms));
    hull.name = mesh.name + '.outline';
    hull.frustumCulled = mesh.frustumCulled;
    if (mesh.morphTargetInfluences) {
      hull.morphTargetInfluences = mesh.morphTargetInfluences;  // the same array: the same pose
      hull.morphTargetDictionary = mesh.morphTargetDictionary;
    }
    mesh.add(hull);
  }
}

// The scene's light and colours as the desktop renderer's: one light from above left in front,
// of intensity π (which undoes three's Lambert 1/π, so the colour × the gradient's tone is what
// shows), and the face's colours written as they are (no sRGB encoding).
export function celStage(THREE, renderer, scene) {
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  const light = new THREE.DirectionalLight(0xffffff, Math.PI);
  light.position.set(-0.35, 0.55, 1.0);
  scene.add(light);
  return light;
}

// Frames a box (the face's rest bounds, world space) as the desktop camera does: 30° field of
// view, from the front, the face's radius × 0.82 filling the height (or the width where narrower).
export function frameCamera(THREE, camera, box) {
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2;
  const fit = Math.max(1, 1 / camera.aspect);
  const distance = 0.82 * radius * fit / Math.tan(THREE.MathUtils.degToRad(15));
  camera.position.set(centre.x, centre.y, centre.z + distance);
  camera.lookAt(centre);
  camera.near = distance * 0.1;
  camera.far = distance + radius * 4;
  camera.updateProjectionMatrix();
}

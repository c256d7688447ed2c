// SPDX-License-Identifier: GPL-3.0-or-later
// 3D replay of the run (three.js).
//
// Axes convention. The simulation is NED (x north, y east, z down) with the body in FRD (x forward,
// y right, z down). three.js is right-handed with +Y up. We map a NED vector (n, e, d) to three.js as
//     (X, Y, Z) = (n, −d, e)        i.e. C = [[1,0,0],[0,0,−1],[0,1,0]], det C = +1 (a rotation),
// so altitude −z is three.js +Y, north is +X and east is +Z; seen from above, north is up and east is
// right on the screen. The vehicle's parts are built in FRD body coordinates inside one group whose
// matrix is C·R_NB(φ,θ,ψ) (ZYX Euler, body → NED) plus the position: nothing else is converted.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { locate, sample } from './data.js';

const toThree = (n, e, d) => new THREE.Vector3(n, -d, e);

/// A TT-1-like layout, used only if the run records no geometry (and no --vehicle was given).
const DEFAULT_GEOMETRY = {
  source: 'a default TT-1-like layout (the run records none: give `tiltrotor report --vehicle V.yaml`)',
  rotors: [
    { name: 'left', position_m: [0.12, -0.2, 0], spin: 'cw' },
    { name: 'right', position_m: [0.12, 0.2, 0], spin: 'ccw' },
    { name: 'back', position_m: [-0.24, 0, 0], spin: 'ccw' },
  ],
};

/// Rotor radius to draw: the model has none, so 0.3 × the smallest hub-to-hub distance (discs never overlap).
function drawnRadius(rotors) {
  let d = Infinity;
  for (let i = 0; i < rotors.length; i++)
    for (let j = i + 1; j < rotors.length; j++) {
      const a = rotors[i].position_m, b = rotors[j].position_m;
      d = Math.min(d, Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  return Number.isFinite(d) && d > 0 ? 0.3 * d : 0.1;
}

/// A cylinder from a to b (THREE.Vector3) of radius r.
function rod(a, b, r, material) {
  const len = a.distanceTo(b);
  const m = new THREE.Mesh(new THREE.CylinderGeometry(r, r, len, 10), material);
  m.position.copy(a).add(b).multiplyScalar(0.5);
  m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
  return m;
}

function textSprite(text, color) {
  const c = document.createElement('canvas');
  c.width = 128; c.height = 128;
  const g = c.getContext('2d');
  g.font = 'bold 88px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
  g.fillStyle = color; g.fillText(text, 64, 68);
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
  return s;
}

/// The vehicle in FRD body coordinates: fuselage, arms, the two front nacelles (rotated about body y
/// by δ: thrust axis n = [sin δ, 0, −cos δ], MODEL_SPEC §3) and the tail rotor, each with a
/// translucent disc and two spinning blades.
function buildVehicle(geometry) {
  const rotors = geometry.rotors;
  const R = geometry.rotor_radius_m || drawnRadius(rotors);
  const body = new THREE.Group();
  body.matrixAutoUpdate = false;
  const dark = new THREE.MeshStandardMaterial({ color: 0x39404d, roughness: 0.6, metalness: 0.2 });
  const arm = new THREE.MeshStandardMaterial({ color: 0x6b7380, roughness: 0.7 });
  const xs = rotors.map((r) => r.position_m[0]);
  const xFront = Math.max(...xs, 0.05), xBack = Math.min(...xs, -0.05);
  const len = (xFront - xBack) * 0.75, w = Math.max(0.05, R * 0.6);
  const fuselage = new THREE.Mesh(new THREE.BoxGeometry(len, w, w * 0.7), dark);
  fuselage.position.set((xFront + xBack) / 2 + len * 0.1, 0, 0);
  body.add(fuselage);
  // Nose (forward +x) in orange so the heading is obvious.
  const nose = new THREE.Mesh(new THREE.ConeGeometry(w * 0.45, w * 1.2, 16), new THREE.MeshStandardMaterial({ color: 0xff8c1a }));
  nose.rotation.z = -Math.PI / 2;  // cone axis +y → +x
  nose.position.set(fuselage.position.x + len / 2 + w * 0.6, 0, 0);
  body.add(nose);
  const colors = { left: 0xd62728, right: 0x2ca02c, back: 0x1f77b4 };
  const nacelles = {};
  for (const r of rotors) {
    const p = new THREE.Vector3(...r.position_m);
    body.add(rod(new THREE.Vector3(p.x * 0.2, 0, 0), p, Math.max(0.006, R * 0.06), arm));
    const nacelle = new THREE.Group();
    nacelle.position.copy(p);
    const color = colors[r.name] ?? 0x888888;
    const motorH = R * 0.35;
    const motor = new THREE.Mesh(new THREE.CylinderGeometry(R * 0.12, R * 0.12, motorH, 16), new THREE.MeshStandardMaterial({ color }));
    motor.rotation.x = Math.PI / 2;  // cylinder axis y → z (the thrust axis, −z is "up")
    motor.position.z = -motorH / 2;
    nacelle.add(motor);
    const disc = new THREE.Mesh(new THREE.CircleGeometry(R, 48), new THREE.MeshBasicMaterial({
      color, transparent: true, opacity: 0.22, side: THREE.DoubleSide, depthWrite: false }));
    disc.position.z = -motorH;
    nacelle.add(disc);
    const ring = new THREE.Mesh(new THREE.RingGeometry(R * 0.97, R, 48), new THREE.MeshBasicMaterial({ color, side: THREE.DoubleSide }));
    ring.position.z = -motorH;
    nacelle.add(ring);
    const blades = new THREE.Group();
    blades.position.z = -motorH * 1.05;
    const bladeMat = new THREE.MeshStandardMaterial({ color: 0x22262e });
    blades.add(new THREE.Mesh(new THREE.BoxGeometry(2 * R * 0.95, R * 0.13, R * 0.03), bladeMat));
    nacelle.add(blades);
    body.add(nacelle);
    // Spin sense: the rotor turns as σ ω n with n up (−z); spin 'ccw' (σ = +1) is CCW seen from above.
    nacelles[r.name] = { nacelle, blades, sigma: r.spin === 'cw' ? -1 : 1, phase: Math.random() * Math.PI };
  }
  const wing = geometry.wing ? buildWing(geometry.wing, w) : null;
  if (wing) body.add(wing.group);
  const span = Math.max(...rotors.map((r) => Math.hypot(r.position_m[0], r.position_m[1]) + R), wing ? wing.halfSpan : 0);
  return { body, nacelles, wing, radius: R, span };
}

/// The wing (VTOL_SPEC §3) in FRD body coordinates: a rectangular planform of span b and chord c = S/b
/// (the geometry records no sweep or taper) with its quarter chord at the aerodynamic reference point
/// r_ac, and the two elevons along the outer trailing edge, each a Group hinged about the body y axis:
/// rotation.y = η puts the trailing edge down (+z) for η > 0, as the model's sign convention.
function buildWing(g, fuselageWidth) {
  const b = g.span_m, c = g.chord_m || g.area_m2 / g.span_m;
  const ac = g.aerodynamic_center_m || [0, 0, 0];
  const group = new THREE.Group();
  const thick = Math.max(0.004, 0.05 * c);
  const ce = 0.25 * c;                       // elevon chord (drawn: the model has only their derivatives)
  const yIn = Math.min(0.45 * b / 2, Math.max(fuselageWidth, 0.15 * b / 2));  // elevons outboard of the fuselage
  const xLE = ac[0] + c / 4, xTE = ac[0] - 3 * c / 4, xHinge = xTE + ce;
  const skin = new THREE.MeshStandardMaterial({ color: 0x9ba4b1, roughness: 0.55, metalness: 0.1, side: THREE.DoubleSide });
  const main = new THREE.Mesh(new THREE.BoxGeometry(xLE - xHinge, b, thick), skin);
  main.position.set((xLE + xHinge) / 2, ac[1], ac[2]);
  group.add(main);
  const centre = new THREE.Mesh(new THREE.BoxGeometry(ce, 2 * yIn, thick), skin);
  centre.position.set(xTE + ce / 2, ac[1], ac[2]);
  group.add(centre);
  const elevons = {};
  for (const [name, side, color] of [['left', -1, 0xd62728], ['right', 1, 0x2ca02c]]) {
    const hinge = new THREE.Group();
    hinge.position.set(xHinge, ac[1] + side * (yIn + b / 2) / 2, ac[2]);
    const surface = new THREE.Mesh(new THREE.BoxGeometry(ce, b / 2 - yIn, thick * 0.8),
      new THREE.MeshStandardMaterial({ color, roughness: 0.6 }));
    surface.position.x = -ce / 2;  // behind the hinge line
    hinge.add(surface);
    group.add(hinge);
    elevons[name] = hinge;
  }
  /// How far below the hinge line (body +z, m) each elevon's trailing edge is drawn: > 0 for trailing edge down.
  const trailingEdgeDrop = () => ['left', 'right'].map((n) => {
    const h = elevons[n];
    h.updateMatrix();
    return new THREE.Vector3(-ce, 0, 0).applyMatrix4(h.matrix).z - h.position.z;
  });
  return { group, elevons, trailingEdgeDrop, halfSpan: Math.hypot(b / 2, Math.max(Math.abs(xLE), Math.abs(xTE))), span: b, chord: c };
}

/// Build the replay scene in `canvas`. Throws if WebGL is unavailable.
export function buildScene(canvas, run, status) {
  const { cols } = run;
  const t = cols.t;
  const geometry = run.geometry && run.geometry.rotors ? run.geometry : DEFAULT_GEOMETRY;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe7f1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f7a, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-3, 10, -4);
  scene.add(sun);

  // Path (NED → three.js), its extent and the ground (z_N = 0, the NED origin's level).
  const n = t.length;
  const path = new Float32Array(n * 3);
  const box = new THREE.Box3();
  for (let i = 0; i < n; i++) {
    const v = toThree(cols.x[i], cols.y[i], cols.z[i]);
    path.set([v.x, v.y, v.z], 3 * i);
    box.expandByPoint(v);
  }
  // The ground is z_N = 0. It is framed with the path when the flight is low compared with its extent;
  // a flight high above a small area gets its grid just below the path instead (the note says where).
  const pathSize = box.getSize(new THREE.Vector3());
  const horizontal = Math.max(pathSize.x, pathSize.z, 4);
  let groundY = Math.min(0, box.min.y);  // (lower than 0 only if the run went below the ground)
  const groundShown = box.min.y - groundY <= horizontal;
  if (groundShown) box.expandByPoint(new THREE.Vector3(box.min.x, groundY, box.min.z));
  else groundY = box.min.y - 0.25 * horizontal;
  const center = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const radius = Math.max(size.length() / 2, 2);
  // A winged run whose geometry records no wing (older runs, or other tools' output) is drawn without one.
  const vehicle = buildVehicle(geometry);
  const winged = !!cols.wing_Mx_B || !!cols.eta_l;
  // Draw the vehicle at up to ~2/5 of the scene's radius (its real size is < 1 m): a stated, selectable factor.
  const autoScale = [1, 2, 5, 10, 20, 50, 100].reduce((best, s) => (vehicle.span * s <= radius / 2.5 ? s : best), 1);
  vehicle.body.traverse((o) => { o.renderOrder = 10; });
  scene.add(vehicle.body);

  const gridSize = Math.max(10, Math.ceil((Math.max(size.x, size.z) + radius) / 10) * 10);
  const grid = new THREE.GridHelper(gridSize, gridSize >= 100 ? gridSize / 10 : gridSize, 0x5f6b7d, 0xaab3c0);
  grid.position.set(Math.round(center.x), groundY, Math.round(center.z));
  scene.add(grid);
  // North (+X, red) and east (+Z, green) arrows on the ground at the NED origin.
  const arrowLen = Math.max(1, gridSize / 10);
  const origin = new THREE.Vector3(path[0], groundY + 0.01, path[2]);  // below the start
  scene.add(new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), origin, arrowLen, 0xc0392b, arrowLen * 0.2, arrowLen * 0.1));
  scene.add(new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), origin, arrowLen, 0x27ae60, arrowLen * 0.2, arrowLen * 0.1));
  for (const [label, dir, c] of [['N', [1, 0, 0], '#c0392b'], ['E', [0, 0, 1], '#27ae60']]) {
    const s = textSprite(label, c);
    s.position.set(origin.x + dir[0] * arrowLen * 1.25, groundY + 0.05, origin.z + dir[2] * arrowLen * 1.25);
    s.scale.setScalar(arrowLen * 0.35);
    scene.add(s);
  }

  // Whole path (faint), trail flown so far (blue), ground track (grey) and the reference (dashed).
  const pathGeom = new THREE.BufferGeometry();
  pathGeom.setAttribute('position', new THREE.BufferAttribute(path, 3));
  scene.add(new THREE.Line(pathGeom, new THREE.LineBasicMaterial({ color: 0x9aa4b2, transparent: true, opacity: 0.5 })));
  const trailGeom = new THREE.BufferGeometry();
  trailGeom.setAttribute('position', new THREE.BufferAttribute(path.slice(), 3));
  // Drawn over the path and the reference (which it usually covers exactly), before the vehicle.
  const trail = new THREE.Line(trailGeom, new THREE.LineBasicMaterial({ color: 0x1f6feb, depthTest: false, depthWrite: false }));
  trail.frustumCulled = false;
  trail.renderOrder = 5;
  scene.add(trail);
  const track = new Float32Array(path);
  for (let i = 0; i < n; i++) track[3 * i + 1] = groundY + 0.005;
  const trackGeom = new THREE.BufferGeometry();
  trackGeom.setAttribute('position', new THREE.BufferAttribute(track, 3));
  scene.add(new THREE.Line(trackGeom, new THREE.LineBasicMaterial({ color: 0x7d8696 })));
  if (cols.ref_x_N && cols.ref_y_N && cols.ref_z_N) {
    const ref = new Float32Array(n * 3);
    for (let i = 0; i < n; i++) { const v = toThree(cols.ref_x_N[i], cols.ref_y_N[i], cols.ref_z_N[i]); ref.set([v.x, v.y, v.z], 3 * i); }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(ref, 3));
    const line = new THREE.Line(g, new THREE.LineDashedMaterial({ color: 0x222222, dashSize: radius / 40, gapSize: radius / 60 }));
    line.computeLineDistances();
    scene.add(line);
  }
  // The vehicle's shadow on the ground, straight below it.
  const shadow = new THREE.Mesh(new THREE.CircleGeometry(1, 32), new THREE.MeshBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.18, depthWrite: false }));
  shadow.rotation.x = -Math.PI / 2;
  scene.add(shadow);
  // A vertical drop line from the vehicle to the grid makes its height readable.
  const dropGeom = new THREE.BufferGeometry();
  dropGeom.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
  const drop = new THREE.Line(dropGeom, new THREE.LineBasicMaterial({ color: 0x5f6b7d, transparent: true, opacity: 0.6 }));
  drop.frustumCulled = false;
  scene.add(drop);

  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100000);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;
  // Start from the south-west, above (a map seen from the SW: north runs up-left, east up-right).
  // Distance: the bounding sphere fits the vertical field of view (45°) with a margin.
  camera.position.copy(center).add(new THREE.Vector3(-1.3, 0.9, -1.1).normalize().multiplyScalar(0.9 * radius / Math.sin(Math.PI / 8)));
  controls.target.copy(center);
  controls.update();

  const C = new THREE.Matrix4().set(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  const R_NB = new THREE.Matrix4();
  const euler = new THREE.Euler();
  let scale = autoScale;
  let follow = false;
  let lastPos = null;
  let frames = 0;

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
    }
  }

  /// Pose the vehicle at time `time`; `dtWall` (s of wall clock) × `speed` advances the blade spin.
  function update(time, dtSim) {
    const loc = locate(t, time);
    const s = (c) => sample(cols[c], loc);
    const p = toThree(s('x'), s('y'), s('z'));
    // R_NB = Rz(ψ) Ry(θ) Rx(φ): three.js Euler order 'ZYX' applies X first, then Y, then Z.
    euler.set(s('phi'), s('theta'), s('psi'), 'ZYX');
    R_NB.makeRotationFromEuler(euler);
    const M = new THREE.Matrix4().multiplyMatrices(C, R_NB).scale(new THREE.Vector3(scale, scale, scale));
    M.setPosition(p);
    vehicle.body.matrix.copy(M);
    vehicle.body.matrixWorldNeedsUpdate = true;
    for (const [name, k] of Object.entries(vehicle.nacelles)) {
      const delta = name === 'left' ? s('delta_l') : name === 'right' ? s('delta_r') : 0;
      k.nacelle.rotation.set(0, -delta, 0);  // n = R_y(−δ)·[0,0,−1] = [sin δ, 0, −cos δ]
      const omega = s(name === 'left' ? 'omega_l' : name === 'right' ? 'omega_r' : 'omega_b');
      // Drawn at 1/40 of the true speed (700 rad/s would alias to a standstill on screen).
      k.phase += k.sigma * (omega / 40) * dtSim;
      k.blades.rotation.z = -k.phase;  // +σ about n (−z) is −σ about +z
    }
    if (vehicle.wing) {
      vehicle.wing.elevons.left.rotation.y = cols.eta_l ? s('eta_l') : 0;
      vehicle.wing.elevons.right.rotation.y = cols.eta_r ? s('eta_r') : 0;
    }
    trailGeom.setDrawRange(0, Math.min(n, loc.i + 1 + (loc.w > 0 ? 1 : 0)));
    shadow.position.set(p.x, groundY + 0.01, p.z);
    dropGeom.attributes.position.array.set([p.x, p.y, p.z, p.x, groundY, p.z]);
    dropGeom.attributes.position.needsUpdate = true;
    shadow.scale.setScalar(vehicle.span * scale * 0.5);
    if (follow && lastPos) {
      const d = p.clone().sub(lastPos);
      camera.position.add(d);
      controls.target.add(d);
    }
    lastPos = p;
  }

  function render() {
    resize();
    controls.update();
    renderer.render(scene, camera);
    frames++;
    if (frames === 1) status.webglFirstFrame(checkNonBlank());
  }

  /// Read the frame back right after drawing it: "non-blank" = many distinct colours.
  function checkNonBlank() {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const seen = new Set();
    let sum = 0, sum2 = 0, count = 0;
    for (let i = 0; i < px.length; i += 4 * 7) {
      const l = 0.3 * px[i] + 0.59 * px[i + 1] + 0.11 * px[i + 2];
      sum += l; sum2 += l * l; count++;
      if (seen.size < 5000) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
    }
    const mean = sum / count;
    return { colors: seen.size, stddev: Math.sqrt(Math.max(0, sum2 / count - mean * mean)), width: w, height: h };
  }

  return {
    update, render, autoScale,
    setScale(s) { scale = s; },
    setFollow(f) { follow = f; },
    frames: () => frames,
    geometrySource: geometry.source || 'summary.json',
    gridNote: `${groundShown ? 'grid: the ground (z = 0)' : `grid: at altitude ${groundY.toFixed(1)} m below the path (the ground z = 0 is out of frame)`}, ` +
      `${gridSize >= 100 ? 10 : 1} m squares; arrows N (red) and E (green) below the start`,
    rotorRadius: vehicle.radius,
    /// The wing as drawn (null if none), and the elevon angles of the current frame [rad].
    wing: vehicle.wing ? { span: vehicle.wing.span, chord: vehicle.wing.chord } : null,
    wingMissing: winged && !vehicle.wing,
    elevonAngles: () => (vehicle.wing ? [vehicle.wing.elevons.left.rotation.y, vehicle.wing.elevons.right.rotation.y] : null),
    elevonTrailingEdgeDrop: () => (vehicle.wing ? vehicle.wing.trailingEdgeDrop() : null),
  };
}

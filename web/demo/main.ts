// The messypile table: drop cards, tiles and dice on a pile and watch them
// come to rest. Every change lays the whole pile out again from the 2D
// drop poses (as TabletopKit does), and the pieces animate to their new
// rest poses.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import wasmUrl from '../src/messypile.wasm?url';
import {
  Messypile,
  POKER_CARD,
  type ArrangementKind,
  type CheckResult,
  type LayoutResult,
  type Mode,
  type PileItem,
  type Vec3Tuple,
} from '../src/index.js';
import { cardBack, cardFace, cardLabel, dieFace, felt, tileFace } from './faces.js';

type Kind = 'card' | 'tile' | 'die';

interface Box {
  min: Vec3Tuple;
  max: Vec3Tuple;
}

/** One piece of equipment: its drop pose on the table and its meshes. */
interface Piece {
  key: string;
  kind: Kind;
  index: number;
  box: Box;
  x: number;
  z: number;
  yaw: number;
  faceUp: boolean;
  /** Carries the rest pose. */
  group: THREE.Group;
  /** The visible box, turned over inside the group when face down. */
  body: THREE.Mesh;
  from: { p: THREE.Vector3; q: THREE.Quaternion; flip: number } | null;
  to: { p: THREE.Vector3; q: THREE.Quaternion; flip: number } | null;
  t0: number;
}

const TILE: Box = { min: [-0.02, -0.003, -0.015], max: [0.02, 0.003, 0.015] };
const DIE: Box = { min: [-0.008, -0.008, -0.008], max: [0.008, 0.008, 0.008] };
const CARD_T = POKER_CARD.max[1] - POKER_CARD.min[1];
const DECK_AT = new THREE.Vector3(-0.3, 0, 0.16);
const ANIM_MS = 380;

// --- seeded randomness, so a session (and a test) can be replayed --------
let seed = 0x9e3779b9;
function random(): number {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}

// --- scene ------------------------------------------------------------------
const view = document.getElementById('view') as HTMLDivElement;
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color('#10251a');
const camera = new THREE.PerspectiveCamera(38, 1, 0.005, 20);
camera.position.set(0.02, 0.62, 0.55);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(-0.04, 0, 0.02);
controls.maxPolarAngle = Math.PI * 0.47;
controls.minDistance = 0.08;
controls.maxDistance = 2.5;
controls.enableDamping = true;
// Aim the camera now, not at the first frame: a click before it would cast
// its ray from the unaimed camera (seen in the browser tests: a card
// dropped 17 m away).
controls.update();
camera.updateMatrixWorld();

scene.add(new THREE.HemisphereLight('#fff8ec', '#1b3323', 1.3));
const sun = new THREE.DirectionalLight('#ffffff', 1.8);
sun.position.set(0.3, 0.9, 0.4);
sun.castShadow = true;
sun.shadow.mapSize.set(1024, 1024);
sun.shadow.camera.left = -0.6;
sun.shadow.camera.right = 0.6;
sun.shadow.camera.top = 0.6;
sun.shadow.camera.bottom = -0.6;
sun.shadow.bias = -0.0002;
scene.add(sun);

const table = new THREE.Mesh(
  new THREE.PlaneGeometry(1.6, 1.1),
  new THREE.MeshStandardMaterial({ map: felt(), roughness: 0.95 }),
);
table.rotation.x = -Math.PI / 2;
table.receiveShadow = true;
table.name = 'table';
scene.add(table);

const overlay = new THREE.Group();
scene.add(overlay);

function resize(): void {
  const w = view.clientWidth || window.innerWidth;
  const h = view.clientHeight || window.innerHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// --- pieces -------------------------------------------------------------------
const edge = new THREE.MeshStandardMaterial({ color: '#f2efe6', roughness: 0.6 });
const back = new THREE.MeshStandardMaterial({ map: cardBack(), roughness: 0.55 });
const ivory = new THREE.MeshStandardMaterial({ color: '#e9dfc4', roughness: 0.5 });
const dieMats = [1, 6, 2, 5, 3, 4].map((p) => new THREE.MeshStandardMaterial({ map: dieFace(p), roughness: 0.4 }));

function makePiece(kind: Kind, index: number): Piece {
  const card: Box = { min: [...POKER_CARD.min], max: [...POKER_CARD.max] };
  const box = kind === 'card' ? card : kind === 'tile' ? TILE : DIE;
  const size = box.max.map((v, k) => v - (box.min[k] ?? 0)) as Vec3Tuple;
  let materials: THREE.Material[];
  if (kind === 'card') {
    const face = new THREE.MeshStandardMaterial({ map: cardFace(index), roughness: 0.55 });
    materials = [edge, edge, face, back, edge, edge];
  } else if (kind === 'tile') {
    const top = new THREE.MeshStandardMaterial({ map: tileFace('ABCDEFGHIJKLMNOPRSTUW'[index % 21] ?? 'A'), roughness: 0.5 });
    materials = [ivory, ivory, top, ivory, ivory, ivory];
  } else {
    materials = dieMats;
  }
  // Own copies (textures stay shared), so a piece can glow red alone.
  const body = new THREE.Mesh(new THREE.BoxGeometry(...size), materials.map((m) => m.clone()));
  body.castShadow = true;
  body.receiveShadow = true;
  body.position.set(...(box.min.map((v, k) => (v + (box.max[k] ?? 0)) / 2) as Vec3Tuple));
  const group = new THREE.Group();
  group.add(body);
  scene.add(group);
  const key = kind === 'card' ? cardLabel(index) : `${kind}${index}`;
  const piece: Piece = { key, kind, index, box, x: 0, z: 0, yaw: 0, faceUp: kind !== 'card', group, body, from: null, to: null, t0: 0 };
  body.userData.piece = piece;
  return piece;
}

const deck: Piece[] = [];
for (let i = 51; i >= 0; i--) deck.push(makePiece('card', i)); // A♠ on top
const pile: Piece[] = [];
let tiles = 0;
let dice = 0;

function deckPose(k: number): { p: THREE.Vector3; q: THREE.Quaternion } {
  return {
    p: new THREE.Vector3(DECK_AT.x, CARD_T * (k + 0.5), DECK_AT.z),
    q: new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), 0.08),
  };
}

function placeDeck(animate: boolean): void {
  deck.forEach((c, k) => {
    const { p, q } = deckPose(k);
    c.faceUp = false;
    moveTo(c, p, q, animate);
  });
}

function moveTo(piece: Piece, p: THREE.Vector3, q: THREE.Quaternion, animate: boolean): void {
  const flip = piece.faceUp ? 0 : Math.PI;
  if (!animate) {
    piece.group.position.copy(p);
    piece.group.quaternion.copy(q);
    piece.body.rotation.z = flip;
    piece.from = piece.to = null;
    return;
  }
  piece.from = { p: piece.group.position.clone(), q: piece.group.quaternion.clone(), flip: piece.body.rotation.z };
  piece.to = { p: p.clone(), q: q.clone(), flip };
  piece.t0 = performance.now();
}

// --- the engine -------------------------------------------------------------------
const hud = document.getElementById('hud') as HTMLDivElement;
const modeSelect = document.getElementById('mode') as HTMLSelectElement;
const kindSelect = document.getElementById('kind') as HTMLSelectElement;
const debugBox = document.getElementById('debug') as HTMLInputElement;

let mp: Messypile;
let mode: Mode = 'believable';
let last: LayoutResult | null = null;
let lastCheck: CheckResult | null = null;
let lastMs = 0;
let layouts = 0;
let frames = 0;

function items(): PileItem[] {
  return pile.map((p) => ({ id: p.key, x: p.x, z: p.z, yaw: p.yaw, min: p.box.min, max: p.box.max }));
}

/**
 * Lays the whole pile out again and animates every piece to its rest pose.
 * Mode believable starts from the previous layout for the pieces the two
 * piles share (`reuse`): a dropped card costs its own load, not the pile's.
 */
function relayout(): void {
  const list = items();
  const t0 = performance.now();
  last = mp.layoutPile(list, { mode, reuse: true });
  lastMs = performance.now() - t0;
  lastCheck = mp.checkPile(list, last.poses);
  layouts++;
  last.poses.forEach((pose, i) => {
    const piece = pile[i];
    if (piece === undefined) return;
    moveTo(piece, new THREE.Vector3(...pose.position), new THREE.Quaternion(...pose.quaternion), true);
  });
  drawOverlay();
  updateHud();
}

function updateHud(): void {
  const deg = (r: number): string => ((r * 180) / Math.PI).toFixed(2);
  const c = lastCheck;
  const pen = c ? c.maxPenetration * 1e6 : 0;
  const lines = [
    `mode ${mode}   items ${pile.length}   deck ${deck.length}`,
    `layout ${lastMs.toFixed(1)} ms` +
      (last?.report.mode === 'believable' ? `   rounds ${last.report.iterations}   reused ${last.report.reused}` : ''),
    `max tilt ${c ? deg(c.maxTilt) : '0.00'}°   mean ${c ? deg(c.meanTilt) : '0.00'}°`,
    `penetration ${pen.toFixed(1)} µm   floating ${c ? c.floating : 0}` +
      (last && last.report.pastFriction > 0 ? `   past friction ${last.report.pastFriction}` : '') +
      (last && last.report.unbalanced > 0 ? `   unbalanced ${last.report.unbalanced}` : '') +
      (last && last.report.unsettled > 0 ? `   unsettled ${last.report.unsettled}` : ''),
  ];
  hud.innerHTML = lines
    .map((l, k) => (k === 3 && pen > 1 ? `<span class="bad">${l}</span>` : l))
    .join('\n');
}

// --- debug overlay ----------------------------------------------------------------
const dotGeo = new THREE.SphereGeometry(1, 10, 8);
const contactMat = new THREE.MeshBasicMaterial({ color: '#ffd23f', depthTest: false, transparent: true, opacity: 0.9 });
const comMat = new THREE.MeshBasicMaterial({ color: '#ff4fd8', depthTest: false, transparent: true });
const triMat = new THREE.LineBasicMaterial({ color: '#4fd2ff', depthTest: false, transparent: true });

function clearOverlay(): void {
  for (const child of [...overlay.children]) {
    overlay.remove(child);
    if (child instanceof THREE.Line) child.geometry.dispose();
  }
}

function drawOverlay(): void {
  clearOverlay();
  // Penetrations in red (mode seed makes them on thick pieces); with the
  // debug overlay, items past friction in amber and those the layout
  // failed to rest (unbalanced) in violet.
  pile.forEach((p, i) => {
    const bad = (lastCheck?.items[i]?.penetration ?? 0) > 1e-6;
    const detail = debugBox.checked ? last?.items[i] : undefined;
    const tint = bad ? '#b00000' : detail?.unbalanced ? '#6a00a0' : detail?.pastFriction ? '#a06000' : '#000000';
    for (const m of p.body.material as THREE.MeshStandardMaterial[]) m.emissive.set(tint);
  });
  if (!debugBox.checked || last === null) return;
  const dot = (at: Vec3Tuple, r: number, mat: THREE.Material): void => {
    const m = new THREE.Mesh(dotGeo, mat);
    m.position.set(...at);
    m.scale.setScalar(r);
    m.renderOrder = 10;
    overlay.add(m);
  };
  last.items.forEach((d, i) => {
    const pose = last?.poses[i];
    if (pose === undefined) return;
    dot([d.centerOfMass[0], pose.position[1] + 0.001, d.centerOfMass[1]], 0.0016, comMat);
    if (d.support === 'plane') {
      const pts = d.supportPoints.map((q) => new THREE.Vector3(q[0], q[1] + 0.0004, q[2]));
      const line = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(pts), triMat);
      line.renderOrder = 10;
      overlay.add(line);
      for (const q of d.supportPoints) dot(q, 0.0012, contactMat);
    }
  });
  for (const c of last.contacts) dot(c.point, 0.0007 + 0.0009 * Math.min(1, Math.sqrt(c.force / 4)), contactMat);
}
debugBox.addEventListener('change', drawOverlay);

// --- actions ----------------------------------------------------------------------------
function nextPiece(): Piece | null {
  const kind = kindSelect.value as Kind;
  if (kind === 'tile') return makePiece('tile', tiles++);
  if (kind === 'die') return makePiece('die', dice++);
  const c = deck.pop();
  return c ?? null;
}

/** Drops `piece` at table point (x, z) with a random yaw. */
function drop(piece: Piece, x: number, z: number, yaw = (random() * 2 - 1) * Math.PI): void {
  piece.x = x;
  piece.z = z;
  piece.yaw = yaw;
  piece.faceUp = piece.kind === 'card' ? true : piece.faceUp;
  // Start from where it is (the deck, or a hand above the drop point).
  if (piece.kind !== 'card') {
    piece.group.position.set(x, 0.12, z);
    piece.group.quaternion.setFromAxisAngle(new THREE.Vector3(0, 1, 0), yaw);
  }
  pile.push(piece);
  relayout();
}

function pickUp(piece: Piece): void {
  const i = pile.indexOf(piece);
  if (i < 0) return;
  pile.splice(i, 1);
  if (piece.kind === 'card') {
    deck.push(piece);
    placeDeck(true);
  } else {
    scene.remove(piece.group);
    piece.body.geometry.dispose();
  }
  relayout();
}

function flip(piece: Piece): void {
  piece.faceUp = !piece.faceUp;
  const i = pile.indexOf(piece);
  if (i >= 0) {
    const { p, q } = { p: piece.group.position.clone(), q: piece.group.quaternion.clone() };
    moveTo(piece, p, q, true);
  }
}

let dealing = false;
let dealScene: PileItem[] = [];
function deal(): void {
  if (dealing) return;
  dealing = true;
  kindSelect.value = 'card';
  // The engine's own "deal" family: cards dropped around one spot with any
  // yaw (the same 2D poses `messypile deal --count 52` writes).
  dealScene = mp.scene('deal', 52, 1 + layouts);
  let k = 0;
  const step = (): void => {
    const c = deck.pop();
    const at = dealScene[k++];
    if (c === undefined || at === undefined) {
      dealing = false;
      return;
    }
    drop(c, at.x, at.z, at.yaw);
    window.setTimeout(step, 45);
  };
  step();
}

function arrangeAll(kind: ArrangementKind): void {
  const n = pile.length;
  if (n === 0) return;
  const w = POKER_CARD.max[0] - POKER_CARD.min[0];
  const d = POKER_CARD.max[2] - POKER_CARD.min[2];
  let at: PileItem[];
  if (kind === 'spread') {
    const spacing = Math.min(0.018, 0.9 / Math.max(1, n));
    at = mp.arrange('spread', n, { x: -((n - 1) * spacing) / 2, z: 0, spacing });
  } else if (kind === 'fan') {
    at = mp.arrange('fan', n, { x: 0, z: 0.07, step: Math.min((6 * Math.PI) / 180, (1.6 * Math.PI) / Math.max(1, n)) });
  } else if (kind === 'grid') {
    const cols = Math.min(13, n);
    const rows = Math.ceil(n / cols);
    const gap = 0.006;
    at = mp.arrange('grid', n, { x: -((cols - 1) * (w + gap)) / 2, z: -((rows - 1) * (d + gap)) / 2, columns: cols, gap });
  } else {
    at = mp.arrange(kind, n, { seed: 1 + layouts });
  }
  pile.forEach((p, i) => {
    const a = at[i];
    if (a === undefined) return;
    p.x = a.x;
    p.z = a.z;
    p.yaw = a.yaw;
  });
  relayout();
}

function clearAll(): void {
  for (const p of [...pile]) {
    if (p.kind === 'card') deck.push(p);
    else {
      scene.remove(p.group);
      p.body.geometry.dispose();
    }
  }
  pile.length = 0;
  deck.sort((a, b) => b.index - a.index);
  placeDeck(true);
  relayout();
}

// --- pointer input --------------------------------------------------------------------
const ray = new THREE.Raycaster();
const ndc = new THREE.Vector2();
const tablePlane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);

function pick(ev: { clientX: number; clientY: number }): { piece: Piece | null; point: THREE.Vector3 | null } {
  const r = renderer.domElement.getBoundingClientRect();
  ndc.set(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
  camera.updateMatrixWorld();
  ray.setFromCamera(ndc, camera);
  const bodies = [...pile, ...deck].map((p) => p.body);
  const hit = ray.intersectObjects(bodies, false)[0];
  const point = new THREE.Vector3();
  const onTable = ray.ray.intersectPlane(tablePlane, point) !== null;
  return { piece: (hit?.object.userData.piece as Piece | undefined) ?? null, point: onTable ? point : null };
}

let down: { x: number; y: number; piece: Piece | null } | null = null;
let dragging: Piece | null = null;
let pendingClick: number | null = null;
let clickOk = false;

renderer.domElement.addEventListener('pointerdown', (ev) => {
  const { piece } = pick(ev);
  down = { x: ev.clientX, y: ev.clientY, piece };
  if (piece !== null && deck.includes(piece) && deck[deck.length - 1] === piece) {
    // Drag the top card off the deck.
    dragging = piece;
    controls.enabled = false;
    renderer.domElement.setPointerCapture(ev.pointerId);
  }
});

renderer.domElement.addEventListener('pointermove', (ev) => {
  if (dragging === null) return;
  const { point } = pick(ev);
  if (point === null) return;
  dragging.from = dragging.to = null;
  dragging.group.position.set(point.x, 0.025, point.z);
  dragging.group.quaternion.identity();
  dragging.body.rotation.z = 0;
});

renderer.domElement.addEventListener('pointerup', (ev) => {
  const start = down;
  down = null;
  clickOk = false;
  if (dragging !== null) {
    const card = dragging;
    dragging = null;
    controls.enabled = true;
    const moved = start !== null && Math.hypot(ev.clientX - start.x, ev.clientY - start.y) > 6;
    const { point } = pick(ev);
    if (moved && point !== null) {
      deck.splice(deck.indexOf(card), 1);
      drop(card, point.x, point.z);
      return;
    }
    placeDeck(true);
    clickOk = false;
    return;
  }
  // A click (not an orbit drag) is handled by the click listener below.
  clickOk = start !== null && Math.hypot(ev.clientX - start.x, ev.clientY - start.y) <= 6;
});

renderer.domElement.addEventListener('click', (ev) => {
  if (!clickOk) return;
  clickOk = false;
  const { piece, point } = pick(ev);
  if (piece !== null && pile.includes(piece)) {
    // Pick up on a single click, after a moment: a double-click flips
    // instead (ev.detail counts the clicks of a multi-click).
    if (pendingClick !== null) window.clearTimeout(pendingClick);
    pendingClick = null;
    if (ev.detail <= 1) {
      pendingClick = window.setTimeout(() => {
        pendingClick = null;
        pickUp(piece);
      }, 280);
    }
    return;
  }
  if (piece === null && point !== null) {
    const next = nextPiece();
    if (next !== null) drop(next, point.x, point.z);
  }
});

renderer.domElement.addEventListener('dblclick', (ev) => {
  const { piece } = pick(ev);
  if (pendingClick !== null) {
    window.clearTimeout(pendingClick);
    pendingClick = null;
  }
  if (piece !== null && pile.includes(piece)) flip(piece);
});

// --- buttons ------------------------------------------------------------------------------
const on = (id: string, f: () => void): void => document.getElementById(id)?.addEventListener('click', f);
on('deal', deal);
on('spread', () => arrangeAll('spread'));
on('fan', () => arrangeAll('fan'));
on('square', () => arrangeAll('squared'));
on('grid', () => arrangeAll('grid'));
on('clear', clearAll);
modeSelect.addEventListener('change', () => {
  mode = modeSelect.value as Mode;
  relayout();
});

// --- render loop --------------------------------------------------------------------------
function ease(t: number): number {
  return t < 0.5 ? 4 * t * t * t : 1 - Math.pow(-2 * t + 2, 3) / 2;
}

function animating(): number {
  return [...pile, ...deck].filter((p) => p.to !== null).length;
}

function frame(now: number): void {
  for (const p of [...pile, ...deck]) {
    if (p.from === null || p.to === null) continue;
    const t = Math.min(1, (now - p.t0) / ANIM_MS);
    const s = ease(t);
    p.group.position.lerpVectors(p.from.p, p.to.p, s);
    p.group.quaternion.slerpQuaternions(p.from.q, p.to.q, s);
    p.body.rotation.z = p.from.flip + (p.to.flip - p.from.flip) * s;
    if (t >= 1) p.from = p.to = null;
  }
  controls.update();
  renderer.render(scene, camera);
  frames++;
  requestAnimationFrame(frame);
}

// --- a handle for tests and the console ---------------------------------------------------
declare global {
  interface Window {
    messypileTable?: unknown;
  }
}

function screenPoint(i: number): { x: number; y: number } | null {
  const p = pile[i];
  if (p === undefined) return null;
  const v = new THREE.Vector3(0, p.box.max[1], 0).applyMatrix4(p.group.matrixWorld).project(camera);
  const r = renderer.domElement.getBoundingClientRect();
  return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
}

async function start(): Promise<void> {
  mp = await Messypile.load(fetch(wasmUrl));
  placeDeck(false);
  relayout();
  window.messypileTable = {
    state: () => ({
      ready: true,
      mode,
      count: pile.length,
      deck: deck.length,
      dealing,
      animating: animating(),
      layouts,
      frames,
      layoutMs: lastMs,
      check: lastCheck,
      report: last?.report ?? null,
      poses: last?.poses ?? [],
      ids: pile.map((p) => p.key),
      faceUp: pile.map((p) => p.faceUp),
    }),
    screenPoint,
    /** Where the top of the deck is on screen. */
    deckPoint: () => {
      const top = deck[deck.length - 1];
      if (top === undefined) return null;
      const v = top.group.position.clone().project(camera);
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
    },
    /** The top-most piece's index (highest rest position). */
    topIndex: () => {
      let best = -1;
      let y = -Infinity;
      (last?.poses ?? []).forEach((p, i) => {
        if (p.position[1] > y) {
          y = p.position[1];
          best = i;
        }
      });
      return best;
    },
    /** RGBA of the canvas at fractions (u, v) of its size. */
    samplePixels: (points: [number, number][]) => {
      const gl = renderer.getContext();
      const w = gl.drawingBufferWidth;
      const h = gl.drawingBufferHeight;
      return points.map(([u, v]) => {
        const px = new Uint8Array(4);
        gl.readPixels(Math.floor(u * (w - 1)), Math.floor((1 - v) * (h - 1)), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return [...px];
      });
    },
    /** Times a layout of `n` cards of the deal family, as the HUD would (ms). */
    timeLayout: (n: number, m: Mode) => {
      const list = mp.scene('deal', n, 7);
      const t0 = performance.now();
      mp.layoutPile(list, { mode: m });
      return performance.now() - t0;
    },
  };
  requestAnimationFrame(frame);
}

start().catch((e: unknown) => {
  hud.textContent = `failed to start: ${String(e)}`;
  throw e;
});

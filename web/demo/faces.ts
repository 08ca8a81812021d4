// Procedural textures: card faces (rank and suit drawn on a canvas), the
// card back, the felt, tiles and dice. No image assets are downloaded.

import * as THREE from 'three';

const RANKS = ['A', '2', '3', '4', '5', '6', '7', '8', '9', '10', 'J', 'Q', 'K'];
const SUITS = ['♠', '♥', '♦', '♣'];
const RED = '#c0182b';
const INK = '#161616';

function canvas(w: number, h: number): [HTMLCanvasElement, CanvasRenderingContext2D] {
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  const g = c.getContext('2d');
  if (g === null) throw new Error('2D canvas unavailable');
  return [c, g];
}

function texture(c: HTMLCanvasElement): THREE.CanvasTexture {
  const t = new THREE.CanvasTexture(c);
  t.colorSpace = THREE.SRGBColorSpace;
  t.anisotropy = 4;
  return t;
}

function roundRect(g: CanvasRenderingContext2D, x: number, y: number, w: number, h: number, r: number): void {
  g.beginPath();
  g.moveTo(x + r, y);
  g.arcTo(x + w, y, x + w, y + h, r);
  g.arcTo(x + w, y + h, x, y + h, r);
  g.arcTo(x, y + h, x, y, r);
  g.arcTo(x, y, x + w, y, r);
  g.closePath();
}

/** The face of card `index` (0..51: A♠ … K♣), 63 × 88 proportions. */
export function cardFace(index: number): THREE.CanvasTexture {
  const [c, g] = canvas(252, 352);
  const rank = RANKS[index % 13] ?? '?';
  const suit = SUITS[Math.floor(index / 13) % 4] ?? '?';
  const colour = suit === '♥' || suit === '♦' ? RED : INK;
  g.fillStyle = '#fbfaf5';
  g.fillRect(0, 0, 252, 352);
  g.strokeStyle = '#d6d2c4';
  g.lineWidth = 4;
  roundRect(g, 4, 4, 244, 344, 18);
  g.stroke();
  g.fillStyle = colour;
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  const corner = (): void => {
    g.font = 'bold 46px Georgia, serif';
    g.fillText(rank, 34, 40);
    g.font = '40px Georgia, serif';
    g.fillText(suit, 34, 84);
  };
  corner();
  g.save();
  g.translate(252, 352);
  g.rotate(Math.PI);
  corner();
  g.restore();
  g.font = index % 13 >= 10 ? 'bold 120px Georgia, serif' : '150px Georgia, serif';
  g.fillText(index % 13 >= 10 ? rank : suit, 126, 180);
  return texture(c);
}

/** The common back of the deck. */
export function cardBack(): THREE.CanvasTexture {
  const [c, g] = canvas(252, 352);
  g.fillStyle = '#fbfaf5';
  g.fillRect(0, 0, 252, 352);
  g.fillStyle = '#7b1d2b';
  roundRect(g, 14, 14, 224, 324, 14);
  g.fill();
  g.strokeStyle = 'rgba(255,255,255,0.35)';
  g.lineWidth = 3;
  for (let k = -352; k < 352; k += 18) {
    g.beginPath();
    g.moveTo(14 + k, 14);
    g.lineTo(14 + k + 324, 338);
    g.moveTo(238 - k, 14);
    g.lineTo(238 - k - 324, 338);
    g.stroke();
  }
  return texture(c);
}

/** Green felt with a little noise (seeded, so screenshots are stable). */
export function felt(): THREE.CanvasTexture {
  const [c, g] = canvas(256, 256);
  g.fillStyle = '#1f6b3a';
  g.fillRect(0, 0, 256, 256);
  let s = 12345;
  for (let k = 0; k < 6000; k++) {
    s = (s * 1103515245 + 12345) & 0x7fffffff;
    const x = s % 256;
    s = (s * 1103515245 + 12345) & 0x7fffffff;
    const y = s % 256;
    g.fillStyle = (s & 1) === 0 ? 'rgba(255,255,255,0.025)' : 'rgba(0,0,0,0.07)';
    g.fillRect(x, y, 1, 1);
  }
  const t = texture(c);
  t.wrapS = THREE.RepeatWrapping;
  t.wrapT = THREE.RepeatWrapping;
  t.repeat.set(8, 6);
  return t;
}

/** A die face with `pips` (1..6) pips. */
export function dieFace(pips: number): THREE.CanvasTexture {
  const [c, g] = canvas(128, 128);
  g.fillStyle = '#f4efe2';
  g.fillRect(0, 0, 128, 128);
  g.fillStyle = pips === 1 ? RED : INK;
  const at: Record<number, [number, number][]> = {
    1: [[64, 64]],
    2: [[34, 34], [94, 94]],
    3: [[30, 30], [64, 64], [98, 98]],
    4: [[34, 34], [94, 34], [34, 94], [94, 94]],
    5: [[30, 30], [98, 30], [64, 64], [30, 98], [98, 98]],
    6: [[34, 28], [94, 28], [34, 64], [94, 64], [34, 100], [94, 100]],
  };
  for (const [x, y] of at[pips] ?? []) {
    g.beginPath();
    g.arc(x, y, pips === 1 ? 16 : 11, 0, Math.PI * 2);
    g.fill();
  }
  return texture(c);
}

/** A tile's top: an ivory face with a letter. */
export function tileFace(letter: string): THREE.CanvasTexture {
  const [c, g] = canvas(160, 120);
  g.fillStyle = '#efe6cf';
  g.fillRect(0, 0, 160, 120);
  g.strokeStyle = '#b9a77a';
  g.lineWidth = 5;
  g.strokeRect(6, 6, 148, 108);
  g.fillStyle = '#2b4a7a';
  g.font = 'bold 72px Georgia, serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(letter, 80, 64);
  return texture(c);
}

/** The name of card `index`, e.g. "A♠". */
export function cardLabel(index: number): string {
  return `${RANKS[index % 13] ?? '?'}${SUITS[Math.floor(index / 13) % 4] ?? '?'}`;
}

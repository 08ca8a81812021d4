// messypile for the web: the engine compiled to WebAssembly, with a typed
// API that reads like three.js code.
//
//   import { init, layoutPile, applyPoses } from 'messypile';
//   await init(fetch(wasmUrl));
//   const { poses } = layoutPile(items, { mode: 'believable' });
//   applyPoses(meshes, poses);
//
// Units are metres, Y is up, the table is y = 0, yaw turns counter-clockwise
// seen from above, quaternions are [x, y, z, w] — the same conventions as
// the Rust crate (DESIGN §1) and three.js.

import {
  ABI_VERSION,
  CONTACT_STRIDE,
  DETAIL_STRIDE,
  ERROR_KINDS,
  ITEM_STRIDE,
  MEASURE_STRIDE,
  PARAMS_LEN,
  POSE_STRIDE,
  REPORT_LEN,
  SUMMARY_LEN,
  type Exports,
} from './abi.js';

export { applyPose, applyPoses, type Object3DLike } from './three.js';
export { ABI_VERSION } from './abi.js';

/** `[x, y, z]`, metres. */
export type Vec3Tuple = [number, number, number];
/** A unit quaternion `[x, y, z, w]`. */
export type QuatTuple = [number, number, number, number];

/** Which solver lays the pile out. */
export type Mode = 'seed' | 'believable';

/**
 * One piece of equipment, in placement order: where it was dropped on the
 * table (`x`, `z`, `yaw`) and its local box — `min`/`max`, or `size` for a
 * box centred on its origin.
 */
export interface PileItem {
  /** Unique within the pile; defaults to the index. No tabs or newlines. */
  id?: string;
  /** Table position of the item's local origin, metres. */
  x: number;
  /** Table position of the item's local origin, metres. */
  z: number;
  /** Turn about +Y, radians, counter-clockwise seen from above. */
  yaw: number;
  /** Local box corner, metres. */
  min?: Vec3Tuple;
  /** Local box corner, metres. */
  max?: Vec3Tuple;
  /** Box size, metres (instead of `min`/`max`, centred on the origin). */
  size?: Vec3Tuple;
  /** Mass, any positive unit; default 1. */
  mass?: number;
}

/** A rest pose. */
export interface Pose {
  /** World position of the item's local origin. */
  position: Vec3Tuple;
  /** Rotation, `[x, y, z, w]`. */
  quaternion: QuatTuple;
}

/** Options of {@link layoutPile}. */
export interface LayoutOptions {
  /** The solver; default `'believable'`. */
  mode?: Mode;
  /** Friction coefficient μ; default 0.5. */
  friction?: number;
  /** Bound on the believable solver's rounds; default 24. */
  maxIterations?: number;
  /**
   * Mode believable: start from this module's previous believable layout
   * for the items the two piles share (the longest common prefix: same id,
   * pose, size and mass), as when a card is dropped on a laid-out pile.
   * Much faster (only the new load is solved for), and the items already
   * down move only as that load moves them; deterministic given the
   * previous layout, but not bit-identical to a layout from scratch.
   * Default false. {@link LayoutReport.reused} says how many were reused.
   */
  reuse?: boolean;
}

/** What one item rests on. */
export interface ItemDetail {
  /** The centre of mass used, on the table: `[x, z]`. */
  centerOfMass: [number, number];
  /**
   * `'table'`: flat on the table (mode seed); `'plane'`: on the plane through
   * `supportPoints` (mode seed); `'contacts'`: held by its contact forces
   * (mode believable; see {@link LayoutResult.contacts}).
   */
  support: 'table' | 'plane' | 'contacts';
  /** Mode seed: the support triangle's three corners. Otherwise empty. */
  supportPoints: Vec3Tuple[];
  /**
   * Mode believable: needs more friction than μ to stand (no contact forces
   * inside the friction cones balance it): a real table would let it slide.
   */
  pastFriction: boolean;
  /**
   * Mode believable: the layout failed to rest it (no contact forces its
   * certificate found balance it, even with unlimited friction).
   */
  unbalanced: boolean;
}

/**
 * A contact force holding an item up (mode believable). The item touches
 * what the force pushes from at the poses returned: the table, or `below`
 * within 1 µm.
 */
export interface Contact {
  /** The item held. */
  item: number;
  /** The item below, or `null` for the table. */
  below: number | null;
  /** Where, world space. */
  point: Vec3Tuple;
  /** Vertical force, in units of g times the unit of the items' `mass` (1 holds up an item of mass 1). */
  force: number;
}

/** How the believable solver went (zeros in mode seed). */
export interface LayoutReport {
  mode: Mode;
  iterations: number;
  converged: boolean;
  pivots: number;
  optimal: boolean;
  maxLift: number;
  rows: number;
  maxSettle: number;
  pastFriction: number;
  /** Mode believable: items the layout failed to rest ({@link ItemDetail.unbalanced}). */
  unbalanced: number;
  /**
   * Mode believable: items its last LP held up by a trust-region bound
   * rather than by contacts — not yet at rest (0 on card piles).
   */
  unsettled: number;
  /** Items started from the previous layout ({@link LayoutOptions.reuse}). */
  reused: number;
  /**
   * Mode believable: the layout ran once more from where its exact passes
   * left the first run (they had moved an item by more than 1 µm).
   */
  restarted: boolean;
  /**
   * Mode believable: boxes that tipped over and were laid out resting on
   * another of their faces (a die on its side; the engine's `rebase`
   * module). Their poses are of the item as given, so such a box's tilt is
   * near 90° (or 180°, upside down).
   */
  rebased: number;
}

/** The result of {@link layoutPile}. */
export interface LayoutResult {
  /** One rest pose per item, in placement order. */
  poses: Pose[];
  /** One detail per item. */
  items: ItemDetail[];
  /** Every contact force (mode believable). */
  contacts: Contact[];
  /** Diagnostics. */
  report: LayoutReport;
}

/** Per-item measures of {@link checkPile}. */
export interface ItemMeasures {
  /** Deepest penetration into any other item, metres. */
  penetration: number;
  /** How far its lowest corner is below the table, metres. */
  belowTable: number;
  /** How far it could fall straight down, metres (0: resting). */
  drop: number;
  /** Angle between its up axis and +Y, radians. */
  tilt: number;
}

/** The measures of a laid-out pile (DESIGN §5). */
export interface CheckResult {
  maxPenetration: number;
  /** The pair with the deepest penetration, if any penetrates. */
  worstPair: [number, number] | null;
  belowTable: number;
  maxDrop: number;
  /** Items that could fall more than 1 µm. */
  floating: number;
  maxTilt: number;
  meanTilt: number;
  items: ItemMeasures[];
}

/** The error kinds, as the Rust crate names them. */
export type ErrorKind = (typeof ERROR_KINDS)[number] | 'not_initialised';

/**
 * Bad input. `kind` is the cause, `itemIndex`/`itemId` the item (when it is
 * about one) and `field` the field — as the Rust `Error` reports them.
 */
export class MessypileError extends Error {
  readonly kind: ErrorKind;
  readonly itemIndex: number | null;
  readonly itemId: string | null;
  readonly field: string | null;

  constructor(kind: ErrorKind, message: string, itemIndex: number | null, itemId: string | null, field: string | null) {
    super(message);
    this.name = 'MessypileError';
    this.kind = kind;
    this.itemIndex = itemIndex;
    this.itemId = itemId;
    this.field = field;
  }
}

/** Anything the module can be instantiated from. */
export type WasmSource =
  | BufferSource
  | WebAssembly.Module
  | Response
  | PromiseLike<Response>
  | URL
  | string;

/** The arrangements of {@link Messypile.arrange}. */
export type ArrangementKind = 'spread' | 'fan' | 'offset' | 'squared' | 'grid';

/** Options of {@link Messypile.arrange}; every field has a default. */
export interface ArrangeOptions {
  /** Start (spread, offset, grid), deck position (squared) or fan pivot: x. */
  x?: number;
  /** … z. */
  z?: number;
  /** Yaw of the row (spread, offset, grid, squared) or the fan's middle. */
  yaw?: number;
  /** Spread: metres between cards (default 18 mm). */
  spacing?: number;
  /** Spread: 1/radius of the arc, 1/m (default 0, straight). */
  curvature?: number;
  /** Fan: angle between cards, radians (default 8°). */
  step?: number;
  /** Fan: the pivot in the card's local frame (default near the bottom-left corner). */
  pivot?: [number, number];
  /** Offset stack: the shift per card `[dx, dz]` (default 18 mm toward +z). */
  offset?: [number, number];
  /** Grid: columns (default 13). */
  columns?: number;
  /** Grid: gap between cards, metres (default 5 mm). */
  gap?: number;
  /** The item box (default a 63 × 0.3 × 88 mm poker card). */
  box?: { min: Vec3Tuple; max: Vec3Tuple };
  /** Seed of the natural jitter. */
  seed?: number;
  /** Natural jitter (0.3 mm, 0.3°); default false (squared always has it). */
  jitter?: boolean;
}

/** Scene families of the Rust crate's generators. */
export type Family = 'deal' | 'scatter' | 'stack' | 'fan' | 'thick' | 'mixed';

const FAMILIES: readonly Family[] = ['deal', 'scatter', 'stack', 'fan', 'thick', 'mixed'];
const ARRANGEMENTS: readonly ArrangementKind[] = ['spread', 'fan', 'offset', 'squared', 'grid'];

/** A 63 × 0.3 × 88 mm poker card, centred on its origin. */
export const POKER_CARD: { readonly min: Vec3Tuple; readonly max: Vec3Tuple } = {
  min: [-0.0315, -0.00015, -0.044],
  max: [0.0315, 0.00015, 0.044],
};

const encoder = new TextEncoder();
const decoder = new TextDecoder();

function itemLabel(index: number, id: string | undefined): string {
  return id === undefined ? `item ${index}` : `item ${index} (id ${JSON.stringify(id)})`;
}

function typeName(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  return typeof v === 'object' ? 'an object' : `a ${typeof v}`;
}

function wrongType(index: number, id: string | undefined, field: string, expected: string, v: unknown): MessypileError {
  return new MessypileError(
    'wrong_type',
    `${itemLabel(index, id)}: field ${JSON.stringify(field)} should be ${expected}, found ${typeName(v)}`,
    index,
    id ?? null,
    field,
  );
}

function readVec3(item: Record<string, unknown>, field: string, index: number, id: string | undefined): Vec3Tuple {
  const v = item[field];
  if (!Array.isArray(v) || v.length !== 3) throw wrongType(index, id, field, 'an array of 3 numbers', v);
  for (let k = 0; k < 3; k++) {
    if (typeof v[k] !== 'number') throw wrongType(index, id, `${field}[${k}]`, 'a number', v[k]);
  }
  return [v[0] as number, v[1] as number, v[2] as number];
}

const ITEM_FIELDS = new Set(['id', 'x', 'z', 'yaw', 'min', 'max', 'size', 'mass']);

/** An instantiated module. Most programs use the default one ({@link init}). */
export class Messypile {
  readonly #x: Exports;

  private constructor(exports: Exports) {
    this.#x = exports;
  }

  /** Instantiates the module from bytes, a compiled module, a fetch or a URL. */
  static async load(source: WasmSource): Promise<Messypile> {
    let instance: WebAssembly.Instance;
    const src = await source;
    if (src instanceof WebAssembly.Module) {
      instance = await WebAssembly.instantiate(src, {});
    } else if (typeof src === 'string' || src instanceof URL) {
      const response = await fetch(src);
      instance = (await WebAssembly.instantiate(await response.arrayBuffer(), {})).instance;
    } else if (typeof Response !== 'undefined' && src instanceof Response) {
      instance = (await WebAssembly.instantiate(await src.arrayBuffer(), {})).instance;
    } else {
      instance = (await WebAssembly.instantiate(src as BufferSource, {})).instance;
    }
    const x = instance.exports as unknown as Exports;
    const version = x.mp_abi_version();
    if (version !== ABI_VERSION) {
      throw new Error(`messypile.wasm speaks ABI ${version}, this package ${ABI_VERSION}: rebuild the module`);
    }
    return new Messypile(x);
  }

  #f64(ptr: number, len: number): Float64Array {
    return new Float64Array(this.#x.memory.buffer, ptr, len);
  }

  #fail(code: number): MessypileError {
    const bytes = new Uint8Array(this.#x.memory.buffer, this.#x.mp_error_ptr(), this.#x.mp_error_len());
    const [kind, index, id, field, message] = decoder.decode(bytes).split('\t');
    const known = (ERROR_KINDS as readonly string[]).includes(kind ?? '');
    const i = Number(index);
    return new MessypileError(
      (known ? kind : 'invalid_value') as ErrorKind,
      message ?? `messypile error ${code}`,
      Number.isInteger(i) && i >= 0 ? i : null,
      id ? id : null,
      field ? field : null,
    );
  }

  /** Copies items into the module's buffers (shape checked here, values by the engine). */
  #store(items: readonly PileItem[]): number {
    if (!Array.isArray(items)) {
      throw new MessypileError('wrong_type', `field "items" should be an array, found ${typeName(items)}`, null, null, 'items');
    }
    const n = items.length;
    const ptr = this.#x.mp_items_buffer(n);
    if (ptr === 0) {
      throw new MessypileError('too_many_items', `field "items" has ${n} items, more than the limit`, null, null, 'items');
    }
    const ids: string[] = [];
    let anyId = false;
    const rows: number[] = new Array(n * ITEM_STRIDE);
    items.forEach((raw, i) => {
      if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) {
        throw new MessypileError('wrong_type', `item ${i}: should be an object, found ${typeName(raw)}`, i, null, 'items');
      }
      const item = raw as unknown as Record<string, unknown>;
      const id = item.id;
      if (id !== undefined && typeof id !== 'string') throw wrongType(i, undefined, 'id', 'a string', id);
      const sid = id as string | undefined;
      if (sid !== undefined && /[\t\n]/.test(sid)) {
        throw new MessypileError(
          'invalid_value',
          `${itemLabel(i, sid)}: field "id" holds a tab or newline`,
          i,
          sid,
          'id',
        );
      }
      for (const key of Object.keys(item)) {
        if (!ITEM_FIELDS.has(key)) {
          throw new MessypileError(
            'unknown_field',
            `${itemLabel(i, sid)}: field ${JSON.stringify(key)} is not a field of the format`,
            i,
            sid ?? null,
            key,
          );
        }
      }
      for (const f of ['x', 'z', 'yaw'] as const) {
        if (item[f] === undefined) {
          throw new MessypileError('missing_field', `${itemLabel(i, sid)}: field "${f}" is missing`, i, sid ?? null, f);
        }
        if (typeof item[f] !== 'number') throw wrongType(i, sid, f, 'a number', item[f]);
      }
      let min: Vec3Tuple;
      let max: Vec3Tuple;
      if (item.size !== undefined) {
        if (item.min !== undefined || item.max !== undefined) {
          throw new MessypileError(
            'conflicting_fields',
            `${itemLabel(i, sid)}: fields "size" and "${item.min !== undefined ? 'min' : 'max'}" cannot both be given`,
            i,
            sid ?? null,
            'size',
          );
        }
        const s = readVec3(item, 'size', i, sid);
        min = [-s[0] / 2, -s[1] / 2, -s[2] / 2];
        max = [s[0] / 2, s[1] / 2, s[2] / 2];
      } else {
        for (const f of ['min', 'max'] as const) {
          if (item[f] === undefined) {
            throw new MessypileError('missing_field', `${itemLabel(i, sid)}: field "${f}" is missing`, i, sid ?? null, f);
          }
        }
        min = readVec3(item, 'min', i, sid);
        max = readVec3(item, 'max', i, sid);
      }
      const mass = item.mass === undefined ? 1 : item.mass;
      if (typeof mass !== 'number') throw wrongType(i, sid, 'mass', 'a number', mass);
      const o = i * ITEM_STRIDE;
      rows[o] = item.x as number;
      rows[o + 1] = item.z as number;
      rows[o + 2] = item.yaw as number;
      rows[o + 3] = min[0];
      rows[o + 4] = min[1];
      rows[o + 5] = min[2];
      rows[o + 6] = max[0];
      rows[o + 7] = max[1];
      rows[o + 8] = max[2];
      rows[o + 9] = mass;
      if (sid !== undefined) anyId = true;
      ids.push(sid ?? String(i));
    });
    const idBytes = anyId ? encoder.encode(ids.join('\n')) : new Uint8Array(0);
    const idPtr = this.#x.mp_ids_buffer(idBytes.length);
    // Both buffers exist now; memory may have grown, so views are made last.
    new Uint8Array(this.#x.memory.buffer, idPtr, idBytes.length).set(idBytes);
    this.#f64(this.#x.mp_items_buffer(n), n * ITEM_STRIDE).set(rows);
    return n;
  }

  /**
   * Lays out a pile: items in placement order → one rest pose each.
   * @throws {MessypileError} naming the item and field of bad input.
   */
  layoutPile(items: readonly PileItem[], options: LayoutOptions = {}): LayoutResult {
    const mode = options.mode ?? 'believable';
    if (mode !== 'seed' && mode !== 'believable') {
      throw new MessypileError('invalid_value', `field "mode": ${JSON.stringify(mode)} is not a mode`, null, null, 'mode');
    }
    if (options.reuse !== undefined && typeof options.reuse !== 'boolean') {
      throw new MessypileError('invalid_value', `field "reuse": ${JSON.stringify(options.reuse)} is not a boolean`, null, null, 'reuse');
    }
    const n = this.#store(items);
    const solve = options.reuse === true ? this.#x.mp_layout_from : this.#x.mp_layout;
    const code = solve(n, mode === 'seed' ? 0 : 1, options.friction ?? 0.5, options.maxIterations ?? 24);
    if (code !== 0) throw this.#fail(code);
    const p = this.#f64(this.#x.mp_poses_ptr(), n * POSE_STRIDE);
    const poses: Pose[] = new Array(n);
    for (let i = 0; i < n; i++) {
      const o = i * POSE_STRIDE;
      poses[i] = {
        position: [p[o]!, p[o + 1]!, p[o + 2]!],
        quaternion: [p[o + 3]!, p[o + 4]!, p[o + 5]!, p[o + 6]!],
      };
    }
    const d = this.#f64(this.#x.mp_details_ptr(), n * DETAIL_STRIDE);
    const details: ItemDetail[] = new Array(n);
    for (let i = 0; i < n; i++) {
      const o = i * DETAIL_STRIDE;
      const kind = d[o + 2];
      const points: Vec3Tuple[] = [];
      if (kind === 1) {
        for (let k = 0; k < 3; k++) points.push([d[o + 4 + 3 * k]!, d[o + 5 + 3 * k]!, d[o + 6 + 3 * k]!]);
      }
      details[i] = {
        centerOfMass: [d[o]!, d[o + 1]!],
        support: kind === 1 ? 'plane' : kind === 2 ? 'contacts' : 'table',
        supportPoints: points,
        pastFriction: d[o + 3] === 1,
        unbalanced: d[o + 3] === 2,
      };
    }
    const nc = this.#x.mp_contacts_len();
    const c = this.#f64(this.#x.mp_contacts_ptr(), nc * CONTACT_STRIDE);
    const contacts: Contact[] = new Array(nc);
    for (let k = 0; k < nc; k++) {
      const o = k * CONTACT_STRIDE;
      const below = c[o + 1]!;
      contacts[k] = {
        item: c[o]!,
        below: below < 0 ? null : below,
        point: [c[o + 2]!, c[o + 3]!, c[o + 4]!],
        force: c[o + 5]!,
      };
    }
    const r = this.#f64(this.#x.mp_report_ptr(), REPORT_LEN);
    const report: LayoutReport = {
      mode: r[0] === 1 ? 'believable' : 'seed',
      iterations: r[1]!,
      converged: r[2] === 1,
      pivots: r[3]!,
      optimal: r[4] === 1,
      maxLift: r[5]!,
      rows: r[6]!,
      maxSettle: r[7]!,
      pastFriction: r[8]!,
      unsettled: r[9]!,
      reused: r[10]!,
      restarted: r[11] === 1,
      unbalanced: r[12]!,
      rebased: r[13]!,
    };
    return { poses, items: details, contacts, report };
  }

  /**
   * Measures a laid-out pile (penetration, below-table, drop, tilt), exactly
   * as `messypile check` does.
   * @throws {MessypileError} for bad items or poses.
   */
  checkPile(items: readonly PileItem[], poses: readonly Pose[]): CheckResult {
    const n = this.#store(items);
    if (!Array.isArray(poses) || poses.length !== n) {
      throw new MessypileError(
        'invalid_value',
        `field "poses": ${Array.isArray(poses) ? poses.length : typeName(poses)} poses for ${n} items`,
        null,
        null,
        'poses',
      );
    }
    const flat = new Float64Array(n * POSE_STRIDE);
    poses.forEach((p, i) => {
      const o = i * POSE_STRIDE;
      for (let k = 0; k < 3; k++) flat[o + k] = Number(p.position?.[k]);
      for (let k = 0; k < 4; k++) flat[o + 3 + k] = Number(p.quaternion?.[k]);
    });
    const ptr = this.#x.mp_poses_buffer(n);
    this.#f64(ptr, n * POSE_STRIDE).set(flat);
    const code = this.#x.mp_check(n);
    if (code !== 0) throw this.#fail(code);
    const s = this.#f64(this.#x.mp_summary_ptr(), SUMMARY_LEN);
    const m = this.#f64(this.#x.mp_measures_ptr(), n * MEASURE_STRIDE);
    const per: ItemMeasures[] = new Array(n);
    for (let i = 0; i < n; i++) {
      const o = i * MEASURE_STRIDE;
      per[i] = { penetration: m[o]!, belowTable: m[o + 1]!, drop: m[o + 2]!, tilt: m[o + 3]! };
    }
    return {
      maxPenetration: s[0]!,
      worstPair: s[1]! >= 0 ? [s[1]!, s[2]!] : null,
      belowTable: s[3]!,
      maxDrop: s[4]!,
      floating: s[5]!,
      maxTilt: s[6]!,
      meanTilt: s[7]!,
      items: per,
    };
  }

  #readItems(): PileItem[] {
    const n = this.#x.mp_items_len();
    const v = this.#f64(this.#x.mp_items_ptr(), n * ITEM_STRIDE);
    const ids = decoder.decode(new Uint8Array(this.#x.memory.buffer, this.#x.mp_ids_ptr(), this.#x.mp_ids_len())).split('\n');
    const out: PileItem[] = new Array(n);
    for (let i = 0; i < n; i++) {
      const o = i * ITEM_STRIDE;
      out[i] = {
        id: ids[i] ?? String(i),
        x: v[o]!,
        z: v[o + 1]!,
        yaw: v[o + 2]!,
        min: [v[o + 3]!, v[o + 4]!, v[o + 5]!],
        max: [v[o + 6]!, v[o + 7]!, v[o + 8]!],
        mass: v[o + 9]!,
      };
    }
    return out;
  }

  /**
   * The 2D poses of an arrangement a player makes with real cards (ribbon
   * spread, fan, solitaire column, squared deck, grid), ready for
   * {@link layoutPile}. Items are named `AS`, `2S`, … in placement order.
   */
  arrange(kind: ArrangementKind, count: number, options: ArrangeOptions = {}): PileItem[] {
    const k = ARRANGEMENTS.indexOf(kind);
    if (k < 0) {
      throw new MessypileError('invalid_value', `field "kind": ${JSON.stringify(kind)} is not an arrangement`, null, null, 'kind');
    }
    const box = options.box ?? POKER_CARD;
    const params = new Float64Array(PARAMS_LEN);
    params[0] = options.x ?? 0;
    params[1] = options.z ?? 0;
    params[2] = options.yaw ?? 0;
    switch (kind) {
      case 'spread':
        params[3] = options.spacing ?? 0.018;
        params[4] = options.curvature ?? 0;
        break;
      case 'fan': {
        params[3] = options.step ?? (8 * Math.PI) / 180;
        const pivot = options.pivot ?? [box.min[0] + 0.01, box.max[2] - 0.01];
        params[4] = pivot[0];
        params[5] = pivot[1];
        break;
      }
      case 'offset': {
        const off = options.offset ?? [0, 0.018];
        params[3] = off[0];
        params[4] = off[1];
        break;
      }
      case 'grid':
        params[3] = options.columns ?? 13;
        params[4] = options.gap ?? 0.005;
        break;
      case 'squared':
        break;
    }
    params.set([...box.min, ...box.max], 6);
    params[12] = options.seed ?? 1;
    params[13] = options.jitter ? 1 : 0;
    this.#f64(this.#x.mp_params_ptr(), PARAMS_LEN).set(params);
    const code = this.#x.mp_arrange(k, count);
    if (code !== 0) throw this.#fail(code);
    return this.#readItems();
  }

  /** A seeded scene of one of the Rust crate's families (same bits as `messypile deal`). */
  scene(family: Family, count: number, seed = 1): PileItem[] {
    const f = FAMILIES.indexOf(family);
    if (f < 0) {
      throw new MessypileError('invalid_value', `field "family": ${JSON.stringify(family)} is not a family`, null, null, 'family');
    }
    const code = this.#x.mp_scene(f, count, seed);
    if (code !== 0) throw this.#fail(code);
    return this.#readItems();
  }
}

let shared: Messypile | null = null;

/** Loads the default module; call once before the functions below. */
export async function init(source: WasmSource): Promise<Messypile> {
  shared = await Messypile.load(source);
  return shared;
}

function module(): Messypile {
  if (shared === null) {
    throw new MessypileError('not_initialised', 'messypile: call `await init(wasm)` first', null, null, null);
  }
  return shared;
}

/** {@link Messypile.layoutPile} on the default module. */
export function layoutPile(items: readonly PileItem[], options?: LayoutOptions): LayoutResult {
  return module().layoutPile(items, options);
}

/** {@link Messypile.checkPile} on the default module. */
export function checkPile(items: readonly PileItem[], poses: readonly Pose[]): CheckResult {
  return module().checkPile(items, poses);
}

/** {@link Messypile.arrange} on the default module. */
export function arrange(kind: ArrangementKind, count: number, options?: ArrangeOptions): PileItem[] {
  return module().arrange(kind, count, options);
}

/** {@link Messypile.scene} on the default module. */
export function scene(family: Family, count: number, seed?: number): PileItem[] {
  return module().scene(family, count, seed);
}

// Node tests of the wasm module through the TypeScript API (compiled to
// dist/): determinism against the native `messypile` command, the check
// measures, the arrangements, and every kind of bad input.
//
// Run after `npm run build:wasm && npm run build:lib` (scripts/test.sh does).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';
import { Messypile, MessypileError, POKER_CARD, applyPoses, init, layoutPile } from '../dist/index.js';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const wasm = readFileSync(join(here, '..', 'dist', 'messypile.wasm'));
const mp = await Messypile.load(wasm);

/** Runs the native command (built by cargo, debug profile: same bits as release). */
function native(args, input) {
  return execFileSync('cargo', ['run', '-q', '--locked', '-p', 'messypile-cli', '--', ...args], {
    cwd: root,
    input,
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
}

/** Bit-exact comparison of two numbers (Object.is also tells 0 from −0). */
function sameBits(a, b, what) {
  assert.ok(Object.is(a, b), `${what}: wasm ${a} != native ${b}`);
}

function sceneItems(scene) {
  return scene.items.map(({ id, x, z, yaw, min, max }) => ({ id, x, z, yaw, min, max }));
}

test('the module speaks the ABI this package was built for', () => {
  assert.equal(typeof mp.layoutPile, 'function');
});

test('a thick pile lists the items past friction and the unbalanced ones as the native layout does', () => {
  // Thick family, 10 items, seed 156: die 8 past friction, the four of
  // spades unbalanced (seed 10 until session 21, whose pile now stands;
  // seed 109 until session 22, whose nine of spades now stands once its
  // layout goes on past the round bound).
  const sceneJson = native(['deal', '--family', 'thick', '--count', '10', '--seed', '156']);
  const nat = JSON.parse(native(['layout'], sceneJson));
  // With their masses (cards 1.8, tiles 12, ...): the loads decide who stands.
  const items = JSON.parse(sceneJson).items;
  const out = mp.layoutPile(items);
  const ids = (flag) => out.items.flatMap((d, i) => (d[flag] ? [items[i].id] : []));
  assert.deepEqual(ids('pastFriction'), nat.report.past_friction);
  assert.deepEqual(ids('unbalanced'), nat.report.unbalanced);
  assert.ok(nat.report.past_friction.length > 0 && nat.report.unbalanced.length > 0, JSON.stringify(nat.report));
  assert.equal(out.report.pastFriction, nat.report.past_friction.length);
  assert.equal(out.report.unbalanced, nat.report.unbalanced.length);
});

test('the wasm scene generator gives the native generator\'s bits', () => {
  const nat = JSON.parse(native(['deal', '--count', '52', '--seed', '7']));
  const ours = mp.scene('deal', 52, 7);
  assert.equal(ours.length, 52);
  nat.items.forEach((it, i) => {
    assert.equal(ours[i].id, it.id);
    for (const f of ['x', 'z', 'yaw']) sameBits(ours[i][f], it[f], `item ${i} ${f}`);
  });
});

for (const mode of ['seed', 'believable']) {
  test(`a 52-card deal in mode ${mode} gives exactly the native layout's bits`, () => {
    const sceneJson = native(['deal', '--count', '52', '--seed', '7']);
    const nat = JSON.parse(native(['layout', '--mode', mode], sceneJson));
    const items = sceneItems(JSON.parse(sceneJson));
    const out = mp.layoutPile(items, { mode });
    assert.equal(out.poses.length, 52);
    assert.equal(out.report.mode, mode);
    // A dealt card pile comes to rest on contacts alone.
    assert.equal(out.report.unsettled, 0);
    // The friction lists agree with the native layout's, id for id.
    const ids = (flag) => out.items.flatMap((d, i) => (d[flag] ? [items[i].id] : []));
    assert.deepEqual(ids('pastFriction'), mode === 'seed' ? [] : nat.report.past_friction);
    assert.deepEqual(ids('unbalanced'), mode === 'seed' ? [] : nat.report.unbalanced);
    assert.equal(out.report.unbalanced, ids('unbalanced').length);
    nat.items.forEach((it, i) => {
      for (let k = 0; k < 3; k++) sameBits(out.poses[i].position[k], it.position[k], `item ${i} position[${k}]`);
      for (let k = 0; k < 4; k++) sameBits(out.poses[i].quaternion[k], it.rotation[k], `item ${i} rotation[${k}]`);
    });
    // And the check measures agree with the native check of the same layout.
    const check = mp.checkPile(items, out.poses);
    const natCheck = JSON.parse(native(['check', '--json'], JSON.stringify(nat)));
    sameBits(check.maxPenetration, natCheck.max_penetration_m, 'max penetration');
    sameBits(check.maxDrop, natCheck.max_drop_m, 'max drop');
    assert.equal(check.floating, natCheck.floating);
    assert.equal(check.items.length, 52);
  });
}

test('mode believable: no penetration, nothing floating, contacts hold every item up', () => {
  const items = mp.scene('deal', 52, 3);
  const out = mp.layoutPile(items, { mode: 'believable' });
  const check = mp.checkPile(items, out.poses);
  assert.ok(check.maxPenetration <= 1e-6, `penetration ${check.maxPenetration}`);
  assert.equal(check.floating, 0);
  assert.ok(out.contacts.length >= 52, `${out.contacts.length} contacts`);
  // Forces are in units of each item's weight: the forces on an item from
  // below sum to its own weight plus what rests on it — at least 1.
  const up = new Array(52).fill(0);
  for (const c of out.contacts) up[c.item] += c.force;
  up.forEach((f, i) => assert.ok(f >= 1 - 1e-6, `item ${i} held by ${f}`));
  assert.ok(out.items.every((d) => d.support === 'contacts'));
});

test('mode seed reports support triangles and effective centres of mass', () => {
  const items = mp.scene('deal', 10, 2);
  const out = mp.layoutPile(items, { mode: 'seed' });
  assert.equal(out.items[0].support, 'table');
  assert.ok(out.items.some((d) => d.support === 'plane' && d.supportPoints.length === 3));
  for (const d of out.items) assert.ok(d.centerOfMass.every(Number.isFinite));
});

test('arrangements: a 52-card spread gives the native command\'s bits', () => {
  // The command's spread: 15 mm spacing along +x from the origin.
  const nat = JSON.parse(native(['arrange', 'spread', '--count', '52']));
  const ours = mp.arrange('spread', 52, { spacing: 0.015 });
  nat.items.forEach((it, i) => {
    assert.equal(ours[i].id, it.id);
    for (const f of ['x', 'z', 'yaw']) sameBits(ours[i][f], it[f], `card ${i} ${f}`);
  });
  const out = mp.layoutPile(ours, { mode: 'believable' });
  const check = mp.checkPile(ours, out.poses);
  assert.ok(check.maxPenetration <= 1e-6);
  assert.equal(check.floating, 0);
  const top = Math.max(...out.poses.map((p) => p.position[1]));
  assert.ok(top < 5 * 0.0003, `a spread lies almost flat: top centre ${top} m`);
  for (const kind of ['fan', 'offset', 'squared', 'grid']) {
    const a = mp.arrange(kind, 13, { seed: 5, jitter: true });
    const b = mp.arrange(kind, 13, { seed: 5, jitter: true });
    assert.deepEqual(a, b, `${kind} is deterministic`);
    assert.equal(a.length, 13);
  }
});

test('size stands for a centred box; applyPoses sets position and quaternion', () => {
  const a = mp.layoutPile([{ x: 0, z: 0, yaw: 0, size: [0.063, 0.0003, 0.088] }]);
  const b = mp.layoutPile([{ x: 0, z: 0, yaw: 0, ...POKER_CARD }]);
  assert.deepEqual(a.poses, b.poses);
  const seen = [];
  const obj = {
    position: { set: (...v) => seen.push(['p', ...v]) },
    quaternion: { set: (...v) => seen.push(['q', ...v]) },
  };
  applyPoses([obj], a.poses);
  assert.deepEqual(seen[0], ['p', ...a.poses[0].position]);
  assert.deepEqual(seen[1], ['q', ...a.poses[0].quaternion]);
});

test('the default module: layoutPile before init raises, after init works', async () => {
  assert.throws(() => layoutPile([]), (e) => e instanceof MessypileError && e.kind === 'not_initialised');
  await init(wasm);
  assert.equal(layoutPile([]).poses.length, 0);
});

const card = (over) => ({ id: 'AS', x: 0, z: 0, yaw: 0, ...POKER_CARD, ...over });

const BAD = [
  ['non-finite x', [card({ x: NaN })], 'non_finite', 0, 'x'],
  ['infinite yaw', [card({}), card({ id: 'KH', yaw: Infinity })], 'non_finite', 1, 'yaw'],
  ['non-finite box', [card({ min: [-0.03, NaN, -0.04] })], 'non_finite', 0, 'min[1]'],
  ['inverted box', [card({ min: [0.04, -0.001, -0.04], max: [0.03, 0.001, 0.04] })], 'inverted_box', 0, 'min[0]'],
  ['zero extent', [card({ min: [-0.03, 0, -0.04], max: [0.03, 0, 0.04] })], 'zero_extent', 0, 'min[1]'],
  ['coordinate past the limit', [card({ x: 1e9 })], 'out_of_range', 0, 'x'],
  ['mass not positive', [card({ mass: 0 })], 'out_of_range', 0, 'mass'],
  ['duplicate id', [card({}), card({ x: 0.1 })], 'duplicate_id', 1, 'id'],
  ['missing field', [{ id: 'AS', x: 0, z: 0, ...POKER_CARD }], 'missing_field', 0, 'yaw'],
  ['wrong type', [card({ z: '0' })], 'wrong_type', 0, 'z'],
  ['wrong type in box', [card({ max: [0.03, 'a', 0.04] })], 'wrong_type', 0, 'max[1]'],
  ['unknown field', [card({ colour: 'red' })], 'unknown_field', 0, 'colour'],
  ['size and min', [card({ size: [0.06, 0.001, 0.09] })], 'conflicting_fields', 0, 'size'],
  ['id with a newline', [card({ id: 'A\nS' })], 'invalid_value', 0, 'id'],
  ['item not an object', [42], 'wrong_type', 0, 'items'],
];

for (const [name, items, kind, index, field] of BAD) {
  test(`bad input raises a typed error: ${name}`, () => {
    assert.throws(
      () => mp.layoutPile(items, { mode: 'believable' }),
      (e) => {
        assert.ok(e instanceof MessypileError, `${e}`);
        assert.equal(e.kind, kind, e.message);
        assert.equal(e.itemIndex, index, e.message);
        assert.equal(e.field, field, e.message);
        assert.match(e.message, new RegExp(`item ${index}`));
        return true;
      },
    );
  });
}

test('bad options and bad poses raise typed errors', () => {
  const items = [card({})];
  const fail = (f, kind, field) =>
    assert.throws(f, (e) => e instanceof MessypileError && e.kind === kind && e.field === field);
  fail(() => mp.layoutPile(items, { mode: 'physics' }), 'invalid_value', 'mode');
  fail(() => mp.layoutPile(items, { friction: -1 }), 'invalid_value', 'friction');
  fail(() => mp.layoutPile(items, { reuse: 'yes' }), 'invalid_value', 'reuse');
  fail(() => mp.layoutPile('cards'), 'wrong_type', 'items');
  fail(() => mp.checkPile(items, []), 'invalid_value', 'poses');
  fail(() => mp.checkPile(items, [{ position: [0, NaN, 0], quaternion: [0, 0, 0, 1] }]), 'non_finite', 'position[1]');
  fail(() => mp.checkPile(items, [{ position: [0, 0, 0], quaternion: [0, 0, 0, 2] }]), 'out_of_range', 'rotation');
  fail(() => mp.arrange('pyramid', 3), 'invalid_value', 'kind');
  fail(() => mp.arrange('spread', 3, { spacing: NaN }), 'invalid_value', 'params[3]');
  fail(() => mp.scene('heap', 3), 'invalid_value', 'family');
  fail(() => mp.layoutPile(new Array(100_001).fill(0).map((_, i) => card({ id: `c${i}` }))), 'too_many_items', 'items');
  // After an error the module still works.
  assert.equal(mp.layoutPile(items).poses.length, 1);
});

test('mode believable reports the items not yet at rest (thick pile, seed 1)', () => {
  // Natively `messypile deal --family thick --count 52` (seed 1) leaves 2
  // items held by trust-region bounds (12 before session 5's new-overlap
  // penalty, which rejects more of this pile's steps; 18 before session 7's
  // closing rounds, 19 with them until session 8's explicit inverse for
  // small LPs rounded this pile's path another way, 18 until session 9's
  // restoration of every candidate let this pile converge in 12 rounds,
  // 3 since a stop with held items reopens their trust regions and runs
  // the pile to its round bound, 2 since session 15's side contacts, 5
  // since session 20's feature rows in piles with thick items, 0 since
  // session 21 lets a later item lie under an earlier one, clear of it:
  // 16 rounds, converged); the module must say the same.
  const items = mp.scene('thick', 52, 1);
  const out = mp.layoutPile(items, { mode: 'believable' });
  assert.equal(out.report.unsettled, 0);
  assert.equal(out.report.iterations, 16);
  assert.equal(out.report.converged, true);
  assert.equal(out.report.restarted, false);
});

test('mode believable says when it ran once more from where its exact passes left it', () => {
  // The thick pile of 52 the report lays out as k = 33 with `--seed 5000`
  // (seed 5033 × 0x9E3779B9 + 52): its first run ends with items the
  // exact passes move; natively `BelievableReport::restarted`
  // (tests/believable.rs; the thick pile of 52 k = 3 until session 15's
  // side contacts, since which its first run suffices; k = 20 until
  // session 20's feature rows and rest alone; k = 29 until session 21;
  // the report's thick pile of 100, k = 19, until session 25's
  // side-contact manifolds).
  const items = mp.scene('thick', 52, 5033 * 0x9e3779b9 + 52);
  const out = mp.layoutPile(items, { mode: 'believable' });
  assert.equal(out.report.restarted, true);
  assert.ok(out.report.maxSettle < 1e-6 && out.report.maxLift < 1e-6);
});

test('reuse: a card dropped on a laid-out deal starts from the pile below, deterministically', () => {
  const items = mp.scene('deal', 52, 3);
  const drop = () => {
    const before = mp.layoutPile(items.slice(0, 51), { mode: 'believable' });
    assert.equal(before.report.reused, 0);
    return mp.layoutPile(items, { mode: 'believable', reuse: true });
  };
  const a = drop();
  assert.equal(a.report.reused, 51);
  assert.equal(a.report.converged, true);
  const scratch = mp.layoutPile(items, { mode: 'believable' });
  assert.equal(scratch.report.reused, 0);
  // The LP carries only the new card's load (natively 2 exchanges against
  // 61 from scratch).
  assert.ok(a.report.pivots * 4 < scratch.report.pivots, `${a.report.pivots} vs ${scratch.report.pivots} exchanges`);
  const check = mp.checkPile(items, a.poses);
  assert.ok(check.maxPenetration <= 1e-6, `penetration ${check.maxPenetration}`);
  assert.equal(check.floating, 0);
  // The same history gives the same bits.
  const b = drop();
  a.poses.forEach((p, i) => {
    for (let k = 0; k < 3; k++) sameBits(b.poses[i].position[k], p.position[k], `item ${i} position[${k}]`);
    for (let k = 0; k < 4; k++) sameBits(b.poses[i].quaternion[k], p.quaternion[k], `item ${i} quaternion[${k}]`);
  });
  // Mode seed ignores it.
  assert.equal(mp.layoutPile(items, { mode: 'seed', reuse: true }).report.reused, 0);
});

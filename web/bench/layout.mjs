// Layout time of the wasm module in Node, per family, count and mode:
// median and spread of repeated runs (the machine is noisy: compare ratios
// within one run). `npm run bench` after `npm run build:wasm && npm run build:lib`.
//   node bench/layout.mjs [--counts 10,52] [--families deal,scatter] [--runs 9]
// Mode "drop": the N-th item dropped on the laid-out N − 1 (`reuse: true`,
// the demo table's case); the N − 1 are laid out again before each run,
// untimed.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';
import { Messypile } from '../dist/index.js';

const here = dirname(fileURLToPath(import.meta.url));
const mp = await Messypile.load(readFileSync(join(here, '..', 'dist', 'messypile.wasm')));
const arg = (name, def) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : def;
};
const counts = arg('counts', '10,52').split(',').map(Number);
const families = arg('families', 'deal,scatter,stack,fan,thick,mixed').split(',');
const runs = Number(arg('runs', '9'));

console.log('| family | N | mode | median ms | min | max |');
console.log('|---|---|---|---|---|---|');
for (const family of families) {
  for (const n of counts) {
    const items = mp.scene(family, n, 1);
    for (const mode of ['seed', 'believable', 'drop']) {
      const once = () => {
        if (mode === 'drop') mp.layoutPile(items.slice(0, n - 1), { mode: 'believable' });
        const t0 = performance.now();
        mp.layoutPile(items, mode === 'drop' ? { mode: 'believable', reuse: true } : { mode });
        return performance.now() - t0;
      };
      once(); // warm-up (JIT, memory growth)
      const t = [];
      for (let k = 0; k < runs; k++) t.push(once());
      t.sort((a, b) => a - b);
      const f = (v) => v.toFixed(v < 10 ? 2 : 1);
      console.log(`| ${family} | ${n} | ${mode} | ${f(t[Math.floor(runs / 2)])} | ${f(t[0])} | ${f(t[runs - 1])} |`);
    }
  }
}

// The demo table in a real browser (Debian's chromium, WebGL on
// SwiftShader): it loads and renders, deals 52 cards, the believable pile
// has no penetration, picking a card up leaves 51, the mode switch changes
// the poses, and a phone-sized viewport works. Screenshots are saved under
// test-results/ as artifacts.

import { expect, test, type Page } from '@playwright/test';

interface TableState {
  ready: boolean;
  mode: string;
  count: number;
  deck: number;
  dealing: boolean;
  animating: number;
  layouts: number;
  layoutMs: number;
  check: { maxPenetration: number; floating: number; maxTilt: number } | null;
  poses: { position: number[]; quaternion: number[] }[];
  ids: string[];
  faceUp: boolean[];
}

async function state(page: Page): Promise<TableState> {
  return page.evaluate(() => (window as unknown as { messypileTable: { state(): TableState } }).messypileTable.state());
}

async function open(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await page.waitForFunction(() => (window as unknown as { messypileTable?: unknown }).messypileTable !== undefined);
  expect(errors).toEqual([]);
}

async function settled(page: Page): Promise<TableState> {
  await page.waitForFunction(() => {
    const s = (window as unknown as { messypileTable: { state(): TableState } }).messypileTable.state();
    return !s.dealing && s.animating === 0;
  });
  return state(page);
}

async function deal52(page: Page): Promise<TableState> {
  await page.getByRole('button', { name: 'Deal 52' }).click();
  await page.waitForFunction(
    () => (window as unknown as { messypileTable: { state(): TableState } }).messypileTable.state().count === 52,
    undefined,
    { timeout: 90_000 },
  );
  return settled(page);
}

test('the page loads and WebGL renders the felt and the deck', async ({ page }) => {
  await open(page);
  await settled(page);
  // At least two frames drawn before the canvas is read.
  await page.waitForFunction(
    () => (window as unknown as { messypileTable: { state(): { frames: number } } }).messypileTable.state().frames >= 2,
  );
  const px: number[][] = await page.evaluate(() =>
    (window as unknown as { messypileTable: { samplePixels(p: [number, number][]): number[][] } }).messypileTable.samplePixels([
      [0.5, 0.5],
      [0.15, 0.85],
      [0.85, 0.2],
    ]),
  );
  // The felt is green: G well above R and B somewhere in the view.
  expect(px.some(([r, g, b]) => g! > r! + 20 && g! > b!)).toBe(true);
  // Not a blank canvas: the samples differ.
  expect(new Set(px.map((p) => p.join(','))).size).toBeGreaterThan(1);
  await expect(page.locator('#hud')).toContainText('items 0');
});

test('Deal 52 lays out 52 cards with zero penetration; pick-up leaves 51; the mode switch changes poses', async ({
  page,
}) => {
  await open(page);
  const s = await deal52(page);
  expect(s.mode).toBe('believable');
  expect(s.count).toBe(52);
  expect(s.deck).toBe(0);
  expect(s.check).not.toBeNull();
  expect(s.check!.maxPenetration).toBeLessThanOrEqual(1e-6);
  expect(s.check!.floating).toBe(0);
  await expect(page.locator('#hud')).toContainText('items 52');
  await expect(page.locator('#hud')).toContainText('penetration 0.0 µm');
  await page.screenshot({ path: 'test-results/table-deal52-believable.png' });

  // Click the top-most card: it goes back to the deck, 51 stay and re-settle.
  const point = await page.evaluate(() => {
    const t = (window as unknown as {
      messypileTable: { topIndex(): number; screenPoint(i: number): { x: number; y: number } };
    }).messypileTable;
    return t.screenPoint(t.topIndex());
  });
  const before = s.ids;
  await page.mouse.click(point.x, point.y);
  await page.waitForFunction(
    () => (window as unknown as { messypileTable: { state(): TableState } }).messypileTable.state().count === 51,
  );
  const after = await settled(page);
  expect(after.count).toBe(51);
  expect(after.deck).toBe(1);
  expect(after.ids.every((id) => before.includes(id))).toBe(true);
  expect(after.check!.maxPenetration).toBeLessThanOrEqual(1e-6);

  // Seed on the same pile: other poses.
  await page.selectOption('#mode', 'seed');
  const seeded = await settled(page);
  expect(seeded.mode).toBe('seed');
  expect(seeded.count).toBe(51);
  const moved = seeded.poses.some((p, i) => p.position[1] !== after.poses[i]!.position[1]);
  expect(moved).toBe(true);
  await page.screenshot({ path: 'test-results/table-deal51-seed.png' });
});

test('clicking the table drops a card; double-click flips it; tiles and dice drop too', async ({ page }) => {
  await open(page);
  const box = (await page.locator('#view canvas').boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.55);
  let s = await settled(page);
  expect(s.count).toBe(1);
  expect(s.faceUp).toEqual([true]);
  const p = await page.evaluate(() =>
    (window as unknown as { messypileTable: { screenPoint(i: number): { x: number; y: number } } }).messypileTable.screenPoint(0),
  );
  // Past the browser's double-click interval since the drop's click.
  await page.waitForTimeout(600);
  await page.mouse.dblclick(p.x, p.y);
  await page.waitForTimeout(400);
  s = await settled(page);
  expect(s.count).toBe(1);
  expect(s.faceUp).toEqual([false]);
  await page.selectOption('#kind', 'tile');
  // Away from the card (a click on it would pick it up).
  await page.mouse.click(box.x + box.width * 0.8, box.y + box.height * 0.75);
  await page.selectOption('#kind', 'die');
  await page.mouse.click(box.x + box.width * 0.8, box.y + box.height * 0.75);
  s = await settled(page);
  expect(s.count).toBe(3);
  // Drag the top card off the deck and release it on the table.
  const deckAt = await page.evaluate(() =>
    (window as unknown as { messypileTable: { deckPoint(): { x: number; y: number } } }).messypileTable.deckPoint(),
  );
  await page.mouse.move(deckAt.x, deckAt.y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.7, { steps: 8 });
  await page.mouse.up();
  s = await settled(page);
  expect(s.count).toBe(4);
  expect(s.deck).toBe(50);
  expect(s.check!.maxPenetration).toBeLessThanOrEqual(1e-6);
  expect(s.check!.floating).toBe(0);
});

test('arrangement buttons re-arrange the pile and it still checks clean', async ({ page }) => {
  await open(page);
  await deal52(page);
  for (const name of ['Spread', 'Fan', 'Grid', 'Square up']) {
    const before = await state(page);
    await page.getByRole('button', { name }).click();
    const s = await settled(page);
    expect(s.layouts).toBeGreaterThan(before.layouts);
    expect(s.count).toBe(52);
    expect(s.check!.maxPenetration, name).toBeLessThanOrEqual(1e-6);
    expect(s.check!.floating, name).toBe(0);
    if (name === 'Spread') await page.screenshot({ path: 'test-results/table-spread.png' });
  }
});

test('works on a phone-sized viewport', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 740 });
  await open(page);
  await expect(page.getByRole('button', { name: 'Deal 52' })).toBeVisible();
  const box = (await page.locator('#view canvas').boundingBox())!;
  expect(box.width).toBe(390);
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.6);
  const s = await settled(page);
  expect(s.count).toBe(1);
  await page.screenshot({ path: 'test-results/table-phone.png' });
});

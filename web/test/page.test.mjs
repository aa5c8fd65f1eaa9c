// The page in a real browser (Debian's Chromium through playwright-core): it loads, plans
// every shipped map as the native CLI does (same vertices to 1e-9 of the map's size) in
// each mode, replans
// while an obstacle is dragged, lets a map be drawn, and shows a bad map's error.
// Run by scripts/test-web.sh after scripts/build-web.sh and a native build of the CLI.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import {launchBrowser, maxVertexDifference, nativePlan, openPage, repoRoot, shippedMaps, siteDir, startServer} from '../harness.mjs';

// The shipped maps give the CLI's vertices to 1e-9 of the map's size (its bounds, else
// the box of its start and goal; at least 1): emscripten's libm (musl's) and glibc's
// round sin, cos, atan2, pow, exp and log differently in the last bit, and the tracker
// carries such a difference along a leg, in proportion to the coordinates (1.03e-8 m on
// the 20 m field-200-20m.json, 5e-10 of its size; 1.3e-9 after 30 steps on paper-indoor-1
// with circle 10 moved to (7.5, 9.5)). The maps the tests make (dragged, drawn) are
// compared to 1e-6, the corrector's tolerance (eq. 26), with the same number of
// vertices, steps and legs.
const RELATIVE_TOLERANCE = 1e-9;
const MADE_MAP_TOLERANCE = 1e-6;
let server, browser, page;
const tempDirs = [];

before(async () => {
  assert.ok(fs.existsSync(path.join(siteDir, 'homotopath.wasm')), `no built page in ${siteDir} (scripts/build-web.sh)`);
  server = await startServer(siteDir);
  browser = await launchBrowser();
  page = await openPage(browser.context, server.url);
});

after(async () => {
  for (const dir of tempDirs) fs.rmSync(dir, {recursive: true, force: true});
  if (browser) await browser.close();
  if (server) await server.close();
});

const answer = () => page.evaluate(() => window.homotopathPage.state.answer);
const plansRun = () => page.evaluate(() => window.homotopathPage.state.plans);

function writeTemp(name, text) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'homotopath-web-test-'));
  tempDirs.push(dir);
  const file = path.join(dir, name);
  fs.writeFileSync(file, text);
  return file;
}

// The page's result and the CLI's for the same map text and mode: same outcome, same
// vertices to `tolerance`, same legs.
// 1e-9 of a map file's size (RELATIVE_TOLERANCE).
function shippedMapTolerance(mapFile) {
  const map = JSON.parse(fs.readFileSync(mapFile, 'utf8'));
  const [lo, hi] = map.bounds ? [map.bounds.min, map.bounds.max] :
                                [[0, 1].map((k) => Math.min(map.start[k], map.goal[k])),
                                 [0, 1].map((k) => Math.max(map.start[k], map.goal[k]))];
  return RELATIVE_TOLERANCE * Math.max(1, hi[0] - lo[0], hi[1] - lo[1]);
}

function assertSameAsNative(pageAnswer, mapFile, overrides, label, tolerance) {
  const native = nativePlan(mapFile, overrides);
  assert.ok(native.result, `${label}: the CLI wrote no result (exit ${native.status}): ${native.stderr}`);
  assert.equal(pageAnswer.ok, true, `${label}: ${pageAnswer.error}`);
  const r = pageAnswer.result;
  assert.equal(r.status, native.result.status, `${label}: status`);
  assert.equal(r.reason, native.result.reason, `${label}: reason`);
  assert.equal(r.path.length, native.result.path.length, `${label}: number of vertices`);
  const worst = maxVertexDifference(r.path, native.result.path);
  assert.ok(worst <= tolerance, `${label}: vertices differ by ${worst}`);
  assert.equal(r.stats.steps, native.result.stats.steps, `${label}: steps`);
  assert.equal(r.stats.legs, native.result.stats.legs, `${label}: legs`);
  assert.equal(r.attempts.length, native.result.attempts.length, `${label}: attempts`);
  assert.equal(pageAnswer.verified, r.status === 'success', `${label}: a success passes the exact check`);
  return worst;
}

describe('the page', () => {
  test('loads the planner and plans the first map', async () => {
    const a = await answer();
    assert.equal(a.ok, true);
    assert.equal(a.result.status, 'success');
    assert.equal(await page.inputValue('#map-select'), 'paper-indoor-1.json');
    assert.match(await page.textContent('#status'), /^success/);
    assert.match(await page.textContent('#footer'), /planner: wasm32/);
    // What is drawn: one segment per path step, one outline per model, start and goal.
    assert.equal(await page.locator('#canvas line.path-segment').count(), a.result.path.length - 1);
    assert.equal(await page.locator('#canvas .model').count(), a.model.length);
    assert.equal(await page.locator('#canvas #start').count(), 1);
    assert.equal(await page.locator('#canvas #goal').count(), 1);
    assert.match(await page.textContent('#plan-ms'), /^([0-9.e-]+|< 0\.1)$/);
    assert.deepEqual(page.problems, []);
  });

  for (const file of shippedMaps()) {
    for (const mode of ['map', 'auto', 'paper']) {
      test(`${file} in ${mode === 'map' ? "the map's own" : mode} mode gives the native path`, async () => {
        await page.selectOption('#mode-select', mode);
        await page.selectOption('#map-select', file);
        await page.waitForFunction((f) => window.homotopathPage.state.name === 'maps/' + f, file);
        const a = await answer();
        const overrides = mode === 'map' ? [] : [`mode=${mode}`];
        const mapFile = path.join(repoRoot, 'maps', file);
        assertSameAsNative(a, mapFile, overrides, `${file} (${mode})`, shippedMapTolerance(mapFile));

        // Each leg of the path is a homotopy curve whose lambda runs up to 1.
        const legs = await page.locator('#legs li').count();
        assert.equal(legs, a.result.stats.legs, 'one entry per leg');
        if (a.result.status === 'success') {
          assert.equal(await page.locator('#canvas .leg-joint').count(), legs > 1 ? legs - 1 : 0);
        }
        // Paper mode shows the sign of each model's repulsion.
        const signs = await page.locator('#canvas text.repulsion-sign').allTextContents();
        if (a.result.parameters.mode === 'paper') {
          assert.equal(signs.length, a.model.length);
          a.model.forEach((m, i) => assert.equal(signs[i], m.repulsion > 0 ? '+' : m.repulsion < 0 ? '−' : '0'));
        } else {
          assert.equal(signs.length, 0);
        }
      });
    }
  }

  test('dragging an obstacle replans while it moves', async () => {
    await page.selectOption('#mode-select', 'map');
    await page.selectOption('#map-select', 'paper-indoor-1.json');
    await page.waitForFunction(() => window.homotopathPage.state.name === 'maps/paper-indoor-1.json');
    const before = await answer();
    const plansBefore = await plansRun();
    // obstacles[10], the circle at (6, 9.5), dragged 1.5 to the right into the path.
    const from = await page.evaluate(() => window.homotopathPage.worldToClient(6.0, 9.5));
    const to = await page.evaluate(() => window.homotopathPage.worldToClient(7.5, 9.5));
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move((from.x + to.x) / 2, from.y, {steps: 6});
    // Still dragging: the page has replanned already.
    await page.waitForFunction((n) => window.homotopathPage.state.plans > n, plansBefore);
    const midway = await page.evaluate(() => window.homotopathPage.state.map.obstacles[10].center);
    assert.ok(midway[0] > 6.2, `the obstacle follows the mouse (at x = ${midway[0]})`);
    await page.mouse.move(to.x, to.y, {steps: 6});
    await page.mouse.up();
    const plansAfter = await plansRun();
    assert.ok(plansAfter - plansBefore >= 3, `replanned ${plansAfter - plansBefore} times during the drag`);

    const moved = await answer();
    const center = await page.evaluate(() => window.homotopathPage.state.map.obstacles[10].center);
    assert.ok(Math.abs(center[0] - 7.5) < 0.1 && Math.abs(center[1] - 9.5) < 0.1, `dropped at ${center}`);
    assert.equal(moved.result.status, 'success');
    assert.equal(moved.verified, true, 'the new path passes the exact check');
    assert.notEqual(maxVertexDifference(moved.result.path, before.result.path), 0, 'the path changed');
    // The page's map text, planned by the CLI, gives the page's path.
    const text = await page.evaluate(() => window.homotopathPage.state.text);
    assertSameAsNative(moved, writeTemp('dragged.json', text), [], 'dragged map', MADE_MAP_TOLERANCE);
  });

  test('dragging the goal replans, and into an obstacle shows why it cannot plan', async () => {
    await page.selectOption('#map-select', 'paper-three-circles.json');
    await page.waitForFunction(() => window.homotopathPage.state.name === 'maps/paper-three-circles.json');
    const map = await page.evaluate(() => window.homotopathPage.state.map);
    const inside = map.obstacles[0].center;
    const goal = await page.evaluate((g) => window.homotopathPage.worldToClient(g[0], g[1]), map.goal);
    const target = await page.evaluate((c) => window.homotopathPage.worldToClient(c[0], c[1]), inside);
    await page.mouse.move(goal.x, goal.y);
    await page.mouse.down();
    await page.mouse.move(target.x, target.y, {steps: 8});
    await page.mouse.up();
    const refused = await answer();
    assert.equal(refused.ok, false);
    assert.match(refused.error, /goal/);
    assert.equal(await page.isVisible('#error'), true);
    assert.equal(await page.textContent('#error'), refused.error);
    // Back to where it was: planned again, and the message is gone.
    await page.mouse.move(target.x, target.y);
    await page.mouse.down();
    await page.mouse.move(goal.x, goal.y, {steps: 8});
    await page.mouse.up();
    const back = await answer();
    assert.equal(back.ok, true, back.error);
    assert.equal(back.result.status, 'success');
    assert.equal(await page.isVisible('#error'), false);
  });

  test('a map can be drawn: a new map, a circle added on the straight line', async () => {
    await page.selectOption('#mode-select', 'map');
    await page.click('#new-map');
    const first = await answer();
    assert.equal(first.result.status, 'success');
    await page.check('input[name="tool"][value="circle"]');
    const at = await page.evaluate(() => window.homotopathPage.worldToClient(6, 6));
    await page.mouse.click(at.x, at.y);
    await page.check('input[name="tool"][value="move"]');
    const drawn = await page.evaluate(() => window.homotopathPage.state.map.obstacles.length);
    assert.equal(drawn, 2);
    const a = await answer();
    assert.equal(a.model.length, 2);
    const text = await page.evaluate(() => window.homotopathPage.state.text);
    assertSameAsNative(a, writeTemp('drawn.json', text), [], 'drawn map', MADE_MAP_TOLERANCE);
  });

  test('a bad map shows the reader\'s message, as the CLI gives it', async () => {
    const bad = {
      start: [1, 1], goal: [9, 9], robot_radius: 0.1,
      obstacles: [{type: 'circle', center: [5, 5], radius: 1}, {type: 'circle', center: [3, 3], radius: -2}],
    };
    const text = JSON.stringify(bad, null, 1);
    await page.fill('#map-text', text);
    await page.click('#map-apply');
    const a = await answer();
    assert.equal(a.ok, false);
    assert.equal(await page.isVisible('#error'), true);
    const shown = await page.textContent('#error');
    assert.match(shown, /obstacles\[1\]\.radius/);
    // The CLI's message for the same text, with its file name in place of the page's.
    const file = writeTemp('bad.json', text);
    const native = nativePlan(file);
    assert.equal(native.status, 2);
    assert.equal(shown, native.stderr.trim().replace(/^homotopath: error: /, '').replace(file, 'map text'));
    assert.equal(await page.textContent('#status'), 'map refused');
  });

  test('served cross-origin isolated (web/serve.mjs, the speed comparison), the clock is fine', async () => {
    const isolated = await startServer(siteDir, {isolated: true});
    try {
      const other = await openPage(browser.context, isolated.url + '?map=corridor.json');
      assert.equal(await other.evaluate(() => self.crossOriginIsolated), true);
      assert.match(await other.textContent('#footer'), /fine-grained clock/);
      const b = await other.evaluate(() => window.homotopathPage.benchmark(20, 5));
      assert.equal(b.ok, true);
      assert.equal(b.plan_ms.length, 20);
      // 5 us steps: a plan of corridor (about 0.05 ms) is not rounded to 0 or 0.1 ms.
      assert.ok(b.plan_ms.some((ms) => ms > 0 && Math.abs(ms * 10 - Math.round(ms * 10)) > 1e-9), `plan times ${b.plan_ms}`);
      assert.deepEqual(other.problems, []);
      await other.close();
    } finally {
      await isolated.close();
    }
  });

  test('a file that is not JSON names the line and column, and the page plans on', async () => {
    await page.setInputFiles('#map-file', {name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{\n  "start": [1, 1],\n  "goal": [2, 2\n}\n')});
    await page.waitForFunction(() => window.homotopathPage.state.name === 'broken.json');
    const a = await answer();
    assert.equal(a.ok, false);
    assert.match(await page.textContent('#error'), /^broken\.json:\d+:\d+: /);
    // The module did not abort: the next map plans.
    await page.selectOption('#map-select', 'corridor.json');
    await page.waitForFunction(() => window.homotopathPage.state.name === 'maps/corridor.json');
    assert.equal((await answer()).result.status, 'success');
    assert.equal(await page.isVisible('#error'), false);
    assert.deepEqual(page.problems, []);
  });
});

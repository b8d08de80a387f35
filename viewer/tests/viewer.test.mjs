// The viewer in a real browser (Debian's Chromium, headless, through playwright-core):
//   node tests/viewer.test.mjs --cli build/bin/swarm-inspect [--artifacts DIR] [--demo RUN_DIR --docs DIR]
// With --demo (make screenshots), it also writes DIR/viewer-towers.png and DIR/report-towers.png of that run.
// Makes a small replay with the CLI, serves it with `swarm-inspect view`, and checks the scene, the
// slider, the score readout, the point colours, the console and the error page for a truncated replay.

import assert from 'node:assert/strict';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

import { launchBrowser, openViewer, runCli, setSlider, startView } from './harness.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const { values } = parseArgs({
  options: {
    cli: { type: 'string' },
    artifacts: { type: 'string' },
    viewer: { type: 'string' },
    demo: { type: 'string' },
    docs: { type: 'string' },
  },
});
const cli = resolve(values.cli ?? join(here, '../../build/bin/swarm-inspect'));
const viewerDir = resolve(values.viewer ?? join(here, '../dist'));
const artifacts = resolve(values.artifacts ?? join(here, '../test-artifacts'));
mkdirSync(artifacts, { recursive: true });

const tmp = mkdtempSync(join(tmpdir(), 'si-viewer-test-'));
const results = [];
async function step(name, fn) {
  const t0 = performance.now();
  try {
    await fn();
    results.push(`ok    ${name} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  } catch (e) {
    results.push(`FAIL  ${name}: ${e.stack ?? e}`);
    throw e;
  }
}

const t0 = performance.now();
let browser;
const servers = [];
let failed = false;
try {
  const run = join(tmp, 'run');
  await step('make a replay with the CLI', async () => {
    runCli(cli, ['run', '--scenario', 'towers', '--fleet', '1E2P', '--strategy', 'waypoints', '--time-limit', '60',
      '--quiet', '--out', run]);
  });
  const result = JSON.parse(readFileSync(join(run, 'result.json'), 'utf8'));
  const info = JSON.parse(runCli(cli, ['scenario', 'info', '--scenario', 'towers', '--json']));

  // A truncated copy and a garbage file, each in a run folder of its own.
  const bytes = readFileSync(join(run, 'mission.replay'));
  const truncated = join(tmp, 'truncated');
  mkdirSync(truncated);
  writeFileSync(join(truncated, 'mission.replay'), bytes.subarray(0, Math.floor(bytes.length / 2)));
  const garbage = join(tmp, 'garbage');
  mkdirSync(garbage);
  writeFileSync(join(garbage, 'mission.replay'), 'this is not a replay at all');
  copyFileSync(join(run, 'result.json'), join(truncated, 'result.json'));

  const server = await startView(cli, run, viewerDir);
  servers.push(server);
  browser = await launchBrowser();
  const { page, consoleErrors } = await openViewer(browser, server.url);
  const hook = (expr, arg) => page.evaluate(expr, arg);

  await step('the replay loads without an error', async () => {
    const error = await hook(() => window.__viewer.error);
    assert.equal(error, null);
    assert.equal(await page.isVisible('#error'), false);
  });

  await step('mesh, vehicles, trails, points are in the scene', async () => {
    const counts = await hook(() => ({
      replay: window.__viewer.replay,
      vehicles: window.__viewer.countKind('vehicle'),
      trails: window.__viewer.countKind('trail'),
      structure: window.__viewer.countKind('structure'),
      gcs: window.__viewer.countKind('gcs'),
      boxes: window.__viewer.countKind('boxes'),
      frustum: window.__viewer.countKind('frustum'),
      triangles: window.__viewer.sceneTriangles(),
      points: window.__viewer.scenePoints(),
    }));
    assert.equal(counts.replay.vehicles, result.vehicles.length);
    assert.equal(counts.vehicles, result.vehicles.length);
    assert.equal(counts.trails, result.vehicles.length);
    assert.equal(counts.structure, 1);
    assert.equal(counts.gcs, 1);
    assert.equal(counts.boxes, 1);
    assert.equal(counts.frustum, 1);
    assert.equal(counts.triangles, info.triangles);
    assert.equal(counts.replay.triangles, info.triangles);
    assert.equal(counts.points, result.max_score);
    const rows = await page.$$eval('#vehicle-table tbody tr', (trs) => trs.map((tr) => tr.cells[1].textContent));
    assert.deepEqual(rows, result.vehicles.map((v) => v.name));
    // The planner column shows what each vehicle's planner last reported (the waypoints planner
    // reports its waypoint or its hold).
    const doing = await page.$$eval('#vehicle-table tbody tr', (trs) => trs.map((tr) => tr.cells[6].textContent));
    assert.equal(doing.length, result.vehicles.length);
    for (const text of doing) assert.match(text, /^(to waypoint \d+\/\d+|hold at the last waypoint)$/);
  });

  await step('the slider moves the score readout, the colours, the trails and the lidar', async () => {
    const last = (await hook(() => window.__viewer.replay.frames)) - 1;
    await setSlider(page, 0);
    const start = await hook(() => ({
      frame: window.__viewer.frame(),
      text: window.__viewer.scoreText(),
      score: window.__viewer.frameScore(0),
      colored: window.__viewer.coloredPoints(),
      lidar: window.__viewer.lidarDrawn(),
      trails: window.__viewer.trailLengths(),
    }));
    assert.equal(start.frame, 0);
    assert.equal(start.text, start.score.toFixed(1));
    await setSlider(page, last);
    const end = await hook((f) => ({
      frame: window.__viewer.frame(),
      text: window.__viewer.scoreText(),
      score: window.__viewer.frameScore(f),
      colored: window.__viewer.coloredPoints(),
      lidar: window.__viewer.lidarDrawn(),
      trails: window.__viewer.trailLengths(),
    }), last);
    assert.equal(end.frame, last);
    assert.equal(end.text, end.score.toFixed(1));
    assert.notEqual(end.text, start.text);
    // The last frame's score is the mission's (frozen at the time limit).
    assert.ok(Math.abs(end.score - result.score) < 1e-6, `${end.score} vs ${result.score}`);
    assert.ok(end.colored > start.colored, `${end.colored} coloured points at the end, ${start.colored} at 0`);
    assert.equal(end.colored, result.points_detected);
    assert.ok(end.lidar > start.lidar);
    assert.ok(end.trails.every((n) => n === last + 1)); // every frame (trails thin out only past 4,000 frames)

    // One point that was captured: grey at frame 0, coloured at the end, grey again after seeking back.
    const captured = await hook(() => {
      const n = window.__viewer.replay.points;
      const out = [];
      for (let i = 0; i < n && out.length < 1; i++) {
        const [r, g, b] = window.__viewer.pointColor(i);
        if (Math.abs(r - g) > 0.05 || Math.abs(g - b) > 0.05) out.push(i);
      }
      return out[0];
    });
    assert.ok(captured !== undefined, 'no coloured point at the last frame');
    const colorEnd = await hook((i) => window.__viewer.pointColor(i), captured);
    await setSlider(page, 0);
    const colorStart = await hook((i) => window.__viewer.pointColor(i), captured);
    assert.notDeepEqual(colorStart, colorEnd);
    assert.ok(Math.abs(colorStart[0] - colorStart[1]) < 0.05, `grey at frame 0: ${colorStart}`);
    // Halfway: between the two, and the same whether reached forwards or backwards.
    const mid = Math.floor(last / 2);
    await setSlider(page, mid);
    const midForward = await hook(() => window.__viewer.coloredPoints());
    await setSlider(page, last);
    await setSlider(page, mid);
    const midBackward = await hook(() => window.__viewer.coloredPoints());
    assert.equal(midForward, midBackward);
    assert.ok(midForward >= start.colored && midForward <= end.colored);
  });

  await step('plays back and measures the frame time', async () => {
    await setSlider(page, 0);
    await hook(() => {
      window.__viewer.resetFrameStats();
      window.__viewer.play(30);
    });
    await page.waitForTimeout(2000);
    const stats = await hook(() => window.__viewer.frameStats());
    const frame = await hook(() => window.__viewer.frame());
    assert.ok(frame > 0, 'playing did not advance');
    assert.ok(stats.frames >= 3, `only ${stats.frames} animation frames in 2 s`);
    await hook(() => window.__viewer.pause());
    writeFileSync(join(artifacts, 'frame-stats.json'), JSON.stringify(stats, null, 2));
    results.push(`      frame interval (headless, software GL, 1280x720): mean ${stats.meanMs.toFixed(1)} ms, ` +
      `p95 ${stats.p95Ms.toFixed(1)} ms, ${stats.fps.toFixed(0)} fps over ${stats.frames} frames; ` +
      `update+render work mean ${stats.workMeanMs.toFixed(1)} ms, p95 ${stats.workP95Ms.toFixed(1)} ms`);
  });

  await step('no console errors; screenshot', async () => {
    await setSlider(page, (await hook(() => window.__viewer.replay.frames)) - 1);
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(artifacts, 'viewer.png') });
    assert.deepEqual(consoleErrors, []);
  });

  for (const [name, dir, expect] of [
    ['truncated', truncated, /byte offset \d+: (truncated: expected|.* does not fit in the remaining)/],
    ['garbage', garbage, /not a swarm-inspect replay/],
  ]) {
    await step(`a ${name} replay shows a readable error`, async () => {
      const bad = await startView(cli, dir, viewerDir);
      servers.push(bad);
      const { page: badPage } = await openViewer(browser, bad.url);
      assert.equal(await badPage.isVisible('#error'), true);
      const text = await badPage.textContent('#error .message');
      assert.match(text, expect);
      assert.match(text, /run\/mission\.replay/);
      assert.equal(await badPage.evaluate(() => window.__viewer.ready), false);
      await badPage.screenshot({ path: join(artifacts, `viewer-${name}.png`) });
      await badPage.close();
    });
  }

  if (values.demo) {
    await step(`screenshots of ${values.demo} into ${values.docs}`, async () => {
      const docs = resolve(values.docs ?? 'docs');
      const demo = await startView(cli, resolve(values.demo), viewerDir);
      servers.push(demo);
      const { page: demoPage, consoleErrors: demoErrors } = await openViewer(browser, `${demo.url}?aa=1`, {
        width: 1600,
        height: 900,
      });
      assert.equal(await demoPage.evaluate(() => window.__viewer.error), null);
      const frames = await demoPage.evaluate(() => window.__viewer.replay.frames);
      // A third through: the vehicles are out, with trails, lidar and captured points behind them.
      await setSlider(demoPage, Math.floor(frames / 3));
      await demoPage.waitForTimeout(500);
      await demoPage.screenshot({ path: join(docs, 'viewer-towers.png') });
      assert.deepEqual(demoErrors, []);
      await demoPage.close();
      const report = await browser.newPage({ viewport: { width: 1560, height: 900 } });
      await report.goto(`file://${join(resolve(values.demo), 'report.html')}`);
      await report.screenshot({ path: join(docs, 'report-towers.png'), fullPage: true });
      await report.close();
    });
  }

  await step('view exits cleanly on SIGTERM', async () => {
    for (const s of servers.splice(0)) {
      const { code } = await s.stop();
      assert.equal(code, 0);
    }
  });
} catch {
  failed = true;
} finally {
  if (browser) await browser.close();
  for (const s of servers) await s.stop();
  rmSync(tmp, { recursive: true, force: true });
}
console.log(results.join('\n'));
console.log(`${failed ? 'FAILED' : 'passed'} in ${((performance.now() - t0) / 1000).toFixed(1)} s; artefacts in ${artifacts}`);
process.exit(failed ? 1 : 0);

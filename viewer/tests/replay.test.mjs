// The TypeScript replay reader (src/replay.ts, loaded through Vite in Node) on a real replay made by the
// CLI and on corrupted copies of it: each corruption is refused with the byte offset and what was
// expected, like ParseReplay in src/sim/replay.cpp.
//   node tests/replay.test.mjs --cli build/bin/swarm-inspect

import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

import { createServer } from 'vite';

import { runCli } from './harness.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const { values } = parseArgs({ options: { cli: { type: 'string' } } });
const cli = resolve(values.cli ?? join(here, '../../build/bin/swarm-inspect'));

const vite = await createServer({
  root: resolve(here, '..'),
  logLevel: 'error',
  appType: 'custom',
  server: { middlewareMode: true, hmr: false },
  optimizeDeps: { noDiscovery: true },
});
const { parseReplay, ReplayError } = await vite.ssrLoadModule('/src/replay.ts');
const tmp = mkdtempSync(join(tmpdir(), 'si-replay-test-'));
let failures = 0;
function check(name, fn) {
  try {
    fn();
    console.log(`ok    ${name}`);
  } catch (e) {
    failures++;
    console.log(`FAIL  ${name}: ${e.stack ?? e}`);
  }
}
// Expects parseReplay to throw a ReplayError whose message matches `pattern`.
function rejects(bytes, pattern) {
  let error;
  try {
    parseReplay(bytes, 'x.replay');
  } catch (e) {
    error = e;
  }
  assert.ok(error instanceof ReplayError, `expected a ReplayError, got ${error}`);
  assert.match(error.message, pattern);
  return error.message;
}

try {
  runCli(cli, ['run', '--scenario', 'hangar', '--strategy', 'waypoints', '--time-limit', '8', '--quiet', '--out', tmp]);
  const good = new Uint8Array(readFileSync(join(tmp, 'mission.replay')));
  const result = JSON.parse(readFileSync(join(tmp, 'result.json'), 'utf8'));
  const info = JSON.parse(runCli(cli, ['scenario', 'info', '--scenario', 'hangar', '--json']));
  const copy = () => new Uint8Array(good);
  const view = (b) => new DataView(b.buffer, b.byteOffset, b.byteLength);
  const headerLength = view(good).getUint32(12, true);
  const vertexCountAt = 16 + headerLength;
  const vertexCount = view(good).getUint32(vertexCountAt, true);
  const firstIndexAt = vertexCountAt + 4 + vertexCount * 12 + 4;

  check('a real replay parses and matches result.json and scenario info', () => {
    const r = parseReplay(good, 'x.replay');
    assert.equal(r.version, 2);
    assert.equal(r.vehicleCount, result.vehicles.length);
    assert.deepEqual(r.header.vehicles.map((v) => v.name), result.vehicles.map((v) => v.name));
    assert.equal(r.triangles.length / 3, info.triangles);
    assert.equal(r.points.length / 6, info.interest_points);
    assert.equal(r.boxes.length / 15, info.boxes.length ?? info.boxes);
    assert.ok(Math.abs(r.frames[r.frames.length - 1].score - result.score) < 1e-9);
    assert.ok(r.frames.length > 70, `${r.frames.length} frames for 8 s`);
  });
  check('wrong magic', () => {
    const b = copy();
    b[0] = 0x58;
    rejects(b, /not a swarm-inspect replay \(the file does not start with SIREPLAY\)/);
  });
  check('another version', () => {
    const b = copy();
    view(b).setUint32(8, 3, true);
    rejects(b, /^x\.replay: byte offset 12: format version 3 is not supported/);
  });
  check('a header length beyond the file', () => {
    const b = copy();
    view(b).setUint32(12, 0x7fffffff, true);
    rejects(b, /^x\.replay: byte offset 16: header byte count 2147483647 does not fit in the remaining/);
  });
  check('a triangle index beyond the vertex count', () => {
    const b = copy();
    view(b).setUint32(firstIndexAt, vertexCount, true);
    rejects(b, new RegExp(`^x\\.replay: byte offset ${firstIndexAt}: triangle index ${vertexCount} beyond the vertex count`));
  });
  check('a non-finite vertex', () => {
    const b = copy();
    view(b).setFloat32(vertexCountAt + 4, NaN, true);
    rejects(b, new RegExp(`^x\\.replay: byte offset ${vertexCountAt + 4}: a vertex is not finite`));
  });
  check('planner statuses are read, and a bad status byte names its offset as ParseReplay does', () => {
    const r = parseReplay(good, 'x.replay');
    const last = (r.frames.length - 1) * r.vehicleCount;
    assert.ok(r.statusTexts[r.status[last]].length > 0, 'the explorer reported a status');
    const text = new TextEncoder().encode(r.statusTexts[r.status[last]]);
    let at = -1;
    for (let i = good.length - 1; i >= 0 && at < 0; i--) {
      if (good[i - 1] === text.length && text.every((c, k) => good[i + k] === c)) at = i;
    }
    assert.ok(at > 0, 'the status bytes are in the file');
    const b = copy();
    b[at + 1] = 0x0a;
    rejects(b, new RegExp(`^x\\.replay: byte offset ${at + 1}: status byte ${at + 1} is not printable ASCII`));
    const c = copy();
    c[at - 1] = 49;
    rejects(c, new RegExp(`^x\\.replay: byte offset ${at - 1}: status length 49 is over 48`));
  });
  check('bytes after the end marker', () => {
    const b = new Uint8Array(good.length + 1);
    b.set(good);
    rejects(b, new RegExp(`byte offset ${good.length}: bytes after the end marker`));
  });
  check('a wrong frame count in the end marker', () => {
    const b = copy();
    view(b).setUint32(b.length - 4, 3, true);
    rejects(b, /end marker says 3 frames, found \d+/);
  });
  check('a missing end marker', () => {
    rejects(good.subarray(0, good.length - 8), /truncated: expected a frame or the end marker/);
  });
  check('every truncation is refused with a byte offset', () => {
    for (let i = 0; i <= 200; i++) {
      const cut = Math.floor((i / 200) * (good.length - 1));
      rejects(good.subarray(0, cut), cut < 8 ? /not a swarm-inspect replay|truncated/ : /byte offset \d+: /);
    }
  });
} finally {
  await vite.close();
  rmSync(tmp, { recursive: true, force: true });
}
console.log(failures === 0 ? 'passed' : `FAILED: ${failures}`);
process.exit(failures === 0 ? 0 : 1);

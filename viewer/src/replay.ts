// Reader for DIR/mission.replay (docs/replay-format.md, version 2). As strict as ParseReplay in
// src/sim/replay.cpp: every error names the byte offset and what was expected.

export const REPLAY_VERSION = 2;
export const MAX_STATUS_BYTES = 48;
const FRAME_TAG = 0x4d415246; // "FRAM"
const END_TAG = 0x21444e45; // "END!"
const VEHICLE_FIELDS = [
  'a vehicle position',
  'a vehicle position',
  'a vehicle position',
  'a vehicle yaw',
  'a vehicle roll',
  'a vehicle pitch',
  'a gimbal pitch',
  'a gimbal yaw',
] as const;

export interface ReplayHeader {
  scenario?: string;
  strategy?: string;
  fleet?: string;
  seed?: number;
  time_limit_s?: number;
  comm_mode?: string;
  r_des_mm_per_px?: number;
  interest_points?: number;
  vehicles: { name: string; role: string }[];
  [key: string]: unknown;
}

// One frame, views into shared typed arrays (no copies per frame).
export interface Frame {
  time: number;
  score: number;
  detectionStart: number; // into Replay.detectionPoint / detectionScore
  detectionEnd: number;
  linkStart: number; // pairs into Replay.links
  linkEnd: number;
  lidarEnd: number; // cumulative lidar points up to and including this frame
}

export interface Replay {
  version: number;
  header: ReplayHeader;
  vertices: Float32Array; // V × 3
  triangles: Uint32Array; // T × 3
  points: Float32Array; // P × 6: position, normal
  boxes: Float32Array; // B × 15: centre, size, R row-major
  gcs: [number, number, number];
  vehicleCount: number;
  frames: Frame[];
  // Per frame f, vehicle v: state[(f * N + v) * 8 + k], k = x, y, z, yaw, roll, pitch, gimbal pitch, gimbal yaw.
  vehicleState: Float32Array;
  alive: Uint8Array; // f * N + v
  status: Uint32Array; // f * N + v: index into statusTexts (what the vehicle's planner reported)
  statusTexts: string[];
  detectionPoint: Uint32Array;
  detectionScore: Float32Array;
  links: Uint16Array; // pairs; node 0 = GCS, k = vehicle k-1
  lidar: Float32Array; // all lidar points, 3 floats each, in frame order
}

export class ReplayError extends Error {}

class Reader {
  private readonly view: DataView;
  pos = 0;
  constructor(
    private readonly bytes: Uint8Array,
    private readonly source: string,
  ) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  get remaining(): number {
    return this.bytes.byteLength - this.pos;
  }
  fail(what: string): never {
    throw new ReplayError(`${this.source}: byte offset ${this.pos}: ${what}`);
  }
  need(n: number, what: string): void {
    if (this.remaining < n) this.fail(`truncated: expected ${what}`);
  }
  u8(what: string): number {
    this.need(1, what);
    return this.view.getUint8(this.pos++);
  }
  u16(what: string): number {
    this.need(2, what);
    const v = this.view.getUint16(this.pos, true);
    this.pos += 2;
    return v;
  }
  u32(what: string): number {
    this.need(4, what);
    const v = this.view.getUint32(this.pos, true);
    this.pos += 4;
    return v;
  }
  f64(what: string): number {
    this.need(8, what);
    const v = this.view.getFloat64(this.pos, true);
    this.pos += 8;
    return v;
  }
  f32(what: string): number {
    this.need(4, what);
    const v = this.view.getFloat32(this.pos, true);
    if (!Number.isFinite(v)) this.fail(`${what} is not finite`);
    this.pos += 4;
    return v;
  }
  // Reads `n` finite f32 values into `out` at `offset`. Fast path when they all fit; otherwise one by
  // one, so that the error names the exact offset, as ParseReplay does.
  f32s(out: Float32Array, offset: number, n: number, what: string): void {
    if (this.remaining < n * 4) {
      for (let i = 0; i < n; i++) out[offset + i] = this.f32(what);
      return;
    }
    const view = this.view;
    let pos = this.pos;
    for (let i = 0; i < n; i++, pos += 4) {
      const v = view.getFloat32(pos, true);
      if (v - v !== 0) {
        this.pos = pos; // NaN or ±Inf
        this.fail(`${what} is not finite`);
      }
      out[offset + i] = v;
    }
    this.pos = pos;
  }
  // Like f32s with one name per value (e.g. the fields of a vehicle state).
  f32Fields(out: Float32Array, offset: number, names: readonly string[]): void {
    const n = names.length;
    if (this.remaining < n * 4) {
      for (let i = 0; i < n; i++) out[offset + i] = this.f32(names[i]);
      return;
    }
    const view = this.view;
    for (let i = 0; i < n; i++) {
      const v = view.getFloat32(this.pos, true);
      if (v - v !== 0) this.fail(`${names[i]} is not finite`);
      out[offset + i] = v;
      this.pos += 4;
    }
  }
  count(value: number, itemBytes: number, what: string): number {
    if (itemBytes > 0 && value > Math.floor(this.remaining / itemBytes)) {
      this.fail(`${what} count ${value} does not fit in the remaining ${this.remaining} bytes`);
    }
    return value;
  }
  take(n: number, what: string): Uint8Array {
    this.need(n, what);
    const out = this.bytes.subarray(this.pos, this.pos + n);
    this.pos += n;
    return out;
  }
}

// Growable typed buffers for the frame section (sizes are not known up front).
class F32Builder {
  data = new Float32Array(1024);
  length = 0;
  reserve(n: number): void {
    if (this.length + n <= this.data.length) return;
    let size = this.data.length;
    while (size < this.length + n) size *= 2;
    const next = new Float32Array(size);
    next.set(this.data.subarray(0, this.length));
    this.data = next;
  }
  finish(): Float32Array {
    return this.data.slice(0, this.length);
  }
}
class U32Builder {
  data = new Uint32Array(1024);
  length = 0;
  reserve(n: number): void {
    if (this.length + n <= this.data.length) return;
    let size = this.data.length;
    while (size < this.length + n) size *= 2;
    const next = new Uint32Array(size);
    next.set(this.data.subarray(0, this.length));
    this.data = next;
  }
  finish(): Uint32Array {
    return this.data.slice(0, this.length);
  }
}

function parseHeader(text: string, r: Reader, start: number): ReplayHeader {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    r.pos = start;
    r.fail(`the header is not valid JSON (${(e as Error).message})`);
  }
  if (typeof json !== 'object' || json === null || !Array.isArray((json as ReplayHeader).vehicles)) {
    r.pos = start;
    r.fail('the header JSON has no "vehicles" list');
  }
  const header = json as ReplayHeader;
  for (const v of header.vehicles) {
    if (typeof v !== 'object' || v === null || typeof v.name !== 'string' || typeof v.role !== 'string') {
      r.pos = start;
      r.fail('a header vehicle lacks a name or role');
    }
  }
  return header;
}

export function parseReplay(buffer: ArrayBuffer | Uint8Array, source: string): Replay {
  const bytes = buffer instanceof Uint8Array ? buffer : new Uint8Array(buffer);
  const r = new Reader(bytes, source);
  const magic = r.take(8, 'the 8-byte magic');
  if (String.fromCharCode(...magic) !== 'SIREPLAY') {
    throw new ReplayError(`${source}: not a swarm-inspect replay (the file does not start with SIREPLAY)`);
  }
  const version = r.u32('the format version');
  if (version !== REPLAY_VERSION) {
    r.fail(`format version ${version} is not supported (this viewer reads ${REPLAY_VERSION})`);
  }
  const headerBytes = r.count(r.u32('the header length'), 1, 'header byte');
  const headerStart = r.pos;
  const headerText = new TextDecoder('utf-8').decode(r.take(headerBytes, 'the header'));
  const header = parseHeader(headerText, r, headerStart);

  const vertexCount = r.count(r.u32('the vertex count'), 12, 'vertex');
  const vertices = new Float32Array(vertexCount * 3);
  r.f32s(vertices, 0, vertexCount * 3, 'a vertex');
  const triangleCount = r.count(r.u32('the triangle count'), 12, 'triangle');
  const triangles = new Uint32Array(triangleCount * 3);
  for (let i = 0; i < triangleCount * 3; i++) {
    const index = r.u32('a triangle index');
    if (index >= vertexCount) {
      r.pos -= 4;
      r.fail(`triangle index ${index} beyond the vertex count`);
    }
    triangles[i] = index;
  }
  const pointCount = r.count(r.u32('the interest-point count'), 24, 'interest point');
  const points = new Float32Array(pointCount * 6);
  for (let i = 0; i < pointCount; i++) {
    r.f32s(points, i * 6, 3, 'an interest point');
    r.f32s(points, i * 6 + 3, 3, 'an interest-point normal');
  }
  const boxCount = r.count(r.u32('the box count'), 60, 'box');
  const boxes = new Float32Array(boxCount * 15);
  for (let i = 0; i < boxCount; i++) {
    r.f32s(boxes, i * 15, 3, 'a box centre');
    r.f32s(boxes, i * 15 + 3, 3, 'a box size');
    r.f32s(boxes, i * 15 + 6, 9, 'a box rotation');
  }
  const gcs: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < 3; k++) gcs[k] = r.f32('the GCS position');

  const frames: Frame[] = [];
  const state = new F32Builder();
  const alive: number[] = [];
  const status: number[] = [];
  const statusTexts: string[] = [];
  const statusIndex = new Map<string, number>();
  const detPoint = new U32Builder();
  const detScore = new F32Builder();
  const links: number[] = [];
  const lidar = new F32Builder();
  let vehicleCount = -1;
  for (;;) {
    const tag = r.u32('a frame or the end marker');
    if (tag === END_TAG) break;
    if (tag !== FRAME_TAG) {
      r.pos -= 4;
      r.fail('expected a frame tag (FRAM) or the end marker (END!)');
    }
    const time = r.f64('the frame time');
    const score = r.f64('the frame score');
    if (!Number.isFinite(time) || !Number.isFinite(score)) r.fail('the frame time or score is not finite');
    const n = r.count(r.u16('the vehicle count'), 34, 'vehicle');
    if (vehicleCount < 0) {
      vehicleCount = n;
      if (n !== header.vehicles.length) {
        r.fail(`frame has ${n} vehicles, the header lists ${header.vehicles.length}`);
      }
    } else if (n !== vehicleCount) {
      r.fail(`frame has ${n} vehicles, the first frame had ${vehicleCount}`);
    }
    state.reserve(n * 8);
    for (let v = 0; v < n; v++) {
      r.f32Fields(state.data, state.length, VEHICLE_FIELDS);
      state.length += 8;
      const a = r.u8('an alive flag');
      if (a > 1) {
        r.pos -= 1;
        r.fail('alive flag must be 0 or 1');
      }
      alive.push(a);
      const length = r.u8('a status length');
      if (length > MAX_STATUS_BYTES) {
        r.pos -= 1;
        r.fail(`status length ${length} is over ${MAX_STATUS_BYTES}`);
      }
      const statusAt = r.pos;
      const bytes = r.take(length, 'a status');
      let text = '';
      for (let k = 0; k < bytes.length; k++) {
        if (bytes[k] < 0x20 || bytes[k] > 0x7e) {
          r.pos = statusAt + k;
          r.fail(`status byte ${statusAt + k} is not printable ASCII`);
        }
        text += String.fromCharCode(bytes[k]);
      }
      let index = statusIndex.get(text);
      if (index === undefined) {
        index = statusTexts.length;
        statusIndex.set(text, index);
        statusTexts.push(text);
      }
      status.push(index);
    }
    const d = r.count(r.u32('the detection count'), 8, 'detection');
    const detectionStart = detPoint.length;
    detPoint.reserve(d);
    detScore.reserve(d);
    for (let i = 0; i < d; i++) {
      const p = r.u32('a detection point');
      if (p >= pointCount) {
        r.pos -= 4;
        r.fail(`detection of point ${p} beyond the point count`);
      }
      detPoint.data[detPoint.length++] = p;
      detScore.data[detScore.length++] = r.f32('a detection score');
    }
    const l = r.count(r.u16('the link count'), 4, 'link');
    const linkStart = links.length / 2;
    for (let i = 0; i < l; i++) {
      const a = r.u16('a link end');
      const b = r.u16('a link end');
      if (a > n || b > n) {
        r.pos -= 4;
        r.fail('link to a node beyond the vehicle count');
      }
      links.push(a, b);
    }
    const h = r.count(r.u32('the lidar point count'), 12, 'lidar point');
    lidar.reserve(h * 3);
    r.f32s(lidar.data, lidar.length, h * 3, 'a lidar point');
    lidar.length += h * 3;
    frames.push({
      time,
      score,
      detectionStart,
      detectionEnd: detPoint.length,
      linkStart,
      linkEnd: links.length / 2,
      lidarEnd: lidar.length / 3,
    });
  }
  const frameCount = r.u32('the frame count');
  if (frameCount !== frames.length) {
    r.pos -= 4;
    r.fail(`end marker says ${frameCount} frames, found ${frames.length}`);
  }
  if (r.remaining !== 0) r.fail('bytes after the end marker');
  if (frames.length === 0) r.fail('the replay has no frames');
  return {
    version,
    header,
    vertices,
    triangles,
    points,
    boxes,
    gcs,
    vehicleCount: Math.max(vehicleCount, 0),
    frames,
    vehicleState: state.finish(),
    alive: Uint8Array.from(alive),
    status: Uint32Array.from(status),
    statusTexts,
    detectionPoint: detPoint.finish(),
    detectionScore: detScore.finish(),
    links: Uint16Array.from(links),
    lidar: lidar.finish(),
  };
}

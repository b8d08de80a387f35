// Things derived from the replay once, so that moving through time is cheap: per-frame captured
// counts and flown distances, and snapshots of the per-point GCS records every few frames.

import type { Replay } from './replay';

const KEYFRAME_EVERY = 200;

export interface Derived {
  captured: Uint32Array; // points with a GCS record > 0 after frame f
  distance: Float32Array; // f * N + v: metres flown up to frame f
  keyframes: Float32Array[]; // keyframes[k]: records after frame k * KEYFRAME_EVERY
}

export function derive(replay: Replay): Derived {
  const n = replay.vehicleCount;
  const frameCount = replay.frames.length;
  const captured = new Uint32Array(frameCount);
  const distance = new Float32Array(frameCount * n);
  const keyframes: Float32Array[] = [];
  const records = new Float32Array(replay.points.length / 6);
  let count = 0;
  const s = replay.vehicleState;
  for (let f = 0; f < frameCount; f++) {
    const frame = replay.frames[f];
    for (let i = frame.detectionStart; i < frame.detectionEnd; i++) {
      const p = replay.detectionPoint[i];
      const score = replay.detectionScore[i];
      if (!(records[p] > 0) && score > 0) count++;
      else if (records[p] > 0 && !(score > 0)) count--;
      records[p] = score;
    }
    captured[f] = count;
    for (let v = 0; v < n; v++) {
      if (f === 0) continue;
      const a = ((f - 1) * n + v) * 8;
      const b = (f * n + v) * 8;
      const step = Math.hypot(s[b] - s[a], s[b + 1] - s[a + 1], s[b + 2] - s[a + 2]);
      distance[f * n + v] = distance[(f - 1) * n + v] + step;
    }
    if (f % KEYFRAME_EVERY === 0) keyframes.push(records.slice());
  }
  return { captured, distance, keyframes };
}

// The per-point records at the current frame, moved forwards by applying deltas and backwards from
// the nearest snapshot. `changed` receives every point index whose record may have changed.
export class PointRecords {
  readonly records: Float32Array;
  private frame = -1;
  constructor(
    private readonly replay: Replay,
    private readonly derived: Derived,
  ) {
    this.records = new Float32Array(replay.points.length / 6);
  }
  get currentFrame(): number {
    return this.frame;
  }
  // Returns true if every point should be treated as changed (a jump back), false if only `changed`.
  seek(target: number, changed: (point: number) => void): boolean {
    let all = false;
    if (target < this.frame || this.frame < 0 || target - this.frame > 2 * KEYFRAME_EVERY) {
      const k = Math.floor(target / KEYFRAME_EVERY);
      this.records.set(this.derived.keyframes[k]);
      this.frame = k * KEYFRAME_EVERY;
      all = true;
    }
    const frames = this.replay.frames;
    for (let f = this.frame + 1; f <= target; f++) {
      const frame = frames[f];
      for (let i = frame.detectionStart; i < frame.detectionEnd; i++) {
        const p = this.replay.detectionPoint[i];
        this.records[p] = this.replay.detectionScore[i];
        if (!all) changed(p);
      }
    }
    this.frame = target;
    return all;
  }
}

// The last frame whose time is ≤ t (frames are in time order).
export function frameAtTime(replay: Replay, t: number): number {
  const frames = replay.frames;
  let lo = 0;
  let hi = frames.length - 1;
  if (t <= frames[0].time) return 0;
  if (t >= frames[hi].time) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid].time <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

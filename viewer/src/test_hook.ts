// window.__viewer: a small read-only view of the viewer's state for the browser tests (and curious
// people in the console). Nothing here changes what the viewer shows except seek/play.

import type { Panel } from './panel';
import type { Playback } from './playback';
import type { Replay } from './replay';
import type { MissionScene } from './scene';

export interface ViewerHook {
  ready: boolean;
  error: string | null;
  [key: string]: unknown;
}

declare global {
  interface Window {
    __viewer?: ViewerHook;
  }
}

export function installTestHook(parts: {
  error?: string;
  replay?: Replay;
  mission?: MissionScene;
  panel?: Panel;
  playback?: Playback;
  timings?: Record<string, number>;
}): void {
  const { replay, mission, panel, playback } = parts;
  if (parts.error !== undefined || !replay || !mission || !panel || !playback) {
    window.__viewer = { ready: false, error: parts.error ?? 'not loaded' };
    return;
  }
  const countKind = (kind: string): number => {
    let n = 0;
    mission.scene.traverse((o) => {
      if (o.userData.kind === kind) n++;
    });
    return n;
  };
  window.__viewer = {
    ready: true,
    error: null,
    timings: parts.timings ?? {},
    replay: {
      vehicles: replay.vehicleCount,
      triangles: replay.triangles.length / 3,
      points: replay.points.length / 6,
      frames: replay.frames.length,
      lidarPoints: replay.lidar.length / 3,
    },
    countKind,
    sceneTriangles: () => {
      const g = mission.structure.geometry;
      return (g.index ? g.index.count : g.getAttribute('position').count) / 3;
    },
    scenePoints: () => mission.interestPoints.geometry.getAttribute('position').count,
    frame: () => playback.frame,
    frameScore: (f: number) => replay.frames[f].score,
    frameTime: (f: number) => replay.frames[f].time,
    scoreText: () => panel.scoreText.textContent,
    // Interest point colours as [r, g, b] triples, and how many are not grey.
    pointColor: (i: number) => {
      const a = mission.interestPoints.geometry.getAttribute('color').array as Float32Array;
      return [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]];
    },
    coloredPoints: () => {
      const records = mission.pointRecords.records;
      let n = 0;
      for (let i = 0; i < records.length; i++) if (records[i] > 0) n++;
      return n;
    },
    lidarDrawn: () => mission.lidarPoints.geometry.drawRange.count,
    linksDrawn: () => mission.links.geometry.drawRange.count / 2,
    trailLengths: () => mission.trails.map((t) => t.geometry.drawRange.count),
    seek: (f: number) => playback.seek(f),
    // Shows or hides every scene object of a kind (as the layer check boxes do).
    setVisible: (kind: string, visible: boolean) => {
      mission.scene.traverse((o) => {
        if (o.userData.kind === kind) o.visible = visible;
      });
      playback.refresh();
    },
    play: (speed: number) => {
      playback.speed = speed;
      playback.setPlaying(true);
    },
    pause: () => playback.setPlaying(false),
    playing: () => playback.playing,
    // Frame intervals (ms) of the last up to 600 animation frames.
    frameStats: () => {
      const n = Math.min(playback.frameTimeCount, playback.frameTimes.length);
      const times = Array.from(playback.frameTimes.subarray(0, n)).sort((a, b) => a - b);
      const mean = times.reduce((s, t) => s + t, 0) / Math.max(1, n);
      const work = Array.from(playback.workTimes.subarray(0, n)).sort((a, b) => a - b);
      return {
        frames: n,
        meanMs: mean,
        p95Ms: times[Math.floor(0.95 * (n - 1))] ?? 0,
        fps: mean > 0 ? 1000 / mean : 0,
        workMeanMs: work.reduce((s, t) => s + t, 0) / Math.max(1, n),
        workP95Ms: work[Math.floor(0.95 * (n - 1))] ?? 0,
      };
    },
    resetFrameStats: () => {
      playback.frameTimeCount = 0;
    },
  };
}

// Entry point: loads run/mission.replay (served by `swarm-inspect view`), builds the scene, the plot
// and the panel, and plays the mission back. Any load or parse error is shown in the page.

import './style.css';

import { Panel } from './panel';
import { ScorePlot } from './plot';
import { parseReplay, type Replay } from './replay';
import { MissionScene } from './scene';
import { installTestHook } from './test_hook';
import { derive, frameAtTime } from './timeline';
import { Playback } from './playback';

function showError(message: string): void {
  const box = document.getElementById('error') as HTMLElement;
  box.hidden = false;
  (box.querySelector('.message') as HTMLElement).textContent = message;
  document.body.classList.add('failed');
  installTestHook({ error: message });
}

// True when WebGL runs on a CPU rasteriser (SwiftShader, llvmpipe), e.g. headless Chromium.
function softwareGl(): boolean {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

async function load(url: string): Promise<Replay> {
  let response: Response;
  try {
    response = await fetch(url, { cache: 'no-store' });
  } catch (e) {
    throw new Error(`cannot fetch ${url}: ${(e as Error).message}`);
  }
  if (!response.ok) throw new Error(`cannot load ${url}: HTTP ${response.status} ${response.statusText}`);
  const bytes = new Uint8Array(await response.arrayBuffer());
  return parseReplay(bytes, url.split('?')[0]);
}

async function start(): Promise<void> {
  const params = new URLSearchParams(window.location.search);
  const url = params.get('replay') ?? 'run/mission.replay';
  const status = document.getElementById('status') as HTMLElement;
  status.textContent = `loading ${url} …`;
  const timings: Record<string, number> = {};
  let mark = performance.now();
  const lap = (name: string): void => {
    const now = performance.now();
    timings[name] = now - mark;
    mark = now;
  };
  const replay = await load(url);
  lap('fetchAndParseMs');
  const derived = derive(replay);
  lap('deriveMs');
  status.hidden = true;

  const canvas = document.getElementById('view') as HTMLCanvasElement;
  // Antialiasing: ?aa=1 on, ?aa=0 off; by default off on software GL only, where it costs most.
  const aa = params.get('aa');
  const mission = new MissionScene(canvas, replay, derived, aa === null ? !softwareGl() : aa !== '0');
  const panel = new Panel(document.getElementById('panel') as HTMLElement, replay, derived, mission.colors, (v) => {
    mission.selected = v;
    panel.select(v);
    playback.refresh();
  });
  panel.select(0);
  const plotBox = document.getElementById('plot') as HTMLElement;
  const plot = new ScorePlot(plotBox, replay, (t) => playback.seek(frameAtTime(replay, t)));
  // Renders only when something changed: a new frame, the camera, the selection or the size.
  let dirty = true;
  const playback = new Playback(replay, (f) => {
    mission.update(f);
    panel.update(f);
    plot.setTime(replay.frames[f].time);
    dirty = true;
  });
  mission.controls.addEventListener('change', () => {
    dirty = true;
  });

  const resize = (): void => {
    const stage = document.getElementById('stage') as HTMLElement;
    mission.resize(stage.clientWidth, stage.clientHeight);
    plot.resize(plotBox.clientWidth, plotBox.clientHeight);
    dirty = true;
  };
  window.addEventListener('resize', resize);
  resize();
  playback.seek(0);

  mission.render();
  lap('sceneAndFirstRenderMs');
  installTestHook({ replay, mission, panel, playback, timings });
  const loop = (now: number): void => {
    playback.tick(now);
    if (playback.playing) {
      mission.interpolateMarkers(playback.frame, playback.missionTime);
      dirty = true;
    }
    mission.controls.update(); // damping and the like may move the camera: 'change' marks dirty
    if (dirty) {
      dirty = false;
      mission.render();
      playback.recordWork(performance.now() - now);
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}

window.addEventListener('error', (e) => showError(`script error: ${e.message}`));
window.addEventListener('unhandledrejection', (e) => showError(String((e.reason as Error)?.message ?? e.reason)));
start().catch((e: unknown) => showError(e instanceof Error ? e.message : String(e)));

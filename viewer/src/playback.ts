// The time slider, play/pause and speed: turns wall time into a mission frame and calls `show` when the
// frame changes. Also keeps the last frame times for the test hook's frame-time statistics.

import type { Replay } from './replay';
import { frameAtTime } from './timeline';

const FRAME_TIMES = 600;

export class Playback {
  frame = 0;
  playing = false;
  speed = 10;
  private time = 0;
  private last = -1;
  private readonly slider: HTMLInputElement;
  private readonly button: HTMLButtonElement;
  private readonly speedSelect: HTMLSelectElement;
  readonly frameTimes = new Float64Array(FRAME_TIMES);
  readonly workTimes = new Float64Array(FRAME_TIMES); // update + render of one animation frame, ms
  frameTimeCount = 0;
  private lastNow = -1;

  constructor(
    private readonly replay: Replay,
    private readonly show: (frame: number) => void,
  ) {
    this.slider = document.getElementById('slider') as HTMLInputElement;
    this.button = document.getElementById('play') as HTMLButtonElement;
    this.speedSelect = document.getElementById('speed') as HTMLSelectElement;
    this.slider.min = '0';
    this.slider.max = String(replay.frames.length - 1);
    this.slider.step = '1';
    this.slider.addEventListener('input', () => {
      this.seek(Number(this.slider.value));
    });
    this.button.addEventListener('click', () => this.setPlaying(!this.playing));
    this.speedSelect.addEventListener('change', () => {
      this.speed = Number(this.speedSelect.value);
    });
    this.speed = Number(this.speedSelect.value);
    window.addEventListener('keydown', (e) => {
      if (e.code === 'Space' && e.target === document.body) {
        e.preventDefault();
        this.setPlaying(!this.playing);
      }
    });
  }

  setPlaying(playing: boolean): void {
    if (playing && this.frame >= this.replay.frames.length - 1) this.seek(0);
    this.playing = playing;
    this.button.textContent = playing ? '❚❚ pause' : '▶ play';
  }

  seek(frame: number): void {
    const f = Math.max(0, Math.min(this.replay.frames.length - 1, Math.round(frame)));
    this.time = this.replay.frames[f].time;
    this.apply(f);
  }

  // Re-shows the current frame (e.g. after the selection changed).
  refresh(): void {
    this.last = -1;
    this.apply(this.frame);
  }

  // Frame intervals are recorded while playing only (paused, nothing is rendered).
  // Mission time of the playback (between frames while playing).
  get missionTime(): number {
    return this.time;
  }

  tick(now: number): void {
    if (!this.playing) {
      this.lastNow = -1;
      return;
    }
    if (this.lastNow >= 0) {
      this.frameTimes[this.frameTimeCount % FRAME_TIMES] = now - this.lastNow;
      this.frameTimeCount++;
    }
    const dt = this.lastNow >= 0 ? Math.min(0.25, (now - this.lastNow) / 1000) : 0;
    this.lastNow = now;
    this.time += dt * this.speed;
    const f = frameAtTime(this.replay, this.time);
    this.apply(f);
    if (f >= this.replay.frames.length - 1) this.setPlaying(false);
  }

  recordWork(ms: number): void {
    this.workTimes[Math.max(0, this.frameTimeCount - 1) % FRAME_TIMES] = ms;
  }

  private apply(f: number): void {
    this.frame = f;
    if (f === this.last) return;
    this.last = f;
    this.slider.value = String(f);
    this.show(f);
  }
}

// Score vs mission time (uPlot) with a cursor line that follows the time slider; a click seeks.

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

import type { Replay } from './replay';

const MAX_PLOT_POINTS = 3000;

export class ScorePlot {
  readonly plot: uPlot;
  private readonly cursor: HTMLDivElement;
  private lastLeft = -1;

  constructor(
    container: HTMLElement,
    replay: Replay,
    onSeek: (time: number) => void,
  ) {
    const frames = replay.frames;
    const stride = Math.max(1, Math.ceil(frames.length / MAX_PLOT_POINTS));
    const times: number[] = [];
    const scores: number[] = [];
    for (let f = 0; f < frames.length; f += stride) {
      times.push(frames[f].time);
      scores.push(frames[f].score);
    }
    const last = frames[frames.length - 1];
    if (times[times.length - 1] !== last.time) {
      times.push(last.time);
      scores.push(last.score);
    }
    const width = Math.max(200, container.clientWidth);
    const height = Math.max(80, container.clientHeight - 30);
    this.plot = new uPlot(
      {
        width,
        height,
        legend: { show: false },
        cursor: { y: false, points: { show: false } },
        scales: { x: { time: false } },
        axes: [
          { label: 'mission time (s)', size: 36, labelSize: 14 },
          { label: 'GCS score', size: 56, labelSize: 14 },
        ],
        series: [{}, { label: 'score', stroke: '#2f9e44', width: 2, fill: 'rgba(47,158,68,0.08)' }],
      },
      [times, scores],
      container,
    );
    this.cursor = document.createElement('div');
    this.cursor.className = 'plot-cursor';
    this.plot.over.appendChild(this.cursor);
    this.plot.over.addEventListener('click', (e: MouseEvent) => {
      onSeek(this.plot.posToVal(e.offsetX, 'x'));
    });
  }

  // Moves the cursor line to mission time `t` (no layout work unless it moved by a pixel).
  setTime(t: number): void {
    const left = Math.round(this.plot.valToPos(t, 'x'));
    if (left === this.lastLeft) return;
    this.lastLeft = left;
    this.cursor.style.transform = `translateX(${left}px)`;
  }

  resize(width: number, height: number): void {
    this.plot.setSize({ width: Math.max(200, width), height: Math.max(80, height - 30) });
    this.lastLeft = -1;
  }
}

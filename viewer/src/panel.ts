// The side panel: run summary, score and points captured at the current time, per-vehicle state.

import type { Replay } from './replay';
import type { Derived } from './timeline';

function cell(row: HTMLTableRowElement, text = ''): HTMLTableCellElement {
  const td = row.insertCell();
  td.textContent = text;
  return td;
}

export class Panel {
  readonly scoreText: HTMLElement;
  private readonly timeText: HTMLElement;
  private readonly capturedText: HTMLElement;
  private readonly alive: HTMLTableCellElement[] = [];
  private readonly distance: HTMLTableCellElement[] = [];
  private readonly altitude: HTMLTableCellElement[] = [];
  private readonly doing: HTMLTableCellElement[] = [];
  private readonly rows: HTMLTableRowElement[] = [];
  private shown = -1;

  constructor(
    root: HTMLElement,
    private readonly replay: Replay,
    private readonly derived: Derived,
    colors: string[],
    onSelect: (vehicle: number) => void,
  ) {
    const h = replay.header;
    const pointCount = replay.points.length / 6;
    root.innerHTML = `
      <h1 id="title"></h1>
      <p class="muted" id="subtitle"></p>
      <div class="big"><span class="label">score</span> <span id="score-readout"></span>
        <span class="muted">of ${pointCount}</span></div>
      <div><span class="label">points captured</span> <span id="captured-readout"></span></div>
      <div><span class="label">time</span> <span id="time-readout"></span></div>
      <table id="vehicle-table"><thead><tr><th></th><th>vehicle</th><th>role</th><th>alive</th>
        <th>flown m</th><th>alt m</th><th>planner</th></tr></thead><tbody></tbody></table>
      <p class="muted small">Click a row to show that vehicle's camera frustum. "planner" is what the
        vehicle's planner last reported of its mode and target.</p>
      <div class="legend"><span class="sw" style="background:#9ea3a8"></span>not yet captured
        <span class="ramp"></span>captured, by quality (0 → 1)</div>`;
    (root.querySelector('#title') as HTMLElement).textContent =
      `${h.scenario ?? '?'} / ${h.fleet || `${replay.vehicleCount} vehicles`} / ${h.strategy ?? '?'}`;
    (root.querySelector('#subtitle') as HTMLElement).textContent =
      `time limit ${h.time_limit_s ?? '?'} s, comm ${h.comm_mode ?? '?'}, seed ${h.seed ?? '?'}, ` +
      `${replay.frames.length} frames, ${replay.triangles.length / 3} triangles`;
    this.scoreText = root.querySelector('#score-readout') as HTMLElement;
    this.capturedText = root.querySelector('#captured-readout') as HTMLElement;
    this.timeText = root.querySelector('#time-readout') as HTMLElement;
    const body = (root.querySelector('#vehicle-table') as HTMLTableElement).tBodies[0];
    h.vehicles.forEach((v, i) => {
      const row = body.insertRow();
      const swatch = cell(row);
      swatch.innerHTML = `<span class="sw" style="background:${colors[i]}"></span>`;
      cell(row, v.name);
      cell(row, v.role);
      this.alive.push(cell(row));
      this.distance.push(cell(row));
      this.altitude.push(cell(row));
      const doing = cell(row);
      doing.classList.add('status');
      this.doing.push(doing);
      row.addEventListener('click', () => onSelect(i));
      this.rows.push(row);
    });
  }

  select(vehicle: number): void {
    this.rows.forEach((row, i) => row.classList.toggle('selected', i === vehicle));
  }

  update(f: number): void {
    if (f === this.shown) return;
    this.shown = f;
    const r = this.replay;
    const frame = r.frames[f];
    const pointCount = r.points.length / 6;
    this.scoreText.textContent = frame.score.toFixed(1);
    const captured = this.derived.captured[f];
    this.capturedText.textContent = `${captured} (${((100 * captured) / Math.max(1, pointCount)).toFixed(1)}%)`;
    const limit = r.header.time_limit_s;
    this.timeText.textContent = `${frame.time.toFixed(1)} s${limit ? ` of ${limit} s` : ''}`;
    const n = r.vehicleCount;
    for (let v = 0; v < n; v++) {
      const alive = r.alive[f * n + v] === 1;
      this.alive[v].textContent = alive ? 'yes' : 'NO';
      this.alive[v].classList.toggle('dead', !alive);
      this.distance[v].textContent = this.derived.distance[f * n + v].toFixed(0);
      this.altitude[v].textContent = r.vehicleState[(f * n + v) * 8 + 2].toFixed(1);
      this.doing[v].textContent = r.statusTexts[r.status[f * n + v]];
    }
  }
}

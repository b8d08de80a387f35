// Colours shared by the scene, the panel and the plot. Vehicle colours match report.html
// (apps/cli/report_html.cpp): blues for explorers, warm tones for photographers.

const EXPLORER = ['#1c7ed6', '#15aabf', '#4c6ef5', '#0b7285'];
const PHOTOGRAPHER = ['#f76707', '#e64980', '#f59f00', '#ae3ec9', '#c92a2a'];

export function vehicleColors(roles: string[]): string[] {
  let e = 0;
  let p = 0;
  return roles.map((role) => (role === 'explorer' ? EXPLORER[e++ % EXPLORER.length] : PHOTOGRAPHER[p++ % PHOTOGRAPHER.length]));
}

export const NOT_CAPTURED: [number, number, number] = [0.62, 0.64, 0.66];

// 256-entry lookup table, red (score 0+) through yellow to green (score 1), as linear RGB triples.
export const SCORE_LUT: Float32Array = (() => {
  const lut = new Float32Array(256 * 3);
  for (let i = 0; i < 256; i++) {
    const s = i / 255;
    // Hue 0° → 120° at full saturation, value 0.9.
    const h = (s * 120) / 60;
    const x = 1 - Math.abs((h % 2) - 1);
    const [r, g] = h < 1 ? [1, x] : [x, 1];
    lut[i * 3] = 0.9 * r;
    lut[i * 3 + 1] = 0.9 * g;
    lut[i * 3 + 2] = 0.1;
  }
  return lut;
})();

// Writes the colour of a point whose GCS record is `score` (0 = not captured) into out[offset..].
export function writeScoreColor(out: Float32Array, offset: number, score: number): void {
  if (!(score > 0)) {
    out[offset] = NOT_CAPTURED[0];
    out[offset + 1] = NOT_CAPTURED[1];
    out[offset + 2] = NOT_CAPTURED[2];
    return;
  }
  const i = Math.min(255, Math.max(0, Math.round(score * 255))) * 3;
  out[offset] = SCORE_LUT[i];
  out[offset + 1] = SCORE_LUT[i + 1];
  out[offset + 2] = SCORE_LUT[i + 2];
}

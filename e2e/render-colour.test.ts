// Colour you chose is the colour you see: a front render of a lock of hair has, over its
// diffuse area, a mean within CIEDE2000 12 of the chosen colour (linear RGB, shown in sRGB),
// for dark brown, blond, black and red; the highlight is brighter but keeps the hair's hue.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import { camera, coveredMask, lock, renderScene, savePng, type Frame, type PlainStrands } from './render-helpers.ts';
import { deltaE2000, linearToLab, srgb8ToLab, type Lab } from '../test/support/colour.ts';
import { project } from '../src/core/view/camera.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

const COLOURS: Record<string, [number, number, number]> = {
  'dark brown': [0.16, 0.1, 0.06],
  blond: [0.62, 0.45, 0.24],
  black: [0.012, 0.008, 0.006],
  red: [0.42, 0.09, 0.035],
};

const W = 200,
  H = 200;
const cam = camera([0, 6, 48], [0, 6, 0], W, H);

/** Linear-light pixels of the lock's upper part (roots to mid-length, away from the tips). */
function lockPixels(f: Frame): { lin: [number, number, number]; lum: number; lab: Lab }[] {
  const top = project(cam, [0, 11, 8]).y,
    bottom = project(cam, [0, 2, 8]).y,
    left = project(cam, [-2.5, 6, 8]).x,
    right = project(cam, [2.5, 6, 8]).x;
  const m = coveredMask(f);
  const dec = (v: number): number => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4);
  const out: { lin: [number, number, number]; lum: number; lab: Lab }[] = [];
  for (let y = Math.ceil(top); y < bottom; y++)
    for (let x = Math.ceil(left); x < right; x++) {
      const i = y * f.width + x;
      if (!m[i]) continue;
      const r = f.data[i * 4]!,
        g = f.data[i * 4 + 1]!,
        b = f.data[i * 4 + 2]!;
      const lin: [number, number, number] = [dec(r), dec(g), dec(b)];
      out.push({ lin, lum: 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2], lab: srgb8ToLab(r, g, b) });
    }
  return out;
}

it('a front render of a lock shows the chosen colour (CIEDE2000 < 12) for dark brown, blond, black and red', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  const report: string[] = [];
  for (const [name, colour] of Object.entries(COLOURS)) {
    const f = await renderScene(page, {
      width: W,
      height: H,
      camera: cam,
      clusters: [lock(1)],
      colours: { 1: colour },
    });
    await savePng(page, `/tmp/shots/render-colour-${name.replace(' ', '-')}.png`);
    const px = lockPixels(f);
    // Covered over most of the box: this is a lock, not a few strands.
    expect(px.length).toBeGreaterThan(2500);
    // The diffuse area: all but the brightest tenth (the highlight band).
    px.sort((a, b) => a.lum - b.lum);
    const diffuse = px.slice(0, Math.floor(px.length * 0.9));
    const mean = [0, 1, 2].map((c) => diffuse.reduce((s, p) => s + p.lin[c]!, 0) / diffuse.length) as [
      number,
      number,
      number,
    ];
    const dE = deltaE2000(linearToLab(...mean), linearToLab(...colour));
    report.push(`${name}: mean ${mean.map((v) => v.toFixed(3))} dE ${dE.toFixed(2)}`);
    expect(dE, report.join('; ')).toBeLessThan(12);
  }
  console.log(report.join('\n'));
  await page.close();
});

/** An arch of strands in the view plane: its tangents turn through every direction, so the highlight lies on it. */
function arch(n = 600, P = 11): PlainStrands {
  const positions: number[] = [];
  for (let s = 0; s < n; s++) {
    const r = 5 + (s / n) * 1.5,
      z = 8 + Math.sin(s * 3.1) * 0.25;
    for (let k = 0; k < P; k++) {
      const a = Math.PI * (k / (P - 1));
      positions.push(-r * Math.cos(a), 6 + r * Math.sin(a) - 2, z);
    }
  }
  return { clusterId: 1, strandCount: n, pointsPerStrand: P, positions };
}

it('the highlight brightens the hair without washing it to white', async () => {
  const page = await h.newPage('/bench.html', { width: W, height: H });
  for (const name of ['red', 'blond', 'dark brown']) {
    const colour = COLOURS[name]!;
    const f = await renderScene(page, { width: W, height: H, camera: cam, clusters: [arch()], colours: { 1: colour } });
    await savePng(page, `/tmp/shots/render-highlight-${name.replace(' ', '-')}.png`);
    const m = coveredMask(f);
    const px: { lum: number; lab: Lab }[] = [];
    for (let i = 0; i < m.length; i++) {
      if (!m[i]) continue;
      const r = f.data[i * 4]!,
        g = f.data[i * 4 + 1]!,
        b = f.data[i * 4 + 2]!;
      px.push({ lum: 0.2126 * r + 0.7152 * g + 0.0722 * b, lab: srgb8ToLab(r, g, b) });
    }
    expect(px.length).toBeGreaterThan(1200);
    px.sort((a, b) => a.lum - b.lum);
    const med = px[px.length >> 1]!;
    const top = px.slice(Math.floor(px.length * 0.99));
    const chroma = (l: Lab): number => Math.hypot(l[1], l[2]);
    const hue = (l: Lab): number => (Math.atan2(l[2], l[1]) * 180) / Math.PI;
    const topL = top.reduce((s, p) => s + p.lab[0], 0) / top.length;
    const topC = top.reduce((s, p) => s + chroma(p.lab), 0) / top.length;
    const topH = top.reduce((s, p) => s + hue(p.lab), 0) / top.length;
    const msg = `${name}: median L ${med.lab[0].toFixed(1)} C ${chroma(med.lab).toFixed(1)}, top L ${topL.toFixed(1)} C ${topC.toFixed(1)} hue ${topH.toFixed(0)} vs ${hue(med.lab).toFixed(0)}`;
    console.log(msg);
    // Brighter by a visible step, still far from white, still the hair's hue and colourful.
    expect(topL, msg).toBeGreaterThan(med.lab[0] + 10);
    expect(topL, msg).toBeLessThan(97);
    expect(topC, msg).toBeGreaterThan(0.5 * chroma(med.lab));
    expect(Math.abs(topH - hue(med.lab)), msg).toBeLessThan(20);
  }
  await page.close();
});

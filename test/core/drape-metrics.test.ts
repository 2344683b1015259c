import { describe, expect, it } from 'vitest';
import { IcosahedronGeometry } from 'three';
import { faceCoverage, faceRaster, FACE_FEATURES, spikeShare } from '../../src/core/drape-metrics.ts';
import { computeVertexNormals, type HeadMesh } from '../../src/core/head-mesh.ts';
import { createMannequin } from '../../src/core/mannequin.ts';
import { Strands } from '../../src/core/strands.ts';

/** A ball of radius r about the origin: its distance from a point is |p| - r, up to the facets' few hundredths of a mm. */
function ballHead(r: number): HeadMesh {
  const positions = new Float32Array(new IcosahedronGeometry(r, 16).attributes.position.array);
  const indices = Uint32Array.from({ length: positions.length / 3 }, (_, i) => i);
  return { name: 'ball', positions, indices, normals: computeVertexNormals(positions, indices) };
}

/** Strands from polylines given as [x, y, z] points. */
function strandsOf(lines: number[][][]): Strands {
  const offsets = new Uint32Array(lines.length + 1);
  lines.forEach((l, i) => { offsets[i + 1] = offsets[i] + l.length; });
  return new Strands(Float32Array.from(lines.flat(2)), offsets);
}

/** `n` + 1 points from `from` along the unit direction `dir` for `len` cm. */
function straight(from: number[], dir: number[], len: number, n = 10): number[][] {
  return Array.from({ length: n + 1 }, (_, i) => from.map((c, k) => c + (dir[k] * len * i) / n));
}

describe('spikeShare', () => {
  const ball = ballHead(9);
  const temple = [9, 0, 0];
  const out = straight(temple, [1, 0, 0], 10);
  // Out 6 cm, then down 6 cm: the tip is 7 cm off the ball, and the last fifth (2.4 cm) hangs straight down.
  const outThenDown = [...straight(temple, [1, 0, 0], 6, 6), ...straight([15, 0, 0], [0, -1, 0], 6, 6).slice(1)];
  const s2 = Math.SQRT1_2;

  it('counts a strand standing straight out of the side as a spike, and the same strand hanging as none', () => {
    expect(spikeShare(ball, strandsOf([out]))).toBe(1);
    expect(spikeShare(ball, strandsOf([outThenDown]))).toBe(0);
    expect(spikeShare(ball, strandsOf([straight(temple, [0, -1, 0], 10)]))).toBe(0);
  });

  it('reads a drop of 45° below the horizontal as a spike by the calibrated reading, and not by the literal 35°', () => {
    const slanted = strandsOf([straight(temple, [s2, -s2, 0], 10)]);
    expect(spikeShare(ball, slanted)).toBe(1);
    expect(spikeShare(ball, slanted, undefined, 35)).toBe(0);
  });

  it('does not count a level strand whose tip stays within 3 cm of the body', () => {
    // An arc 1.5 cm off the ball's equator, 10 cm long: level all along, its tip 1.5 cm from the surface.
    const arc = Array.from({ length: 11 }, (_, i) => { const a = i / 10.5; return [10.5 * Math.cos(a), 0, 10.5 * Math.sin(a)]; });
    expect(spikeShare(ball, strandsOf([arc]))).toBe(0);
    // The same arc 4 cm off is a spike.
    expect(spikeShare(ball, strandsOf([arc.map((p) => p.map((c) => (c * 13) / 10.5))]))).toBe(1);
  });

  it('is a share of the strands 8 cm or longer only', () => {
    const short = straight(temple, [1, 0, 0], 7);
    expect(spikeShare(ball, strandsOf([short]))).toBe(0);
    expect(spikeShare(ball, strandsOf([short, out, outThenDown, outThenDown, outThenDown]))).toBe(0.25);
  });

  it('measures the last fifth along the arc, not by node count', () => {
    // 10 level cm in 100 segments, then one 2.5 cm segment straight down: by arc length the last fifth
    // is that drop (hangs); the node at 80% of the count is 2 cm back on the level part (51°, a spike).
    expect(spikeShare(ball, strandsOf([[...straight(temple, [1, 0, 0], 10, 100), [19, -2.5, 0]]]))).toBe(0);
    // 10 level cm in one segment, then a 1 cm drop in 40: by arc length the last fifth is 1.2 level cm
    // and the drop (40°, a spike); by node count it would lie on the drop alone (hangs).
    expect(spikeShare(ball, strandsOf([[temple, ...straight([19, 0, 0], [0, -1, 0], 1, 40)]]))).toBe(1);
  });
});

describe('faceCoverage', () => {
  const head = createMannequin();
  const face = faceRaster(head);
  const x0 = Math.min(...FACE_FEATURES.map((f) => f.x - f.rx)), x1 = Math.max(...FACE_FEATURES.map((f) => f.x + f.rx));
  const y0 = Math.min(...FACE_FEATURES.map((f) => f.y - f.ry)), y1 = Math.max(...FACE_FEATURES.map((f) => f.y + f.ry));
  /** Vertical strands every `step` cm across the face box at depth z. */
  const curtain = (z: number, step: number) => {
    const lines = [];
    for (let x = x0 - 0.5; x <= x1 + 0.5; x += step) lines.push(straight([x, y1 + 1, z], [0, -1, 0], y1 - y0 + 2, 20));
    return strandsOf(lines);
  };

  it('finds the face on the mannequin: about 40 cm² at 1 mm pixels, the skin in front of the ear canals', () => {
    expect(face.count).toBeGreaterThan(3500);
    expect(face.count).toBeLessThan(4500);
    for (const d of face.depth) if (d < Infinity) expect(d).toBeGreaterThan(5);
  });

  it('is all covered by a dense curtain in front of the face, and not at all by the same curtain behind the head', () => {
    expect(faceCoverage(head, curtain(13, 0.02), face)).toBe(1);
    expect(faceCoverage(head, curtain(-12, 0.02), face)).toBe(0);
    expect(faceCoverage(head, new Strands(new Float32Array(0), new Uint32Array(1)), face)).toBe(0);
  });

  it('counts a strand only where it passes in front of the skin', () => {
    // A curtain at the face's median depth: in front of the deeper half of the face, behind the nose and lips.
    const depths = [...face.depth].filter((d) => d < Infinity).sort((a, b) => a - b);
    const k = depths.findIndex((d) => d > depths[depths.length >> 1]);
    const z = Math.fround((depths[k - 1] + depths[k]) / 2);
    expect(faceCoverage(head, curtain(z, 0.02), face)).toBe(k / face.count);
    expect(k / face.count).toBeGreaterThan(0.4);
  });

  it('needs three distinct strands over a pixel: two do not cover it, three do, one passing three times is one', () => {
    const x = 0.05; // inside one pixel column, through the nose and the mouth
    const column = Math.floor((x - face.x0) / face.pixel);
    let pixels = 0;
    for (let j = 0; j < face.ny; j++) if (face.depth[column + face.nx * j] < Infinity) pixels++;
    const line = straight([x, y1 + 1, 14], [0, -1, 0], y1 - y0 + 2, 20);
    expect(faceCoverage(head, strandsOf([line, line]), face)).toBe(0);
    expect(faceCoverage(head, strandsOf([line, line, line]), face) * face.count).toBeCloseTo(pixels, 6);
    const thrice = [...line, ...line.slice(0, -1).reverse(), ...line.slice(1)];
    expect(faceCoverage(head, strandsOf([thrice, line]), face)).toBe(0);
  });
});

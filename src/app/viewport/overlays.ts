/**
 * What the view draws over the head and hair, in the head frame (cm): the brush
 * cursor, the growth drag's arrow, a tracked tool's glyph and the scalp's regions.
 */
import { BufferAttribute, BufferGeometry, Color, Float32BufferAttribute, Group, Line, LineBasicMaterial, LineSegments, Mesh, type MeshBasicMaterial, Vector3 } from 'three';

/** One colour per region (REGION_NAMES order), for the scalp overlay and its legend. */
export const REGION_COLOURS = [0xe6194b, 0xf58231, 0xffe119, 0xbfef45, 0x3cb44b, 0x42d4f4, 0x4363d8, 0x911eb4, 0xf032e6, 0xa9a9a9];

/** A unit ring with a centre dot, scaled to the tool's reach. */
export function createCursor(): Group {
  const ring: number[] = [];
  for (let k = 0; k <= 64; k++) { const a = (k / 64) * Math.PI * 2; ring.push(Math.cos(a), Math.sin(a), 0); }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(ring, 3));
  const material = new LineBasicMaterial({ color: 0xffb35c, depthTest: false, transparent: true });
  const group = new Group();
  group.add(new Line(g, material));
  const dot = new BufferGeometry();
  dot.setAttribute('position', new Float32BufferAttribute([-0.08, 0, 0, 0.08, 0, 0, 0, -0.08, 0, 0, 0.08, 0], 3));
  group.add(new LineSegments(dot, material));
  group.renderOrder = 3;
  group.visible = false;
  return group;
}

/** A tracked tool: a handle behind its tip (+Z, toward the hand) and a ring of its reach across where it points. */
export function createToolGlyph(ring: Group): Group {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 0, 0, 12, -0.4, 0, 12, 0.4, 0, 12], 3));
  g.setIndex([0, 1, 2, 3]);
  const handle = new LineSegments(g, new LineBasicMaterial({ color: 0x8ad4ff, depthTest: false, transparent: true }));
  const group = new Group();
  group.add(handle, ring);
  group.renderOrder = 3;
  group.visible = false;
  return group;
}

/** The growth drag's arrow: a shaft and two barbs, hidden until placed (setArrow). */
export function createArrow(): LineSegments {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(18), 3));
  const arrow = new LineSegments(g, new LineBasicMaterial({ color: 0xffe08a, depthTest: false, transparent: true }));
  arrow.renderOrder = 3;
  arrow.frustumCulled = false;
  arrow.visible = false;
  return arrow;
}

/** The arrow from `from` to `to`, its barbs across `view` (the view direction); hidden without both ends. */
export function setArrow(arrow: LineSegments, from: Vector3 | null, to: Vector3 | undefined, view: Vector3): void {
  arrow.visible = !!from && !!to;
  if (!from || !to) return;
  const d = to.clone().sub(from), len = d.length(), side = new Vector3().crossVectors(d, view).normalize().multiplyScalar(Math.min(0.6, len * 0.25));
  const back = to.clone().addScaledVector(d, -Math.min(0.8, len * 0.3) / Math.max(len, 1e-6));
  const p = arrow.geometry.getAttribute('position') as BufferAttribute;
  p.setXYZ(0, from.x, from.y, from.z); p.setXYZ(1, to.x, to.y, to.z);
  p.setXYZ(2, to.x, to.y, to.z); p.setXYZ(3, back.x + side.x, back.y + side.y, back.z + side.z);
  p.setXYZ(4, to.x, to.y, to.z); p.setXYZ(5, back.x - side.x, back.y - side.y, back.z - side.z);
  p.needsUpdate = true;
}

/** The hair area (head triangles and their regions) as a mesh over the head, each triangle in its region's colour. */
export function createScalpOverlay(positions: Float32Array, indices: Uint32Array, triangles: Uint32Array, regions: Uint8Array, material: MeshBasicMaterial): Mesh {
  const pos = new Float32Array(triangles.length * 9), col = new Float32Array(triangles.length * 9);
  const c = new Color();
  triangles.forEach((t, i) => {
    c.setHex(REGION_COLOURS[regions[i]]);
    for (let k = 0; k < 3; k++) {
      const v = indices[t * 3 + k] * 3;
      pos.set([positions[v], positions[v + 1], positions[v + 2]], i * 9 + k * 3);
      col.set([c.r, c.g, c.b], i * 9 + k * 3);
    }
  });
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  g.setAttribute('color', new BufferAttribute(col, 3));
  // Drawn just in front of the skin it covers.
  const scalp = new Mesh(g, material);
  scalp.renderOrder = 1;
  return scalp;
}

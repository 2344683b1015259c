/**
 * An exact point-in-mesh test by ray parity, on a BVH (three-mesh-bvh): a point
 * is inside when a ray from it crosses the surface an odd number of times. Three
 * rays vote, so a ray grazing an edge or leaving through an open bust bottom
 * cannot decide alone. Used to check collision, never inside it.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HeadMesh } from './head-mesh.ts';
import { meshBounds } from './head-mesh.ts';

/** Upward-leaning directions, away from the usual open cut at the bottom of a bust. */
const DIRECTIONS = [new Vector3(0.03, 1, 0.02), new Vector3(0.7, 0.7, 0.1), new Vector3(-0.3, 0.6, -0.74)].map((v) => v.normalize());

export class InsideTest {
  private readonly bvh: MeshBVH;
  private readonly bounds: number[];
  private readonly ray = new Ray();

  constructor(head: HeadMesh) {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(head.positions, 3));
    g.setIndex(new BufferAttribute(head.indices.slice(), 1));
    this.bvh = new MeshBVH(g);
    this.bounds = meshBounds(head.positions);
  }

  isInside(x: number, y: number, z: number): boolean {
    const b = this.bounds;
    if (x < b[0] || y < b[1] || z < b[2] || x > b[3] || y > b[4] || z > b[5]) return false;
    let votes = 0;
    for (const d of DIRECTIONS) {
      this.ray.origin.set(x, y, z);
      this.ray.direction.copy(d);
      if (this.bvh.raycast(this.ray, DoubleSide).length % 2 === 1) votes++;
    }
    return votes >= 2;
  }

  /** Number of points (xyz triples) inside the mesh. */
  countInside(points: Float32Array): number {
    let n = 0;
    for (let i = 0; i < points.length; i += 3) if (this.isInside(points[i], points[i + 1], points[i + 2])) n++;
    return n;
  }
}

/**
 * The head as the view draws it, in the head frame (cm): its mesh with a BVH
 * (for picks and the nearest surface point) and the hair area over it in the regions' colours.
 */
import { type Group, type Material, type Mesh, MeshBasicMaterial, Vector3 } from 'three';
import { acceleratedRaycast, computeBoundsTree, type MeshBVH } from 'three-mesh-bvh';
import { createHeadObject } from '../../render/head-view.ts';
import type { HeadMesh } from '../../core/head-mesh.ts';
import type { HeadPoint } from '../../input/tool-driver.ts';
import { createScalpOverlay } from './overlays.ts';

export class HeadDrawable {
  mesh: Mesh | null = null;
  /** The hair area overlay, drawn on top in the rendered shading. */
  scalp: Mesh | null = null;
  scalpVisible = false;
  private positions: Float32Array = new Float32Array(0);
  private indices: Uint32Array = new Uint32Array(0);
  private readonly scalpMaterial = new MeshBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.55, polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -2, depthWrite: false });

  constructor(private readonly parent: Group) {}

  set(head: HeadMesh): void {
    if (this.mesh) { this.parent.remove(this.mesh); this.mesh.geometry.dispose(); (this.mesh.material as Material).dispose(); }
    this.mesh = createHeadObject(head);
    this.mesh.geometry.computeBoundsTree = computeBoundsTree;
    // Indirect: the index stays in the head's order, so a hit's faceIndex is the head's triangle.
    this.mesh.geometry.computeBoundsTree({ indirect: true });
    this.mesh.raycast = acceleratedRaycast;
    this.parent.add(this.mesh);
    this.positions = head.positions;
    this.indices = head.indices;
  }

  /** The hair area: head triangles (ascending) and their regions. */
  setScalp(triangles: Uint32Array, regions: Uint8Array): void {
    if (this.scalp) { this.parent.remove(this.scalp); this.scalp.geometry.dispose(); }
    this.scalp = createScalpOverlay(this.positions, this.indices, triangles, regions, this.scalpMaterial);
    this.scalp.visible = this.scalpVisible;
    this.parent.add(this.scalp);
  }

  setScalpVisible(v: boolean): void {
    this.scalpVisible = v;
    if (this.scalp) this.scalp.visible = v;
  }

  /** The top of the head, where a tracked tool touches when calibrating; null before a head is set. */
  crown(): Vector3 | null {
    const p = this.positions;
    if (!p.length) return null;
    let top = 1;
    for (let i = 4; i < p.length; i += 3) if (p[i] > p[top]) top = i;
    return new Vector3(p[top - 1], p[top], p[top + 1]);
  }

  /** The head point nearest `p` within `within` cm, or null. */
  nearestPoint(p: Vector3, within: number): HeadPoint | null {
    const tree = this.mesh?.geometry.boundsTree as MeshBVH | undefined;
    const hit = tree?.closestPointToPoint(p, undefined, 0, within);
    return hit ? { point: hit.point.clone(), face: hit.faceIndex } : null;
  }
}

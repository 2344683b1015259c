/** The head's triangles as a BVH (three-mesh-bvh), for rays and closest points in the head frame. */
import { BufferAttribute, BufferGeometry } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { HeadMesh } from './head-mesh.ts';

/** A BVH over all of `head`'s triangles; the head's own arrays are left as they are. */
export function headBvh(head: HeadMesh): MeshBVH {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(head.positions, 3));
  // MeshBVH reorders the index in place, so it gets a copy.
  g.setIndex(new BufferAttribute(head.indices.slice(), 1));
  return new MeshBVH(g);
}

/** The head mesh as a three.js object: a matte practice-head material, smooth normals. */
import { BufferAttribute, BufferGeometry, Mesh, MeshStandardMaterial } from 'three';
import type { HeadMesh } from '../core/head-mesh.ts';

export function createHeadObject(head: HeadMesh): Mesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(head.positions, 3));
  g.setAttribute('normal', new BufferAttribute(head.normals, 3));
  g.setIndex(new BufferAttribute(head.indices, 1));
  g.computeBoundingSphere();
  return new Mesh(g, new MeshStandardMaterial({ color: 0xd9c2a8, roughness: 0.75, metalness: 0 }));
}
